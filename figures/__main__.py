"""``python -m chain3dof_cli.figures DIR``: write the memo's figures 1-13, redrawn, as SVG files in DIR."""

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only, no screen

import matplotlib.pyplot as plt  # noqa: E402

from .catalogue import FIGURES, draw  # noqa: E402


def main(argv):
    if len(argv) != 1:
        print("usage: python -m chain3dof_cli.figures DIR", file=sys.stderr)
        return 2
    out = Path(argv[0])
    out.mkdir(parents=True, exist_ok=True)
    for number in FIGURES:
        fig = draw(number)
        fig.savefig(out / f"figure{number:02d}.svg")
        plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
