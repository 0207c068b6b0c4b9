"""Write the search suite, sim/scenarios/search/search01.yaml to search24.yaml.

Each scenario is one ``kbsearch scenario generate`` command, written at the top
of its file; this script holds the 24 commands' arguments, so that the suite can
be made again, or made otherwise, in one place:

    python scripts/search_suite.py [--only search07]

The suite spans 3 to 14 objects, areas from 9 x 7 m to 18 x 12 m, the three
layouts (rows of containers, one long corridor, bays closed at one end), and a
third of it uses the suite's own shapes (search-shapes.ttl): a target of another
size and colours (Lantern) and its twins, or more twins of TargetBox.
"""

import argparse
import sys
from pathlib import Path

from kbsearch.cli import main

FOLDER = Path(__file__).resolve().parents[1] / "sim" / "scenarios" / "search"
OWN = "search-shapes.ttl"

#: (objects, area, layout, target, own shapes) of each scenario, in order
SUITE = [
    (3, "9,7", "rows", "TargetBox", False),
    (4, "9,7", "corridor", "TargetBox", False),
    (5, "9,7", "dead-ends", "TargetBox", False),
    (6, "9,7", "rows", "Lantern", True),
    (7, "9,7", "corridor", "TargetBox", True),
    (8, "9,7", "dead-ends", "Lantern", True),
    (4, "12,8", "rows", "TargetBox", False),
    (5, "12,8", "corridor", "Lantern", True),
    (6, "12,8", "dead-ends", "TargetBox", False),
    (7, "12,8", "rows", "TargetBox", True),
    (8, "12,8", "corridor", "TargetBox", False),
    (9, "12,8", "dead-ends", "TargetBox", True),
    (6, "14,10", "rows", "TargetBox", False),
    (7, "14,10", "corridor", "TargetBox", False),
    (8, "14,10", "dead-ends", "Lantern", True),
    (10, "14,10", "rows", "TargetBox", False),
    (11, "14,10", "corridor", "Lantern", True),
    (12, "14,10", "dead-ends", "TargetBox", False),
    (8, "18,12", "rows", "TargetBox", False),
    (10, "18,12", "corridor", "TargetBox", True),
    (11, "18,12", "dead-ends", "TargetBox", False),
    (12, "18,12", "rows", "Lantern", True),
    (13, "18,12", "corridor", "TargetBox", False),
    (14, "18,12", "dead-ends", "TargetBox", False),
]


def command(k: int) -> list[str]:
    """The arguments of ``kbsearch`` that write scenario ``k`` (1 to 24)."""
    objects, area, layout, target, own = SUITE[k - 1]
    name = f"search{k:02d}"
    args = ["scenario", "generate", "--objects", str(objects), "--seed", str(200 + k)]
    args += ["--aoi", area, "--layout", layout, "--target", target, "--name", name]
    args += ["--shapes", OWN] if own else []
    return args + ["--out", str(FOLDER / f"{name}.yaml")]


def _main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--only", help="write this one scenario, e.g. search07")
    args = parser.parse_args()
    for k in range(1, len(SUITE) + 1):
        if args.only in (None, f"search{k:02d}"):
            status = main(command(k))
            if status:
                return status
    return 0


if __name__ == "__main__":
    sys.exit(_main())
