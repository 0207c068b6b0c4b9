"""Where the KB, the simulated world and the hand-written PDDL are found.

A wheel carries them inside the package as ``kbsearch/data/...``; in a source
checkout (an editable install) they are the top-level folders of the repository.
Nothing depends on the current directory.
"""

from importlib import resources
from pathlib import Path

_SOURCE_ROOT = Path(__file__).resolve().parents[2]


def data_root() -> Path:
    """Return the folder that holds ``kb/``, ``sim/`` and ``planning/pddl/``."""
    packaged = resources.files("kbsearch") / "data"
    if packaged.is_dir():
        return Path(str(packaged))
    return _SOURCE_ROOT


def kb_dir() -> Path:
    """Return the folder of ``kbsearch.pl`` and its modules."""
    return data_root() / "kb"


def kb_entry() -> Path:
    """Return the one Prolog file that loads the whole KB."""
    return kb_dir() / "kbsearch.pl"


def sim_dir() -> Path:
    """Return the folder of the robot model and the scenarios."""
    return data_root() / "sim"


def pddl_dir() -> Path:
    """Return the folder of the hand-written PDDL."""
    return data_root() / "planning" / "pddl"


def clg_dir() -> Path:
    """Return the CLG contingent benchmarks: $KBSEARCH_CLG, or shared/ beside the checkout."""
    import os

    if os.environ.get("KBSEARCH_CLG"):
        return Path(os.environ["KBSEARCH_CLG"])
    for parent in [Path.cwd(), _SOURCE_ROOT, *_SOURCE_ROOT.parents]:
        candidate = parent.parent / "shared" / "benchmarks" / "contingent" / "clg"
        if candidate.is_dir():
            return candidate
    return _SOURCE_ROOT.parent / "shared" / "benchmarks" / "contingent" / "clg"
