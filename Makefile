# Build, test and maintenance entry points. Everything runs inside .venv, created from pyproject.toml.
#   make test           build the book, then one pytest run: unit tests + headless-browser test + nbval
#   make book           HTML into _build/html (every notebook executed, zero warnings)
#   make book-student   the same book without exercise solutions, into _build/student/html
#   make test-portable  nbval over every chapter under three CPU profiles (baseline x86-64, AVX2, AVX-512)
#   make refresh-notebooks [NB="book/04_rodrigues.ipynb ..."]  re-execute chapters in place (after make regen)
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

NBVAL_ARGS := --nbval --nbval-current-env --nbval-sanitize-with book/nbval_sanitize.cfg \
	--ignore=book/assignments -p no:cacheprovider
PYTEST_ARGS := tests book $(NBVAL_ARGS)

# CPU profiles a reader's machine may have, defined once in scripts/cpu_profile.py (the test of
# kernel bits across profiles reads the same table). Set for the one command only.
PROFILES ?= $(shell python3 scripts/cpu_profile.py --names)
NB ?=

.PHONY: venv book book-student test test-portable $(addprefix test-profile-,baseline avx2 avx512) refresh-notebooks \
	regen check-regen assignments bench clean mathjax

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

# One nbval run per profile; every profile runs even if one fails, and the target fails if any did.
test-portable: $(STAMP)
	@failed=""; for p in $(PROFILES); do \
		$(MAKE) --no-print-directory test-profile-$$p || failed="$$failed $$p"; \
	done; \
	if [ -n "$$failed" ]; then echo "test-portable: FAILED under:$$failed"; exit 1; fi; \
	echo "test-portable: nbval passed under: $(PROFILES)"

$(addprefix test-profile-,baseline avx2 avx512): test-profile-%: $(STAMP)
	$(PY) scripts/cpu_profile.py $* -- $(PY) -m pytest book $(NBVAL_ARGS) -q

refresh-notebooks: $(STAMP)
	$(PY) scripts/refresh_notebooks.py $(NB)

regen: $(STAMP)
	$(PY) -m rotations.codegen

check-regen: $(STAMP)
	$(PY) -m rotations.codegen --check

assignments: $(STAMP)
	$(PY) scripts/build_assignments.py

# make grade SUBMISSIONS=dir ASSIGNMENT=name [GRADE_ARGS="--timeout 60 --jobs 2"]: CSV gradebook in grades/<name>/
.PHONY: grade
grade: $(STAMP)
	$(PY) scripts/grade.py "$(SUBMISSIONS)" "$(ASSIGNMENT)" $(GRADE_ARGS)

bench: $(STAMP)
	$(PY) benchmarks/bench.py $(BENCH_ARGS)

# Adversarial accuracy search (issue 10): N inputs per function, both paths, scipy beside ours;
# every confirmed worst input is merged into the regression file tests/data/worst_cases.json.
#   make accuracy [SEED=1] [ACC_N=1000000] [ACC_SINGLE=131072] [ACC_ONLY="quat_to_euler ..."]
# The single-input path (one Python call per input) runs the first ACC_SINGLE inputs:
# a million Python calls for each of 28 families would take hours; the batch path takes all ACC_N.
SEED ?= 0
ACC_N ?= 1000000
ACC_SINGLE ?= 131072
ACC_ONLY ?=
.PHONY: accuracy
accuracy: $(STAMP)
	$(PY) -m rotations.accuracy --search $(ACC_N) --seed $(SEED) --single $(ACC_SINGLE) $(if $(ACC_ONLY),--only $(ACC_ONLY)) \
		--record tests/data/worst_cases.json

# Serve the built book on http://127.0.0.1:8000 (search snippets need HTTP: over file:// the
# browser blocks the search page from reading the other pages).
.PHONY: serve
serve:
	@test -f _build/html/index.html || { echo "no _build/html: run make book first"; exit 1; }
	$(PY) -m http.server --bind 127.0.0.1 --directory _build/html 8000

clean:
	rm -rf _build book/_static/mathjax dist .hypothesis .pytest_cache
	find . -path ./.venv -prune -o -path ./node_modules -prune -o \
		\( -name __pycache__ -o -name .ipynb_checkpoints \) -type d -print0 | xargs -0 rm -rf
