"""Run pytest and fail when no test was collected (pytest's exit code 5)."""

import sys

import pytest

if __name__ == "__main__":
    code = pytest.main(sys.argv[1:])
    if code == pytest.ExitCode.NO_TESTS_COLLECTED:
        print("run_pytest: no tests collected; counting that as a failure", file=sys.stderr)
        sys.exit(1)
    sys.exit(int(code))
