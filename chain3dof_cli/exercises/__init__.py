"""Auto-graded exercises on the memo's derivation: one bank, one checker, three front ends.

* notebook: ``from chain3dof_cli.exercises import check, show``; ``show(ID, seed=...)``
  displays the exercise with your numbers,
  ``check("counterbalanced-link2-kinetic-energy", "...")`` prints ✓ or a specific hint and
  returns a :class:`~.checking.Result`;
* static site: :func:`chain3dof_cli.exercises.web.exercise_widgets` renders answer boxes that
  check in the browser from sample values computed here (no kernel, no server);
* terminal: ``chain3dof exercises list``, ``chain3dof check ID ANSWER``, ``chain3dof grade``.

The bank (``exercises/*.toml``) describes each expected answer as a quantity of the library
(:mod:`.sources`) and each known mistake as a change to it (:mod:`.mistakes`).
"""

from .bank import BankError, exercise, exercises, instance
from .checking import Result, check, evaluate_answer
from .parsing import AnswerError
from .render import show

__all__ = ["AnswerError", "BankError", "Result", "check", "evaluate_answer", "exercise",
           "exercises", "instance", "show"]
