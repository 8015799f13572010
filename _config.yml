# Jupyter Book 1 configuration (jupyter-book==1.0.4.post1). Built from the repository root:
#   jupyter-book build . --path-output . -W --keep-going   ->  _build/html
# See `make book` / `make book-student` in the Makefile.
title: "3D Rotations: from SymPy to verified NumPy"
author: The rotations authors
copyright: "2025"
logo: ""

# Only documents listed in _toc.yml are read: book/assignments/** (otter-grader instructor
# notebooks) and everything else in the repository stay out of the book.
only_build_toc_files: true
exclude_patterns:
  - _build
  - .venv
  - dist
  - node_modules
  - .pytest_cache
  - .mypy_cache
  - .ruff_cache
  - .hypothesis
  - "**/.ipynb_checkpoints"
  - book/assignments
  - "book/assignments/**"
  - book/_static
  - rotations
  - tests
  - benchmarks
  - scripts
  - README.md
  - .coord
  - ".coord/**"

execute:
  # The build renders the committed outputs; nbval (make test) is what re-executes every chapter and
  # proves those outputs are what the code prints now. Executing here too ran every chapter twice.
  execute_notebooks: "off"
  timeout: 600
  allow_errors: false
  stderr_output: show
  exclude_patterns:
    - "book/assignments/**"

parse:
  myst_enable_extensions:
    - amsmath
    - colon_fence
    - dollarmath
    - linkify
    - substitution
    - tasklist

html:
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false
  home_page_in_navbar: true
  use_multitoc_numbering: true

launch_buttons:
  notebook_interface: classic
  binderhub_url: ""
  jupyterhub_url: ""
  thebe: false
  colab_url: ""

repository:
  url: ""
  path_to_book: ""
  branch: main

latex:
  latex_documents:
    targetname: book.tex

sphinx:
  extra_extensions:
    - sphinx_exercise
    - sphinx.ext.autodoc
    - sphinx.ext.napoleon
  local_extensions:
    book_html_fixes: scripts/
  # Merge the dicts below into Jupyter Book's rather than replacing them.
  recursive_update: true
  config:
    html_context:
      # The theme's layout reads `default_mode` from the template context; left empty, the
      # pydata-sphinx-theme script logs a console error on a reader's first visit.
      default_mode: light
    # MathJax 3 is served from the build (book/_static/mathjax, copied from npm's mathjax@3 by
    # `make mathjax`), never from a CDN. A relative path is resolved against _static/ by Sphinx;
    # MathJax loads its fonts and extensions relative to this script.
    mathjax_path: mathjax/tex-mml-chtml.js
    html_static_path:
      - book/_static
    # Layout and behaviour fixes of the book (book/_static): wide math and outputs scroll inside
    # their own box; a link in a folded box's title does not throw; search snippets without raw TeX.
    # rot3d.js/.css: the interactive 3D figures (<div class="rot3d" data-figure="euler|slerp|frames">),
    # plain SVG drawn by the book's own script, so they work offline with no kernel.
    html_css_files:
      - book.css
      - rot3d.css
    html_js_files:
      - book.js
      - rot3d.js
    # Solutions are shown in the main edition; `make book-student` flips this to true.
    hide_solutions: false
    # The book theme links a few things externally by default; keep the build self-contained.
    html_show_sourcelink: false
    autodoc_typehints: description
    autodoc_member_order: bysource
    # Show default values as written in the source (GENERATED_DIR), not their repr on the build machine
    # (an absolute path of whoever built the book).
    autodoc_preserve_defaults: true
    napoleon_numpy_docstring: true
    napoleon_google_docstring: false
    nb_execution_show_tb: true
    nb_execution_raise_on_error: true
