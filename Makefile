# Build, test and maintenance entry points. Everything runs inside .venv, created from pyproject.toml.
#   make check          the inner loop (about a minute): ruff, mypy, codegen --check --quick, the unit tests that need
#                       no notebook, browser, wheel build or otter
#   make test           build the book, then one parallel pytest run: unit tests + headless-browser test +
#                       assignment grading + nbval (each chapter executed once, its cells in order on one worker)
#   make book           HTML into _build/html from the committed outputs (zero warnings)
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
# pytest-xdist: --dist loadscope keeps every cell of one notebook (and every test of one module) on one
# worker, in order; conftest.py schedules the slow tier (marked `slow`), otter, the browser and the chapters first.
JOBS ?= auto
XDIST := -n $(JOBS) --dist loadscope
PYTEST_ARGS := tests book $(NBVAL_ARGS) $(XDIST) --durations=25
# The inner loop: every test of tests/ that needs no built book, notebook, wheel build or otter
# (conftest.py marks those by what they need).
CHECK_MARKS := not (browser or otter or wheel or notebook or slow)

# CPU profiles a reader's machine may have, defined once in scripts/cpu_profile.py (the test of
# kernel bits across profiles reads the same table). Set for the one command only.
# Those this CPU can run: the others are named as skipped (a profile whose instructions the CPU lacks dies of SIGILL).
PROFILES ?= $(shell python3 scripts/cpu_profile.py --runnable 2>/dev/null)
NB ?=

.PHONY: venv check lint book book-student test test-portable $(addprefix test-profile-,baseline avx2 avx512) refresh-notebooks \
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
# Each chapter is executed once per run: the book build renders the committed outputs
# (execute_notebooks: off in _config.yml) and nbval re-executes every chapter and compares. Executing in
# the build instead would leave nbval to execute again, or prove nothing about the committed outputs.
test: $(STAMP) $(MATHJAX)
	@start=$$(date +%s); $(MAKE) --no-print-directory book; echo "::: book built in $$(( $$(date +%s) - start )) s"
	@# Every kernel compiled once, split over the cores, before the workers start: cold, two workers (or a
	@# worker and a chapter's kernel) that need the same kernel before either has cached it both compile it.
	@# Warm, this only loads the cache (a few seconds).
	@start=$$(date +%s); $(PY) -m rotations.precompile --jobs $$(nproc) --quiet; echo "::: kernels compiled in $$(( $$(date +%s) - start )) s"
	@start=$$(date +%s); $(PY) -m pytest $(PYTEST_ARGS); echo "::: pytest finished in $$(( $$(date +%s) - start )) s"

lint: $(STAMP)
	$(VENV)/bin/ruff check .
	$(VENV)/bin/mypy

# After each change: lint, types, stale generated code, and the unit tests (warm venv: about a minute).
# Stale generated code by the hashes each header records (a second; regenerating takes twenty): make
# test regenerates and compares (tests/test_codegen.py), which also proves the printing deterministic.
check: lint
	$(PY) -m rotations.codegen --check --quick
	$(PY) -m rotations.precompile --jobs $$(nproc) --quiet
	$(PY) -m pytest tests -q -p no:cacheprovider -m "$(CHECK_MARKS)" $(XDIST) --durations=10

# One nbval run per profile; every profile runs even if one fails, and the target fails if any did.
test-portable: $(STAMP)
	@python3 scripts/cpu_profile.py --runnable >/dev/null  # names the profiles this CPU cannot run
	@failed=""; for p in $(PROFILES); do \
		$(MAKE) --no-print-directory test-profile-$$p || failed="$$failed $$p"; \
	done; \
	if [ -n "$$failed" ]; then echo "test-portable: FAILED under:$$failed"; exit 1; fi; \
	echo "test-portable: nbval passed under: $(PROFILES)"

$(addprefix test-profile-,baseline avx2 avx512): test-profile-%: $(STAMP)
	$(PY) scripts/cpu_profile.py $* -- $(PY) -m pytest book $(NBVAL_ARGS) $(XDIST) -q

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

# Writes benchmarks/results.json, which the speed appendix (book/a2_speed.ipynb) reads. The default rows
# (every function; Euler sequences xyz, ZYX, zxz) take about five minutes on 2 cores; the full sweep
# (all 24 sequences, scipy's peak memory): make bench BENCH_ARGS=--full.
bench: $(STAMP)
	$(PY) benchmarks/bench.py --json benchmarks/results.json $(BENCH_ARGS)

# The data files behind the chapters' large samples (book/data/*.json; each records its command, date and
# commit). The chapters recompute a small sample through the same code and fail when a file is stale:
# run this after a kernel change, then re-execute the chapters (make refresh-notebooks).
.PHONY: book-data
book-data: $(STAMP)
	$(PY) scripts/book_data.py accuracy
	$(PY) scripts/book_data.py calculus
	$(PY) scripts/euler_data.py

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
