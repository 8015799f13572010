# Build, test and maintenance entry points. Everything runs inside .venv, created from pyproject.toml.
#   make test           build the book, then one pytest run: unit tests + headless-browser test + nbval
#   make book           HTML into _build/html (every notebook executed, zero warnings)
#   make book-student   the same book without exercise solutions, into _build/student/html
SHELL := /bin/bash
.SHELLFLAGS := -eu -o pipefail -c
.DEFAULT_GOAL := test
.DELETE_ON_ERROR:

VENV   := .venv
PY     := $(VENV)/bin/python
JB     := $(VENV)/bin/jupyter-book
STAMP  := $(VENV)/.stamp
# Executed notebooks must find the venv's python/jupyter first.
export PATH := $(CURDIR)/$(VENV)/bin:$(PATH)
export PYDEVD_DISABLE_FILE_VALIDATION := 1

# MathJax 3 from npm (package-lock.json pins it), copied where Sphinx's html_static_path picks it up.
MATHJAX := book/_static/mathjax/tex-mml-chtml.js

JB_FLAGS := -W --keep-going --all

PYTEST_ARGS := tests book --nbval --nbval-current-env \
	--nbval-sanitize-with book/nbval_sanitize.cfg \
	--ignore=book/assignments -p no:cacheprovider

.PHONY: venv book book-student test regen check-regen assignments bench clean mathjax

$(STAMP): pyproject.toml
	python3 -m venv $(VENV) && $(VENV)/bin/pip install -e ".[test,book,course]" && touch $(STAMP)
	@# Build matplotlib's font cache now, so no notebook's first figure prints the one-off notice to stderr.
	$(PY) -c "import matplotlib.pyplot" && touch $(STAMP)

venv: $(STAMP)

$(MATHJAX): package.json package-lock.json
	npm ci --no-audit --no-fund --loglevel=error
	rm -rf book/_static/mathjax
	mkdir -p book/_static
	cp -r node_modules/mathjax/es5 book/_static/mathjax
	touch $@

mathjax: $(MATHJAX)

book: $(STAMP) $(MATHJAX)
	$(JB) build . --path-output . $(JB_FLAGS)
	@test -f _build/html/index.html

book-student: $(STAMP) $(MATHJAX)
	$(PY) scripts/student_config.py _build/student/_config.yml
	$(JB) build . --config _build/student/_config.yml --path-output _build/student $(JB_FLAGS)
	rm -rf _build/student/html
	mv _build/student/_build/html _build/student/html
	@test -f _build/student/html/index.html
	@echo "student edition: _build/student/html/index.html"

# The browser test in tests/ reads _build/html, so the book is built first. pytest exits 5 when it
# collects nothing; make propagates any non-zero status.
test: $(STAMP) book
	$(PY) -m pytest $(PYTEST_ARGS)

regen: $(STAMP)
	$(PY) -m rotations.codegen

check-regen: $(STAMP)
	$(PY) -m rotations.codegen --check

assignments: $(STAMP)
	$(PY) scripts/build_assignments.py

bench: $(STAMP)
	$(PY) benchmarks/bench.py

clean:
	rm -rf _build book/_static/mathjax dist .hypothesis .pytest_cache
	find . -path ./.venv -prune -o -path ./node_modules -prune -o \
		\( -name __pycache__ -o -name .ipynb_checkpoints \) -type d -print0 | xargs -0 rm -rf
