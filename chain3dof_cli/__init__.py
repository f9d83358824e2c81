"""chain3dof: the dynamics of the three-joint arm of MIT AI Memo 478 (Horn, Hirokawa and
Vazirani, 1977), derived by the memo's own method, evaluated fast, and taught.

``from chain3dof_cli import Arm, joint_torques`` gives the model; the numeric names are loaded
on first use so that importing the package (as the terminal query does) stays cheap.
"""

__version__ = "0.1.0"

_LAZY = {
    "Arm": "parameters",
    "ArmError": "parameters",
    "PRESETS": "parameters",
    "build_arm": "parameters",
    "state_torques": "torques",
    "joint_torques": "numerics",
    "mass_matrix": "numerics",
    "gravity_torques": "numerics",
    "bias_torques": "numerics",
    "TorqueBreakdown": "numerics",
    "derive": "symbolic.derivation",
}

__all__ = sorted(_LAZY)


def __getattr__(name):
    if name in _LAZY:
        import importlib

        return getattr(importlib.import_module(f".{_LAZY[name]}", __name__), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
