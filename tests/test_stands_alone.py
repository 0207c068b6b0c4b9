"""The repository stands alone: no test reads outside the checkout, and the planner's tests
pass in a clone with nothing beside it."""

import os
import re
import subprocess
import sys

from conftest import ROOT

#: The folder beside a checkout that the reference material lives in, spelled apart so that
#: a grep for tests that read it does not find this test, which looks for them.
BESIDE = "sha" + "red"


def test_no_test_names_a_path_outside_the_checkout():
    outside = re.compile(
        "|".join([rf"\.\./{BESIDE}", f'"{BESIDE}"', f"'{BESIDE}'", "clg" + "_dir", "KBSEARCH_CLG"])
    )
    found = [
        f"{path.name}:{number}"
        for path in sorted((ROOT / "tests").glob("*.py"))
        if path.name != "test_stands_alone.py"
        for number, line in enumerate(path.read_text().splitlines(), start=1)
        if outside.search(line)
    ]
    assert not found, found


def test_the_planner_tests_pass_in_a_clone_with_nothing_beside_it(tmp_path):
    """A clone of the last commit, alone in an empty folder: the tests that once read the
    CLG benchmarks now make their own instances."""
    clone = tmp_path / "alone" / "kbsearch"
    subprocess.run(
        ["git", "clone", "--quiet", "--no-hardlinks", str(ROOT), str(clone)],
        check=True,
        timeout=120,
    )
    assert not (clone.parent.parent / BESIDE).exists()
    env = {k: v for k, v in os.environ.items() if k != "KBSEARCH_CLG"}
    env["PYTHONPATH"] = str(clone / "src")
    done = subprocess.run(
        [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider"]
        + ["tests/test_pddl_reader.py", "tests/test_contingent.py"],
        cwd=clone,
        env=env,
        capture_output=True,
        text=True,
        timeout=900,
    )
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-2000:]
    assert re.search(r"\d+ passed", done.stdout)
