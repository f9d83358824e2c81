"""``python -m chain3dof_cli``: the same command line as ``chain3dof``."""

import sys

from .cli.main import main

sys.exit(main())
