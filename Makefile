# Two commands for a new user: `make chat` and `make test` (see README).
PYTHON ?= python3.11
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

.PHONY: venv chat test test-fast bench clean

venv: $(STAMP)

# Re-install only when the project's dependency list changes.
$(STAMP): pyproject.toml
	@test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[test]'
	@touch $(STAMP)

chat: venv
	$(BIN)/dialogs chat

test: venv
	$(BIN)/python -m pytest -q tests
	$(BIN)/dialogs eval corpus/

# The edit-test loop: every test but those marked slow (servers, browsers, subprocesses); under a minute.
test-fast: venv
	$(BIN)/python -m pytest -q -m "not slow" tests

bench: venv
	$(BIN)/python bench/kb.py
	$(BIN)/python bench/parse.py
	$(BIN)/python bench/dialogue.py
	$(BIN)/python bench/rest.py
	$(BIN)/python bench/spy.py

# Everything the build and the tests create (what .gitignore lists; tests/test_packaging.py checks it).
clean:
	rm -rf $(VENV) .venv-* .pytest_cache build *.egg-info test-artifacts bench/journal-bench-*
	find . -path ./.git -prune -o -name __pycache__ -type d -prune -exec rm -rf {} + -o -name '*.pyc' -exec rm -f {} +
