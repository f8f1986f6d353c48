# The environment lives in .venv/ in the repo root; every target creates it when missing.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: run test test-slow test-all lint install bench clean

# Each step says what it does; pip shows what it collects (about two minutes on a first install).
$(STAMP): pyproject.toml
	@echo "make install: creating the environment in $(VENV)/ with $(PYTHON)"
	@$(PYTHON) -m venv $(VENV)
	@echo "make install: updating pip"
	@$(BIN)/python -m pip install --quiet --upgrade pip
	@echo "make install: installing shelfbot and its dev tools (pinocchio, OMPL, mujoco, rerun, ...)"
	@$(BIN)/python -m pip install -e '.[dev]'
	@touch $(STAMP)
	@echo "make install: done; $$($(BIN)/shelfbot --version) is $(BIN)/shelfbot"

install: $(STAMP)

run: $(STAMP)
	$(BIN)/shelfbot run tasks/refill.yaml

# The suite CI runs (under 10 minutes on two cores); the slow end-to-end tests (whole runs over
# ROS 2, campaigns, the thesis' protocols) are marked `slow` and run with test-slow.
test: $(STAMP)
	$(BIN)/python -m pytest -q -m "not slow"

test-slow: $(STAMP)
	$(BIN)/python -m pytest -q -m slow

test-all: $(STAMP)
	$(BIN)/python -m pytest -q

lint: $(STAMP)
	$(BIN)/ruff format --check .
	$(BIN)/ruff check .
	$(BIN)/mypy runner/api

bench: $(STAMP)
	for f in bench/bench_*.py; do $(BIN)/python $$f || exit 1; done

clean:
	rm -rf $(VENV) runs build *.egg-info
