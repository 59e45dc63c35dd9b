# Every target sets itself up: a fresh machine needs only python3 and make.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
PIP    := $(BIN)/python -m pip install --quiet --disable-pip-version-check
OUT    ?= demo-output

.PHONY: demo lint test docs bench clean

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check --upgrade pip

# One stamp per set of extras, refreshed whenever pyproject.toml changes.
$(VENV)/.stamp-base: pyproject.toml | $(BIN)/python
	$(PIP) -e .
	touch $@
$(VENV)/.stamp-test: pyproject.toml | $(BIN)/python
	$(PIP) -e '.[test,dask]'
	touch $@
$(VENV)/.stamp-docs: pyproject.toml | $(BIN)/python
	$(PIP) -e '.[test,docs,dask]'
	touch $@
# The baselines pin old versions (mealpy wants numpy <= 1.26), so the benchmarks get a virtualenv
# of their own and never change the one the tests run in.
BENCH_VENV := .venv-bench
$(BENCH_VENV)/bin/python:
	$(PYTHON) -m venv $(BENCH_VENV)
	$(BENCH_VENV)/bin/python -m pip install --quiet --disable-pip-version-check --upgrade pip
$(BENCH_VENV)/.stamp: pyproject.toml | $(BENCH_VENV)/bin/python
	$(BENCH_VENV)/bin/python -m pip install --quiet --disable-pip-version-check -e .
	-$(BENCH_VENV)/bin/python -m pip install --quiet --disable-pip-version-check -e '.[bench]' || echo "note: the bench extra (SageMath, mealpy baselines) did not install; benchmarks print our figures alone"
	touch $@

demo: $(VENV)/.stamp-base
	$(BIN)/python -m planning.demo --output $(OUT)

lint: $(VENV)/.stamp-test
	$(BIN)/python -m ruff check .

# Two pytest-xdist workers (the machines have two cores); tests marked with one xdist_group run in
# one worker, one after the other (tests/conftest.py). TEST_WORKERS=0 runs the suite in one process.
TEST_WORKERS ?= 2
test: $(VENV)/.stamp-test
	MPLBACKEND=Agg $(BIN)/python -m pytest -n $(TEST_WORKERS) --dist loadgroup

docs: $(VENV)/.stamp-docs
	MPLBACKEND=Agg $(BIN)/python -m pytest -q -p no:cacheprovider docs
	MPLBACKEND=Agg $(BIN)/python -m pytest -q -p no:cacheprovider tests/test_new_user.py -k "math_renders_offline"
	MPLBACKEND=Agg $(BIN)/python -m pytest -q -p no:cacheprovider tests/test_docs_tables.py
	MPLBACKEND=Agg $(BIN)/python -m sphinx -W --keep-going -b html docs docs/_build/html
	@echo "docs written to docs/_build/html/index.html"

bench: $(BENCH_VENV)/.stamp
	MPLBACKEND=Agg $(BENCH_VENV)/bin/python benchmarks/run_all.py

clean:
	rm -rf $(VENV) $(BENCH_VENV) docs/_build docs/generated docs/auto_examples $(OUT) .pytest_cache .hypothesis
