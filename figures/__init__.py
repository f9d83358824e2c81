"""The book's figures, redrawn from the model (the memo's figures 1-13 did not survive).

Each module draws from an :class:`chain3dof_cli.parameters.Arm` and joint angles, with the
points computed by :func:`chain3dof_cli.geometry.joint_positions` from the same sympy expressions the
derivation uses.  The folder ``figures/`` at the repository's root is installed as the
package ``chain3dof_cli.figures`` (``[tool.setuptools.package-dir]`` in pyproject.toml), so the
book's cells, and the chapters run as notebooks anywhere, ``from chain3dof_cli.figures import
column`` and call the ``draw`` functions.
"""
