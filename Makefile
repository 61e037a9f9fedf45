# Fresh-machine entry points: `make book` and `make test` (see README.md).
#   make book   creates .venv, installs dsvib[book,test], fetches the offline JS assets and builds
#               the book into _build/html, executing every notebook, Sphinx warnings = errors.
#   make test   ruff; nbval over every notebook in notebooks/ (each executed once, its outputs
#               compared with the stored ones); the book built from exactly those outputs (the
#               notebooks that passed are put in the book's jupyter-cache, so the build does not
#               execute them again); then pytest over tests/ (the browser test reads the book).
PYTHON ?= python3
VENV ?= .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed
NBVAL_OPTS := --nbval --nbval-current-env --nbval-sanitize-with tests/nbval_sanitize.cfg \
	--nbval-cell-timeout=300
PYTEST_OPTS ?=

NBVAL_CACHE := _build/.jupyter_cache

.PHONY: book assets test test-notebooks test-book pytest nbval lint bench clean

$(STAMP): pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[book,test]'
	$(PY) -m dsvib.periodic.exact.warmup
	touch $(STAMP)

assets: $(STAMP)
	$(PY) tools/fetch_assets.py

# A clean HTML build every time: Sphinx only rewrites pages whose source changed, and a stale
# page (or one left from a removed file) would hide a broken one.
BOOK_BUILD = $(VENV)/bin/jupyter-book build . --all --warningiserror --nitpick --keep-going

book: assets
	rm -rf _build/html _build/jupyter_execute _build/.doctrees
	$(BOOK_BUILD)

lint: $(STAMP)
	$(VENV)/bin/ruff check $(wildcard dsvib tests bench tools)
	$(VENV)/bin/ruff format --check $(wildcard dsvib tests bench tools)
	$(VENV)/bin/mypy dsvib

# pytest exits 5 when it collects nothing; for this suite that means the tests or notebooks
# went missing, so it is reported and treated as a failure (not as success, not ignored).
define run_pytest
	$(PY) -m pytest $(1); status=$$?; \
	if [ $$status -eq 5 ]; then echo "pytest collected no tests from: $(1)" >&2; exit 1; fi; \
	exit $$status
endef

test: $(STAMP) lint test-notebooks test-book
	$(call run_pytest,$(PYTEST_OPTS) tests)

# nbval executes each notebook once (in the static-book form, DSVIB_STATIC_BOOK=1, as the book
# build does) and tools/nbval_cache.py stores every notebook that passed in the jupyter-cache.
test-notebooks: $(STAMP)
	rm -rf $(NBVAL_CACHE)
	DSVIB_STATIC_BOOK=1 $(call run_pytest,$(NBVAL_OPTS) $(PYTEST_OPTS) -p tools.nbval_cache \
		--nbval-cache=$(NBVAL_CACHE) notebooks)

# The book from the cache: a notebook nbval did not cache (failed, or embeds live widgets) is
# executed by the build as usual.
test-book: assets
	rm -rf _build/html _build/jupyter_execute _build/.doctrees
	DSVIB_BOOK_EXECUTION=cache $(BOOK_BUILD)

# Everything under pytest in one run, without the book (the browser test skips if it is absent).
pytest: $(STAMP)
	$(call run_pytest,$(NBVAL_OPTS) $(PYTEST_OPTS) tests notebooks)

# One notebook (or a folder) under nbval: make nbval NB=notebooks/03_transfer_matrices.ipynb
NB ?= notebooks
nbval: $(STAMP)
	$(call run_pytest,$(NBVAL_OPTS) $(PYTEST_OPTS) $(NB))

bench: $(STAMP)
	$(PY) bench/run.py

clean:
	rm -rf _build $(VENV)
