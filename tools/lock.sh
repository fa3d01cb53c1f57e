#!/usr/bin/env bash
# Regenerate requirements.lock: resolve requirements.in in a clean CPython 3.11 venv and pin
# everything it installed (pip freeze). Review the diff, then commit it with requirements.in.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
python="${FAIRSEP_PYTHON:-python3.11}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$python" -m venv "$work/venv"
"$work/venv/bin/python" -m pip install --disable-pip-version-check -q -r "$root/requirements.in"
{
  echo "# Generated from requirements.in with 'pip freeze' in a clean CPython 3.11 venv ($(date -u +%Y-%m-%d))."
  echo "# Regenerate: make lock"
  echo "setuptools==65.5.0"
  "$work/venv/bin/python" -m pip freeze --disable-pip-version-check | grep -v '^-e' | LC_ALL=C sort -f
} >"$root/requirements.lock"
echo "wrote requirements.lock ($(grep -c '==' "$root/requirements.lock") pins)"
