# The two set-up commands of the README: `make book` builds the site and leaves the CLI ready
# in .venv; `make test` runs the whole suite.  Both install what they need on a fresh machine
# (Debian or Debian-based, as root or with sudo): the Debian packages below when what they provide is
# missing, Python packages from PyPI into .venv at the versions of constraints.txt, Debian's
# chromium for the browser tests, and the npm packages the book serves from its own copy
# (MathJax, math.js) at the versions of package-lock.json.
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed
SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)
APT_INSTALL := $(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq

.PHONY: book pdf test generate bench clean prerequisites constraints

# What the set-up needs from the system, each checked first and installed only if missing:
# python3-venv (venv with pip), the Python headers and gcc (the compiled batch kernel; without
# them the package still installs and runs its numpy kernel, but `make test` checks for the
# compiled one), node and npm (the book's MathJax and math.js).
prerequisites:
	@missing=""; \
	$(PYTHON) -c "import ensurepip, venv" 2>/dev/null || missing="$$missing python3-venv"; \
	$(PYTHON) -c "import os, sysconfig, sys; sys.exit(not os.path.isfile(os.path.join(sysconfig.get_paths()['include'], 'Python.h')))" || missing="$$missing python3-dev"; \
	command -v gcc >/dev/null || missing="$$missing gcc"; \
	command -v npm >/dev/null || missing="$$missing nodejs npm"; \
	if [ -n "$$missing" ]; then \
		echo "installing Debian packages:$$missing"; \
		$(SUDO) apt-get update -qq && $(APT_INSTALL) $$missing; \
	fi

# Ranges in pyproject.toml; the versions installed are those of constraints.txt (the lock of
# the Python side, as package-lock.json is of npm's); `make constraints` renews it.
$(STAMP): pyproject.toml setup.py constraints.txt chain3dof_cli/kernels/generated.c chain3dof_cli/kernels/template.c | prerequisites
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -c constraints.txt -e '.[test]'
	touch $(STAMP)

constraints: $(STAMP)
	$(PY) -m pip install --quiet --upgrade --upgrade-strategy eager -e '.[test]'
	{ echo "# The Python side's lock: the versions \`make\` installs (pip install -c constraints.txt ...),"; \
	  echo "# as package-lock.json is npm's. Written by \`make constraints\` from pip freeze of a working"; \
	  echo "# .venv (Python 3.11, Linux x86_64); pyproject.toml keeps the ranges."; \
	  $(PY) -m pip freeze --exclude-editable | grep -iv '^chain3dof'; } > constraints.txt

node_modules/.package-lock.json: package.json package-lock.json | prerequisites
	npm ci --no-audit --no-fund

/usr/bin/chromium:
	$(SUDO) apt-get update -qq && $(APT_INSTALL) chromium

# -W -n --keep-going: a failing cell, a warning or a broken reference fails the build (after
# reporting all of them).  Executed notebooks are cached in _build/.jupyter_cache, keyed by the
# text of the chapters' code cells, and Sphinx re-reads only the pages whose source changed: a
# chapter edit re-runs that chapter alone (none if only its prose changed).  The exercise bank
# (exercises/*.toml) is in the keys too: book/_ext/exercise_cache.py stamps each
# exercise_widgets cell with a digest of the exercises it shows, so editing one exercise re-runs
# its chapter alone.  What the cells import is not in the keys: the library (with the files it
# ships, such as the torque chart's script), the figures and the book's extensions.  This is
# the book's one coarse rule: when any of them changes, the cache and Sphinx's environment are
# dropped and every chapter runs again.
BOOK_CODE := $(wildcard chain3dof_cli/*.py chain3dof_cli/*/*.py chain3dof_cli/*/assets/* \
                        figures/*.py book/*.py book/_ext/*.py)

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

# Regenerate the kernel from the derivation (and with it the printed equations of `chain3dof
# equations` and the bank's expected expression answers), then rebuild the compiled kernel.
generate: $(STAMP)
	$(PY) -m chain3dof_cli.kernels.codegen
	$(PY) -m pip install --quiet --no-deps -e .
	touch $(STAMP)

# bench.py last: its table of figures, targets and verdicts ends the output.  book.py (the
# book's rebuilds, in a temporary copy) and pages.py (the built book's pages, each one's time
# to be ready against the lightest) print their own tables first; make's status is 1 when any
# of them missed a target.
bench: $(STAMP) book
	$(PY) -m pip install --quiet -c constraints.txt -e '.[bench]'
	$(PY) bench/simulation.py
	status=0; $(PY) bench/book.py || status=1; $(PY) bench/pages.py || status=1; \
	$(PY) bench/bench.py || status=1; exit $$status

clean:
	rm -rf $(VENV) _build
