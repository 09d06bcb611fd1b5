# The two commands of the README:
#   make paper   sets everything up, builds the FMUs and runs the paper's scenario
#   make test    sets everything up, builds the FMUs and runs the whole test suite
PYTHON ?= python3.11
VENV := .venv
PY := $(VENV)/bin/python

.PHONY: setup fmus paper test fuzz-cli clean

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

# The command line's fuzzer for longer than the tests' budget: COSIM_FUZZ_CASES (default 3000) cases
# of COSIM_FUZZ_SEED (default 0); a failing case prints its one-line replay command.
fuzz-cli: fmus
	COSIM_FUZZ_CASES=$${COSIM_FUZZ_CASES:-3000} $(PY) -m pytest -q -s -p no:logging tests/test_cli_fuzz.py

clean:
	rm -rf build results
