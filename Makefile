# The two commands of the README:
#   make paper   sets everything up, builds the FMUs and runs the paper's scenario
#   make test    sets everything up, builds the FMUs and runs the whole test suite
# make toolchains installs (apt-get, only what is missing) mingw-w64 and Wine: the
# win64 binaries and their test need them. make cross-check writes the FMI
# cross-check package (build/cross-check/).
PYTHON ?= python3.11
VENV := .venv
PY := $(VENV)/bin/python

.PHONY: setup toolchains fmus paper test cross-check claims clean

$(VENV)/.installed: pyproject.toml requirements.lock
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --disable-pip-version-check -r requirements.lock
	touch $@

setup: $(VENV)/.installed

toolchains:
	tools/install-toolchains.sh

fmus: setup toolchains
	$(PY) build.py

paper: fmus
	$(PY) -m cosim run scenarios/paper.toml

test: fmus
	$(PY) -m pytest -q

cross-check: fmus
	$(PY) tools/cross_check.py

clean:
	rm -rf build results

# The paper's noisy claims over 20 seeds per reading of the noise (180 runs, about a minute on 2 cores):
# the README's table "The paper's claims over seeds".
claims: fmus
	$(PY) -m cosim campaign scenarios/campaigns/noisy-claims.toml --overwrite --no-plots --quiet
	$(PY) -m cosim.claims results/campaigns/noisy-claims/runs.csv
