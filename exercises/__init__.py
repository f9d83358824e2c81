"""The exercise bank's data: one TOML file per chapter (see README.md here).

Installed as the package ``chain3dof_cli.exercise_bank`` (``[tool.setuptools.package-dir]`` in
pyproject.toml), so the bank ships inside the wheel and
:func:`chain3dof_cli.exercises.bank.bank_directory` finds it through the package, never through
the source tree.  There is no code here.
"""
