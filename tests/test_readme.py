"""The README's examples work: each Prolog query against a mission's snapshot, and each
`kbsearch` line's options against the command line's parser."""

import re

import pytest
import yaml

from conftest import ROOT
from kbsearch.cli import build_parser

README = (ROOT / "README.md").read_text()


def _blocks(language: str) -> list[str]:
    return re.findall(rf"```{language}\n(.*?)```", README, flags=re.S)


def _commands() -> list[str]:
    """Each `kbsearch ...` synopsis of the plain code blocks, continuation lines joined."""
    out = []
    for block in _blocks(""):
        for line in block.splitlines():
            text = line.split("#")[0].rstrip()
            if text.startswith("kbsearch "):
                out.append(text)
            elif text.startswith(" ") and out and text.strip().startswith("["):
                out[-1] += " " + text.strip()
    return out


def _subparser(words: list[str]):
    parser = build_parser()
    for word in words:
        actions = [a for a in parser._actions if a.choices and isinstance(a.choices, dict)]
        if not actions or word not in actions[0].choices:
            return parser
        parser = actions[0].choices[word]
    return parser


def test_every_documented_option_exists():
    commands = _commands()
    assert len(commands) >= 10, commands
    unknown = []
    for command in commands:
        words = command.split()[1:]
        parser = _subparser([w for w in words[:2] if not w.startswith(("-", "[", "("))])
        known = {s for a in parser._actions for s in a.option_strings}
        unknown += [
            f"{command.split()[1]} {o}"
            for o in re.findall(r"--[a-z][a-z-]*", command)
            if o not in known
        ]
    assert not unknown, unknown


@pytest.fixture(scope="module")
def mission_snapshot(tmp_path_factory):
    """The snapshot of a small planned mission, with its plans."""
    from kbsearch.mission import MissionConfig, run_mission
    from test_mission import TWINS

    folder = tmp_path_factory.mktemp("readme")
    path = folder / "twins.yaml"
    path.write_text(yaml.safe_dump(TWINS))
    result = run_mission(
        MissionConfig(path, "planned", 2, folder / "out", 900, False, pictures=False)
    )
    assert result.plans, "the mission made no plan to query"
    return folder / "out" / "kb.ttl"


@pytest.mark.slow
def test_every_prolog_example_runs_on_a_missions_snapshot(kb, mission_snapshot):
    queries = [
        line[3:].split("%")[0].strip().rstrip(".")
        for block in _blocks("prolog")
        for line in block.splitlines()
        if line.startswith("?- ")
    ]
    assert len(queries) >= 5, queries
    kb.reset()
    kb.load_snapshot(mission_snapshot)
    for query in queries:
        solution = kb.ask_one(f"with_output_to(string(_), ({query}))")
        assert solution is not None, query
