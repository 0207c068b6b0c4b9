"""Write the generated suites: sim/scenarios/search/search01-24.yaml and
sim/scenarios/warehouse/warehouse01-06.yaml.

Each scenario is one ``kbsearch scenario generate`` command, written at the top
of its file; this script holds the commands' arguments, so that a suite can be
made again, or made otherwise, in one place:

    python scripts/suites.py [--only search07]

The search suite spans 3 to 14 objects, areas from 9 x 7 m to 18 x 12 m, the
three layouts (rows of containers, one long corridor, bays closed at one end),
and a third of it uses the suite's own shapes (search-shapes.ttl): a target of
another size and colours (Lantern) and its twins, or more twins of TargetBox.
The warehouse suite has racks with aisles and cross aisles, 20 x 15 m to
30 x 20 m and 30 to 50 objects, half of them with the search suite's shapes.
"""

import argparse
import sys
from pathlib import Path

from kbsearch.cli import main

SCENARIOS = Path(__file__).resolve().parents[1] / "sim" / "scenarios"
OWN = "search-shapes.ttl"  # beside the search suite

#: (objects, area, layout, target, own shapes) of each scenario of the search suite
SEARCH = [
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
#: the same, of the warehouse suite
WAREHOUSE = [
    (30, "20,15", "warehouse", "TargetBox", False),
    (35, "20,15", "warehouse", "Lantern", True),
    (40, "24,18", "warehouse", "TargetBox", False),
    (40, "24,18", "warehouse", "TargetBox", True),
    (45, "30,20", "warehouse", "TargetBox", False),
    (50, "30,20", "warehouse", "Lantern", True),
]
#: each suite's scenarios, its folder and the seed of its first scenario
SUITES = {"search": (SEARCH, 201), "warehouse": (WAREHOUSE, 301)}


def command(suite: str, k: int) -> list[str]:
    """The arguments of ``kbsearch`` that write scenario ``k`` (from 1) of ``suite``."""
    scenarios, first_seed = SUITES[suite]
    objects, area, layout, target, own = scenarios[k - 1]
    name = f"{suite}{k:02d}"
    args = ["scenario", "generate", "--objects", str(objects), "--seed", str(first_seed + k - 1)]
    args += ["--aoi", area, "--layout", layout, "--target", target, "--name", name]
    args += ["--shapes", OWN if suite == "search" else f"../search/{OWN}"] if own else []
    return args + ["--out", str(SCENARIOS / suite / f"{name}.yaml")]


def _main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--only", help="write this one scenario, e.g. search07")
    args = parser.parse_args()
    for suite, (scenarios, _) in SUITES.items():
        for k in range(1, len(scenarios) + 1):
            if args.only in (None, f"{suite}{k:02d}"):
                (SCENARIOS / suite).mkdir(exist_ok=True)
                status = main(command(suite, k))
                if status:
                    return status
    return 0


if __name__ == "__main__":
    sys.exit(_main())
