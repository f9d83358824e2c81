# The book of chain3dof: Jupyter Book 1, root at the repository root, chapters in book/.
# Built by `make book` (jupyter-book build . -W -n --keep-going) into _build/html; read from
# disk with no network: the mathematics is typeset at build time by the npm copy of MathJax,
# and every theme feature that would reach another host (launch buttons, repository buttons,
# analytics) is off.
title: "Dynamics of a three degree of freedom kinematic chain"
author: "the chain3dof project, after Horn, Hirokawa and Vazirani (MIT AI Memo 478, 1977)"
copyright: "2026"
only_build_toc_files: true
exclude_patterns:
  - .venv/*
  - node_modules/*
  - _build/*
  - tests/*
  - exercises/*
  - figures/*
  - chain3dof_cli/*
  - build/*
  - "*.egg-info/*"
  - README.md
  - ".*"
  - "**/.*"

execute:
  execute_notebooks: cache
  timeout: 300
  # A failing cell fails the build (with -W) instead of publishing a traceback.
  allow_errors: false

parse:
  myst_enable_extensions:
    - amsmath
    - dollarmath
    - colon_fence
    - deflist

html:
  # a favicon of our own, or the browser asks the server for /favicon.ico and logs a 404
  favicon: book/arm-icon.svg
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false
  use_multitoc_numbering: true
  google_analytics_id: ""
  comments:
    hypothesis: false
    utterances: false

launch_buttons:
  notebook_interface: classic
  binderhub_url: ""
  jupyterhub_url: ""
  thebe: false
  colab_url: ""

repository:
  url: ""

latex:
  latex_documents:
    targetname: chain3dof.tex

sphinx:
  # the API reference (book/api.md) is written from the docstrings
  extra_extensions:
    - sphinx.ext.autodoc
  local_extensions:
    offline: book/_ext
    # the mathematics typeset at build time by MathJax in node; MathJax live only on demand
    typeset: book/_ext
    animations: book/_ext
    # the exercises' answer boxes: exercises.js, exercises.css and the local math.js
    exercise_assets: book/_ext
    # the exercise bank in the chapters' cache keys: one exercise edited, one chapter re-run
    exercise_cache: book/_ext
    # each chapter as a notebook and as its .md, linked under the chapter's title
    notebook_downloads: book/_ext
    # the page kernel (window.chain3dof) and the arm explorer on every page
    explorer: book/_ext
    # dark-mode colours, sideways-scrolling equations, print CSS (book/assets/reader.css)
    reader: book/_ext
  config:
    # Relative to _static; book/_ext/offline.py copies node_modules/mathjax-full/es5 there.
    # No page loads it at start (book/_ext/typeset.py typesets at build time); the pages'
    # window.chain3dofTypeset loads it for what is typeset live.
    mathjax_path: mathjax/tex-chtml.js
    html_theme_options:
      # off: it offers the .md and a print dialogue but not the notebook; the chapters link
      # both themselves (book/_ext/notebook_downloads.py)
      use_download_button: false
      use_fullscreen_button: false
      use_repository_button: false
      use_issues_button: false
      use_edit_page_button: false
      launch_buttons: {}
      show_toc_level: 2
      # No pydata top bar: left at its default it holds a second search box, and its hidden
      # menu button is the first `.primary-toggle` on the page, the one both themes' scripts
      # attach to, so the visible menu buttons did nothing (sphinx-book-theme issue 917).
      navbar_persistent: []
    # an explicit colour mode: with none the theme logs a console error on every page
    html_context:
      default_mode: light
    numfig: true
    # signatures without annotations: the docstrings say what each argument is
    autodoc_typehints: none
    # no "Python module index" page: the API appendix is the index
    html_domain_indices: false
    nb_merge_streams: true
    # computed prose (showing.note) may hold $math$
    nb_render_markdown_format: myst
    suppress_warnings:
      # sphinx-jupyterbook-latex's notice about LaTeX builds, irrelevant to HTML
      - etoc.toctree
