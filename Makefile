# symrep: the two commands that do everything on a fresh machine.
#   make demo   set up .venv, derive every model, prove, emit generated/, build the C library, summarise
#   make test   set up .venv with the test extras and run the whole test suite
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin

.PHONY: demo test emit check bench clean-venv system-deps

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --upgrade pip

$(VENV)/.installed: pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install -e ".[test]"
	touch $@

# The Debian packages the demo and the tests need (cross compiler, emulator, clang, ...): one script,
# shared with .ci/run. As root it installs what is missing; otherwise it says what to install.
system-deps:
	bash scripts/system-deps.sh

demo: system-deps $(VENV)/.installed
	$(BIN)/symrep demo

test: system-deps $(VENV)/.installed
	$(BIN)/python -m pytest

emit: $(VENV)/.installed
	$(BIN)/symrep emit --all

check: $(VENV)/.installed
	$(BIN)/symrep check

bench: $(VENV)/.installed
	$(BIN)/python bench/bench_dynamics.py
	$(BIN)/python bench/bench_serial_robots.py

clean-venv:
	rm -rf $(VENV)
