# LandingGear: two commands on a fresh machine
#   make validate   build the FMUs and run the published reference cases
#   make test       run the test suite
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
JOBS   ?= 2

.PHONY: help setup check test fmus fmi3 validate bench robust conform references clean

help:
	@echo "make setup     create .venv, install the landinggear package with its pinned dependencies, fetch SUNDIALS CVODE (build/sundials: headers from libsundials-dev, the archive compiled -O2 from its source)"
	@echo "make check     compile every library class with rumoca and lint annotations"
	@echo "make test      run the pytest suite"
	@echo "make fmus      build FMI 2.0 and 3.0 FMUs (ME+CS) of every example into fmus/"
	@echo "make fmi3      build every example as FMI 3.0 too and compare it with its 2.0 FMU (CS within 1e-9, ME 1e-6)"
	@echo "make validate  build the FMUs and run every published case; writes validation/report.md"
	@echo "make bench     build, run and sweep benchmarks; writes bench/RESULTS.md"
	@echo "make robust    sweep every example over its documented range, ME and CS; a section of bench/RESULTS.md"
	@echo "make conform   every Examples/Tests model as FMU (CS, ME) and with rumoca, compared, and CS against tests/references/; writes build/conform/"
	@echo "make references  only the CS FMUs against the stored reference trajectories tests/references/ (worst difference per model and signal)"
	@echo "make clean     remove build output (fmus/*.fmu, build/, validation output)"

$(STAMP): pyproject.toml
	@command -v gcc >/dev/null || (echo "gcc is needed to build FMUs: apt-get install -y gcc" && exit 1)
	@$(PYTHON) -c 'import sys; sys.exit(0 if sys.version_info >= (3, 11) else "Python >= 3.11 is needed (pyproject.toml requires-python); set PYTHON=python3.11")'
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install -q --upgrade pip
	$(BIN)/python -m pip install -q -e ".[test]"
	$(BIN)/python -c "from landinggear.fmu import sundials; print(sundials.locate())"
	touch $(STAMP)

setup: $(STAMP)

check: setup
	$(BIN)/landinggear check

test: setup
	$(BIN)/python -m pytest -q -n $(JOBS) --dist loadfile tests

fmus: setup
	$(BIN)/landinggear build --jobs $(JOBS)

fmi3: setup
	$(BIN)/landinggear build --fmi both --jobs $(JOBS)
	LG_FMI3_EXAMPLES=1 $(BIN)/python -m pytest -q -s -n $(JOBS) tests/test_fmi3_examples.py

validate: fmus
	$(BIN)/landinggear validate --jobs $(JOBS)

bench: fmus
	$(BIN)/landinggear bench

robust: fmus
	$(BIN)/landinggear robust --workers $(JOBS)

conform: setup
	$(BIN)/landinggear conform --jobs $(JOBS) --out build/conform/conform.md --json build/conform/conform.json

references: setup
	$(BIN)/landinggear conform --references check --jobs $(JOBS) --out build/conform/references.md --json build/conform/references.json

clean:
	rm -rf build fmus/*.fmu fmus/manifest.json validation/*.png .pytest_cache
