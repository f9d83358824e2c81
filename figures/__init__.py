"""The book's figures, redrawn from the model (the memo's figures 1-13 did not survive).

Each module draws from an :class:`chain3dof_cli.parameters.Arm` and joint angles, with the
points computed by :func:`chain3dof_cli.geometry.joint_positions` from the same sympy expressions the
derivation uses.  The book's cells call the ``draw`` functions.
"""
