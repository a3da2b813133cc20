# Two commands for a new user: `make run` and `make test`.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin

.PHONY: run test bench clean

$(BIN)/clothsim: pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet -e '.[test]'
	touch $@

run: $(BIN)/clothsim
	$(BIN)/clothsim run

test: $(BIN)/clothsim
	$(BIN)/python -m pytest

bench: $(BIN)/clothsim
	$(BIN)/python benchmarks/step.py

clean:
	rm -rf out .pytest_cache
