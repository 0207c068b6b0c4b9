"""Results files: JSON documents written atomically, with the machine they ran on."""

import json
import os
import platform
import time
from pathlib import Path

from kbsearch.files import write_text_atomically


def machine() -> dict:
    """Return what a reader needs to compare figures across machines."""
    return {
        "host": platform.node(),
        "python": platform.python_version(),
        "cpu_count": os.cpu_count(),
        "platform": platform.platform(),
    }


def write_results(path: Path, name: str, figures: dict) -> Path:
    """Write one benchmark's figures to ``path`` as JSON, atomically; return the path."""
    document = {
        "benchmark": name,
        "date": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
        "machine": machine(),
        "figures": figures,
    }
    path.parent.mkdir(parents=True, exist_ok=True)
    write_text_atomically(path, json.dumps(document, indent=2) + "\n")
    return path
