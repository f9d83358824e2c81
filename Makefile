# The two set-up commands of the README: `make book` builds the site and leaves the CLI ready
# in .venv; `make test` runs the whole suite.  Both install what they need on a fresh machine:
# Python packages from PyPI into .venv, Debian's chromium for the browser tests, and the npm
# packages the book serves from its own copy (MathJax, math.js).
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed

.PHONY: book pdf test generate bench clean

$(STAMP): pyproject.toml setup.py chain3dof_cli/kernels/generated.c chain3dof_cli/kernels/template.c
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[test]'
	touch $(STAMP)

node_modules/.package-lock.json: package.json package-lock.json
	npm ci --no-audit --no-fund

/usr/bin/chromium:
	apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium

# -W -n --keep-going: a failing cell, a warning or a broken reference fails the build (after
# reporting all of them).  Executed notebooks are cached in _build/.jupyter_cache, keyed by
# the chapters' own text; the code the chapters call is not part of that key, so when it
# changes the cache and Sphinx's environment are dropped and every chapter runs again.
BOOK_CODE := $(wildcard chain3dof_cli/*.py chain3dof_cli/*/*.py figures/*.py book/*.py book/_ext/*.py)

_build/.book-code: $(BOOK_CODE)
	rm -rf _build/.jupyter_cache _build/.doctrees _build/jupyter_execute
	mkdir -p _build && touch $@

book: $(STAMP) node_modules/.package-lock.json _build/.book-code
	$(VENV)/bin/jupyter-book build . -W -n --keep-going
	@echo "the book is in _build/html/index.html; the CLI is ready: $(VENV)/bin/chain3dof --help"

# The whole book as one PDF, printed from the built site by headless Chromium (book/pdf.py):
# still images for the animations, no answer boxes, each chapter on a new page.
pdf: book /usr/bin/chromium
	$(PY) book/pdf.py _build/pdf/chain3dof.pdf

test: $(STAMP) node_modules/.package-lock.json /usr/bin/chromium
	$(PY) -m pytest

# Regenerate the kernel from the derivation, then rebuild the compiled batch kernel from it.
generate: $(STAMP)
	$(PY) -m chain3dof_cli.kernels.codegen
	$(PY) -m pip install --quiet --no-deps -e .
	touch $(STAMP)

bench: $(STAMP)
	$(PY) -m pip install --quiet -e '.[bench]'
	$(PY) tests/bench.py

clean:
	rm -rf $(VENV) _build
