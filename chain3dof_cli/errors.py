"""The one kind of error a user can cause and fix: a bad number, file, answer or request.

Every such error is a :class:`UserError` (or a subclass named for where it arises), carries a
message of one line that says what is wrong and where, and is turned into that line on stderr
with exit status 2 in one place, :func:`chain3dof_cli.cli.main.main`.  Anything else that
escapes is a bug in chain3dof, not in the user's input.

>>> from chain3dof_cli.parameters import ArmError
>>> issubclass(ArmError, UserError)
True
>>> str(UserError("m2 must be a number, not 'two'"))
"m2 must be a number, not 'two'"
"""


class UserError(ValueError):
    """Something the user gave that cannot be used as given (one line, for the user)."""
