"""A non-editable install carries kb/, sim/ and planning/pddl/ as package data."""

import subprocess
import sys
import zipfile

from conftest import ROOT


def test_wheel_carries_the_kb_and_finds_it_without_the_source_tree(tmp_path):
    built = subprocess.run(
        [
            sys.executable,
            "-m",
            "pip",
            "wheel",
            "--no-deps",
            "--no-build-isolation",
            "-q",
            "-w",
            str(tmp_path),
            str(ROOT),
        ],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert built.returncode == 0, built.stderr
    [wheel] = tmp_path.glob("kbsearch-*.whl")
    names = set(zipfile.ZipFile(wheel).namelist())
    for needed in [
        "kbsearch/data/kb/kbsearch.pl",
        "kbsearch/data/kb/owl/kbsearch.owl",
        "kbsearch/data/kb/owl/shapes.ttl",
        "kbsearch/data/kb/prolog/shapes.pl",
    ]:
        assert needed in names, needed
    target = tmp_path / "site"
    subprocess.run(
        [
            sys.executable,
            "-m",
            "pip",
            "install",
            "-q",
            "--no-deps",
            "--target",
            str(target),
            str(wheel),
        ],
        check=True,
        capture_output=True,
        timeout=300,
    )
    probe = subprocess.run(
        [sys.executable, "-c", "from kbsearch import resources; print(resources.kb_entry())"],
        capture_output=True,
        text=True,
        cwd=tmp_path,
        env={"PYTHONPATH": str(target)},
        timeout=60,
    )
    assert probe.returncode == 0, probe.stderr
    entry = probe.stdout.strip()
    assert entry.startswith(str(target)) and entry.endswith("kbsearch/data/kb/kbsearch.pl")
