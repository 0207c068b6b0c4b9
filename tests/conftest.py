"""Shared fixtures: the one KB of the test process, emptied around each test."""

import subprocess
import sys
from pathlib import Path

import pytest

from kbsearch.kb import KnowledgeBase

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="session")
def own():
    """The project's own contingent instances (kbsearch.contingent.families), written once:
    the tests need nothing beside the checkout."""
    import tempfile

    from kbsearch.contingent.families import write_small

    root = Path(tempfile.mkdtemp(prefix="kbsearch-instances-"))
    write_small(root)
    return root


@pytest.fixture
def kb():
    """The process's KB with an empty ABox."""
    base = KnowledgeBase()
    base.reset()
    yield base
    base.reset()


def run_cli(
    *args: str, stdin: str | None = None, timeout: float = 120, env: dict | None = None
) -> subprocess.CompletedProcess:
    """Run ``kbsearch`` in a fresh process, as a user would."""
    return subprocess.run(
        [sys.executable, "-m", "kbsearch", *args],
        input=stdin,
        capture_output=True,
        text=True,
        timeout=timeout,
        env=env,
    )
