# Each target makes (or repairs) its own virtual environment, so both work on a fresh clone.
# tools/venv_setup.py checks .venv on every call (its python runs and is >= 3.11, and
# .venv/.installed records an install of the current pyproject.toml and constraints with the
# extras asked for) and rebuilds it when not; run installs the runtime dependencies, test the
# test extra too, both pinned by requirements/constraints.txt.
PYTHON      ?= python3
VENV        ?= .venv
BIN         := $(VENV)/bin
CONSTRAINTS := requirements/constraints.txt
SETUP       := PYTHON_NAME='$(PYTHON)' $(PYTHON) tools/venv_setup.py
TYPED       := aapf_pid baselines harness
CHECKED     := $(TYPED) tests benchmarks tools

.DEFAULT_GOAL := help
.PHONY: help run test report plant-report ablation-report leaderboard airframes setup lock clean venv-run venv-test have-python

help: ## list the targets
	@awk 'BEGIN {FS = ":.*## "} /^[a-z][a-z-]*:.*## / {printf "  make %-7s %s\n", $$1, $$2}' $(MAKEFILE_LIST)

have-python:
	@command -v $(PYTHON) >/dev/null 2>&1 || { echo "make: $(PYTHON) not found; this project needs Python >= 3.11: make PYTHON=/path/to/python3.11" >&2; exit 1; }

venv-run: have-python
	@$(SETUP) ensure $(VENV) ''

venv-test: have-python
	@$(SETUP) ensure $(VENV) test

setup: venv-test ## make .venv with the runtime and test dependencies (run/test do this themselves)

run: venv-run ## fly scenarios/lateral.yaml into runs/lateral, replacing an earlier run (sets up .venv)
	$(BIN)/aapf-run scenarios/lateral.yaml --out runs/lateral --force

report: venv-run ## fly Tables 2-3 and the baselines, write docs/reproduction
	$(BIN)/aapf-report --out docs/reproduction

plant-report: venv-run ## the plant study: every claim on a ladder of plants, the Figure 11 boundaries
	$(BIN)/python -m harness.report.plant --out docs/reproduction --workers 2

ablation-report: venv-run ## the escapes' ablation: each escape alone and combined, tuned, both aircraft (~30 min on 2 cores)
	nice $(BIN)/python -m harness.report.ablation --out docs/reproduction --workers 2

leaderboard: venv-run ## the fair race (aapf-bench suites/gusttrack.yaml) into docs/reproduction/leaderboard (~1 h on 2 cores)
	$(BIN)/aapf-bench suites/gusttrack.yaml --out docs/reproduction/leaderboard --resume --workers 2
	$(BIN)/python -m harness.report.leaderboard docs/reproduction

airframes: venv-run ## every stock JSBSim model through new, tune, check and the lateral case: docs/reproduction/airframes.md
	$(BIN)/python benchmarks/adopt_survey.py --out docs/reproduction --workers 2

test: venv-test ## static checks (ruff, mypy), then the test suite, as CI does (sets up .venv with the test extra)
	$(BIN)/ruff check $(CHECKED)
	$(BIN)/mypy $(TYPED)
	$(BIN)/python -m pytest -n 2 --dist loadgroup -q

lock: have-python ## rewrite requirements/constraints.txt from pyproject.toml in a throwaway venv
	@$(SETUP) lock $(CONSTRAINTS)

clean: ## remove .venv and runs/
	rm -rf $(VENV) runs
