# fairsep: two commands set everything up on a fresh machine.
#   make run   - the default separation scenario end to end
#   make test  - the full test suite (ruff, mypy, pytest)
#   make bench - the benches under bench/, written to docs/benchmarks.md (about 10 min)
SHELL := /bin/bash
VENV := .venv
ENV := source ros2_ws/install/setup.bash && export PATH="$(CURDIR)/$(VENV)/bin:$$PATH"

.PHONY: setup run test lint typecheck pytest bench colcon-test lock clean

setup:
	@bash tools/setup.sh

run: setup
	@bash tools/run.sh $(RUN_ARGS)

test: setup lint typecheck pytest

lint: setup
	@$(VENV)/bin/ruff check .
	@$(VENV)/bin/ruff format --check .

typecheck: setup
	@$(ENV) && $(VENV)/bin/mypy

pytest: setup
	@$(ENV) && $(VENV)/bin/python tools/run_pytest.py $(PYTEST_ARGS)

bench: setup
	@$(ENV) && $(VENV)/bin/python tools/bench_report.py $(BENCH_ARGS)

colcon-test: setup
	@$(ENV) && cd ros2_ws && colcon --log-base log test --event-handlers console_cohesion- summary+ && colcon test-result --verbose

lock:
	@bash tools/lock.sh

clean:
	rm -rf ros2_ws/build ros2_ws/install ros2_ws/log ros2_ws/build.log
