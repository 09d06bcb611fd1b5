# The set-up of the README, in one place:
#   make setup   .venv from requirements.lock (exact pins), the project installed into it (editable,
#                with the `cosim` command), and the FMUs and cosim's native loop built (build/)
#   make paper   make setup, then the paper's scenario
#   make test    make setup, then the whole test suite
PYTHON ?= python3.11
VENV := .venv
PY := $(VENV)/bin/python
PIP := $(PY) -m pip install --quiet --disable-pip-version-check

.PHONY: setup fmus paper test clean

$(VENV)/.installed: pyproject.toml requirements.lock setup.py
	$(PYTHON) -m venv $(VENV)
	$(PIP) -r requirements.lock
	$(PIP) --no-deps --no-build-isolation -e .
	touch $@

setup: $(VENV)/.installed
	$(PY) build.py

fmus: setup

paper: setup
	$(VENV)/bin/cosim run scenarios/paper.toml

test: setup
	$(PY) -m pytest -q

clean:
	rm -rf build results
