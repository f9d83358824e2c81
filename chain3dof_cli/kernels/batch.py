"""The batch kernel: the compiled extension when it was built, else the same generated
arithmetic run by numpy.

Both take ``torque_batch(q, qd, qdd, parameters, out, by_state=False)``: ``q``, ``qd``, ``qdd``
C-contiguous float64 arrays of 3 joints x N states (one row per joint), or of N states x 3
joints with ``by_state`` (a numpy table of states, read as it is, without a transposed copy),
``parameters`` the arm's values in the order of
``generated.PARAMETERS``, ``out`` a float64 array of OUTPUTS x N that receives the torque
terms (TERMS x joints), the body shares (BODIES x joints) and the totals (3 rows).

``chain3dof_cli.kernels._compiled`` is built from ``generated.c`` at install time when a C
compiler is there (``setup.py`` marks it optional); without one the installation still
succeeds and :func:`numpy_torque_batch` evaluates ``generated.py``'s ``torque_terms`` on whole
arrays, the same expressions with the same numbers (to rounding).  ``$CHAIN3DOF_KERNEL`` chooses:
``numpy`` always uses numpy, ``compiled`` requires the extension, unset uses the extension if
it imports.  :data:`KERNEL` says which is active.

>>> KERNEL in ("compiled", "numpy")
True
"""

import os

import numpy as np

from . import generated

#: Output rows, each of JOINTS values: the kernel's rows (terms, then body shares), the total.
ROWS = (*generated.ROWS, "total")
OUTPUTS = generated.JOINTS * len(ROWS)
CHOICES = ("compiled", "numpy")


def numpy_torque_batch(q, qd, qdd, parameters, out, by_state=False):
    """The generated arithmetic over arrays, writing what the compiled kernel writes.

    >>> from chain3dof_cli.parameters import Arm
    >>> from chain3dof_cli.torques import kernel_parameters, state_torques
    >>> q, qd, qdd = (np.array([[0.3], [1.0], [-0.5]]) for _ in range(3))
    >>> out = np.empty((OUTPUTS, 1))
    >>> numpy_torque_batch(q, qd, qdd, kernel_parameters(Arm()), out)
    >>> bool(np.allclose(out[-3:, 0], state_torques(Arm(), q[:, 0], qd[:, 0], qdd[:, 0]).total))
    True
    """
    if by_state:
        q, qd, qdd = (np.reshape(a, (-1, generated.JOINTS)).T for a in (q, qd, qdd))
    q1, q2, q3 = q
    trig = (np.sin(q1), np.cos(q1), np.sin(q2), np.cos(q2), np.sin(q3), np.cos(q3),
            np.sin(q2 + q3), np.cos(q2 + q3))
    values = generated.torque_terms(*trig, *qd, *qdd, *parameters)
    for row, value in enumerate(values):
        out[row] = value  # a constant (0) broadcasts along the states
    joints = generated.JOINTS
    out[-joints:] = sum(out[joints * ROWS.index(name):joints * (ROWS.index(name) + 1)]
                        for name in generated.TERMS)


def _active(choice):
    if choice not in ("", *CHOICES):
        raise ImportError(f"CHAIN3DOF_KERNEL={choice!r}: use one of {', '.join(CHOICES)}")
    if choice == "numpy":
        return "numpy", numpy_torque_batch
    try:
        from . import _compiled
    except ImportError:
        if choice == "compiled":
            raise
        return "numpy", numpy_torque_batch
    if tuple(_compiled.ROWS) != ROWS:
        raise ImportError("chain3dof_cli.kernels._compiled is stale (its rows are "
                          f"{_compiled.ROWS}, generated.py's {ROWS}): run `make generate`")
    return "compiled", _compiled.torque_batch


#: Which kernel runs the batches: "compiled" (the C extension) or "numpy".
KERNEL, torque_batch = _active(os.environ.get("CHAIN3DOF_KERNEL", ""))
