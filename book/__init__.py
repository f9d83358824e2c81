"""The book's chapters (MyST Markdown notebooks) and :mod:`.showing`, the glue their cells use.

Installed as the package ``chain3dof_cli.book`` (``[tool.setuptools.package-dir]`` in
pyproject.toml), so ``chain3dof notebooks DIR`` can write the chapters as notebooks from an
installed package, and those notebooks import ``chain3dof_cli.book.showing``.  The Sphinx
extensions of the book's build (``_ext/``) are not part of the package.
"""
