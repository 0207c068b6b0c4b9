"""Check that every part kbsearch needs is installed: ``python -m kbsearch.doctor``.

`make setup` ends with this check, so a missing piece fails the set-up
rather than a test later on. It looks the packages up without importing
them, so that each heavy dependency stays imported in one place.
"""

import importlib.util
import shutil
import sys

PACKAGES = {
    "pyswip": "pyswip",
    "fcl": "python-fcl",
    "mujoco": "mujoco",
    "cv2": "opencv-python-headless",
    "rdflib": "rdflib",
    "up_fast_downward": "up-fast-downward",
    "yaml": "pyyaml",
    "scipy": "scipy",
    "foxglove": "foxglove-sdk",
    "mcap": "mcap",
    "mcap_protobuf": "mcap-protobuf-support",
}
PROGRAMS = {"swipl": "Debian's swi-prolog-nox", "java": "Debian's default-jre-headless"}


def problems() -> list[str]:
    """Return one line for each missing part."""
    missing = [
        f"Python package {dist} (import {module}) is missing"
        for module, dist in PACKAGES.items()
        if importlib.util.find_spec(module) is None
    ]
    missing += [
        f"program {program} ({source}) is not on the PATH"
        for program, source in PROGRAMS.items()
        if shutil.which(program) is None
    ]
    return missing


def main() -> int:
    """Print what is missing; return 0 when nothing is."""
    found = problems()
    for line in found:
        print(f"kbsearch doctor: {line}", file=sys.stderr)
    if not found:
        print("kbsearch doctor: every part is installed")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
