# The two commands of the README:
#   make paper   sets everything up, builds the FMUs and runs the paper's scenario
#   make test    sets everything up, builds the FMUs and runs the whole test suite
#   make fuzz    runs the FMI fuzzer for FUZZ_SECONDS per FMU (default 600) under ASan and UBSan
PYTHON ?= python3.11
VENV := .venv
PY := $(VENV)/bin/python

FUZZ_SECONDS ?= 600

.PHONY: setup fmus paper test fuzz clean

$(VENV)/.installed: pyproject.toml requirements.lock
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --disable-pip-version-check -r requirements.lock
	touch $@

setup: $(VENV)/.installed

fmus: setup
	$(PY) build.py

paper: fmus
	$(PY) -m cosim run scenarios/paper.toml

test: fmus
	$(PY) -m pytest -q

fuzz: setup
	$(PY) build.py --fuzz
	$(PY) tests/fuzz/fuzz.py --seconds $(FUZZ_SECONDS)

clean:
	rm -rf build results
