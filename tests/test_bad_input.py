"""Bad input, as a user gives it: one line on stderr, exit status 2, no traceback, at once.

Each case is a command line, with the files it reads written first. The cases go by
class: scenario files, scenario entries, sizes a scenario may not ask for, numbers on the
command line, PDDL files, results files, folders that cannot be written.
"""

import resource
import subprocess
import sys
import time

import pytest
import yaml

from conftest import ROOT, run_cli

S1 = yaml.safe_load((ROOT / "sim/scenarios/paper/s1.yaml").read_text())


def _scenario(**changes) -> str:
    raw = {**S1, **changes}
    return yaml.safe_dump({k: v for k, v in raw.items() if v is not None})


# An anchor chain inside one entry: nine levels of eight references each, 10^8 leaves once
# expanded (a message that quoted it whole grew the process by 40 MB/s).
CHAIN = (
    "[&a [x, x, x, x, x, x, x, x], "
    + ", ".join(f"&{chr(98 + i)} [" + ", ".join([f"*{chr(97 + i)}"] * 8) + "]" for i in range(8))
    + "]"
)

SCENARIOS = {
    "a YAML list": "- 1\n- 2\n",
    "a bare scalar": "42\n",
    "binary bytes": b"\x89PNG\r\n\x1a\n\x00\xff\xfe",
    "not YAML": "aoi: [9, 7\n",
    "empty": "",
    "target a list": _scenario(target=["TargetBox"]),
    "seed not a number": _scenario(seed="abc"),
    "seed negative": _scenario(seed=-3),
    "shapes of numbers": _scenario(shapes=[1]),
    "shapes a mapping": _scenario(shapes={"a": 1}),
    "objects a mapping": _scenario(objects={"shape": "TargetBox"}),
    "an object a list": _scenario(objects=[[1, 2]]),
    "an object's shape a list": _scenario(objects=[{"shape": ["x"], "pose": [1, 1, 0]}]),
    "a pose of words": _scenario(objects=[{"shape": "TargetBox", "pose": ["a", "b", "c"]}]),
    "a NaN pose": _scenario(objects=[{"shape": "TargetBox", "pose": [float("nan"), 1, 0]}]),
    "an infinite robot": _scenario(robot=[float("inf"), 1.0, 0.0]),
    "a negative AoI": _scenario(aoi=[-9.0, 7.0]),
    "a zero AoI": _scenario(aoi=[0.0, 7.0]),
    "an anchor chain in an entry": _scenario().replace("target: TargetBox", f"target: {CHAIN}"),
    "an unknown key": _scenario(wheels=4),
}


def _check(done, started):
    lines = done.stderr.strip().splitlines()
    assert done.returncode == 2, (done.returncode, done.stderr[-2000:])
    assert len(lines) == 1, done.stderr[-2000:]
    assert "Traceback" not in done.stderr and lines[0].startswith("kbsearch")
    assert len(lines[0]) < 400, lines[0][:400]
    # promptly, not after a hang (an anchor chain expanded, a worker waited for): the
    # bound leaves room for a loaded machine, where `report` alone took 13 s to start
    assert time.monotonic() - started < 30


@pytest.mark.parametrize("case", sorted(SCENARIOS))
def test_a_bad_scenario_is_one_line(case, tmp_path):
    path = tmp_path / "bad.yaml"
    text = SCENARIOS[case]
    path.write_bytes(text if isinstance(text, bytes) else text.encode())
    started = time.monotonic()
    _check(run_cli("render", str(path), "--top", "--out", str(tmp_path / "m.png")), started)


SPECK = {"size": [0.1, 0.1, 0.1], "pose": [1.0, 1.0, 0.0]}
TOO_MUCH = {
    "an AoI of 100 km": (_scenario(aoi=[100000.0, 100000.0]), "at most 100 m"),
    "a huge container": (
        _scenario(obstacles=[{"size": [1e9, 1, 1], "pose": [1, 1, 0]}]),
        "at most 20 m",
    ),
    "1,001 obstacles": (_scenario(obstacles=[SPECK] * 1001), "more than the 1000"),
    "201 objects": (
        _scenario(objects=[{"shape": "RedPost", "pose": [1.0, 1.0, 0.0]}] * 201),
        "more than the 200",
    ),
}


@pytest.mark.parametrize("case", sorted(TOO_MUCH))
def test_a_scenario_that_asks_too_much_is_refused_for_that(case, tmp_path):
    text, reason = TOO_MUCH[case]
    path = tmp_path / "big.yaml"
    path.write_text(text)
    started = time.monotonic()
    done = run_cli("render", str(path), "--top", "--out", str(tmp_path / "m.png"))
    _check(done, started)
    assert reason in done.stderr


NUMBERS = [
    ("run", "--seed", "-1"),
    ("run", "--seed", "abc"),
    ("run", "--seed", str(2**70)),
    ("run", "--time-limit", "nan"),
    ("run", "--time-limit", "inf"),
    ("run", "--time-limit", "-5"),
    ("run", "--time-limit", "0"),
    ("run", "--max-scenes", "0"),
    ("run", "--max-scenes", "1e9"),
    ("render", "S", "--pose", "nan,1,0", "--out", "x.png"),
    ("render", "S", "--pose", "1,2", "--out", "x.png"),
    ("scenario", "generate", "--objects", "0", "--seed", "1"),
    ("scenario", "generate", "--objects", "100000", "--seed", "1"),
    ("scenario", "generate", "--objects", "2", "--seed", "1", "--aoi", "9"),
    ("scenario", "generate", "--objects", "2", "--seed", "1", "--aoi", "9,1e9"),
    ("scenario", "generate", "--objects", "2", "--seed", "1", "--aoi", "nan,7"),
    ("plan", "d", "p", "--jobs", "0"),
    ("plan", "d", "p", "--max-hidden", "-2"),
    ("plan", "d", "p", "--time-limit", "inf"),
    ("bench", "--trials", "0"),
    ("bench", "--jobs", "-1"),
    ("bench", "--time-limit", "nan"),
    ("bench", "--suite", "papper"),
    ("bench", "--strategies", "planned,greedy"),
]


@pytest.mark.parametrize("argv", NUMBERS, ids=" ".join)
def test_a_bad_number_or_name_on_the_command_line_is_one_line(argv, tmp_path):
    argv = [str(ROOT / "sim/scenarios/paper/s1.yaml") if a == "S" else a for a in argv]
    if argv[0] == "bench":
        argv += ["--out", str(tmp_path)]
    started = time.monotonic()
    _check(run_cli(*argv), started)


def _pddl_case(tmp_path, name: str) -> list[str]:
    domain = tmp_path / "d.pddl"
    problem = tmp_path / "p.pddl"
    domain.write_text(
        "(define (domain d) (:requirements :strips) (:predicates (p))"
        " (:action a :parameters () :precondition (and) :effect (p)))"
    )
    problem.write_text("(define (problem q) (:domain d) (:init) (:goal (p)))")
    if name == "deep nesting":
        problem.write_text("(" * 100_000 + ")" * 100_000)
    elif name == "binary":
        domain.write_bytes(b"\x00\xff\xfe(define")
    elif name == "unclosed":
        problem.write_text("(define (problem q) (:domain d) (:init (oneof (p)")
    elif name == "missing file":
        problem.unlink()
    elif name == "unknown requirement":
        domain.write_text(domain.read_text().replace(":strips", ":strips :teleportation"))
    return [str(domain), str(problem)]


@pytest.mark.parametrize(
    "case", ["deep nesting", "binary", "unclosed", "missing file", "unknown requirement"]
)
def test_a_bad_pddl_file_is_one_line(case, tmp_path):
    started = time.monotonic()
    _check(run_cli("plan", *_pddl_case(tmp_path, case)), started)


@pytest.mark.parametrize("line", ["{}", "[1, 2]", '{"scenario": "s1.yaml"}', "\x00\x01"])
def test_a_results_file_without_results_is_one_line(line, tmp_path):
    results = tmp_path / "missions.jsonl"
    results.write_text(line + "\n")
    started = time.monotonic()
    _check(run_cli("report", str(results), "--out", str(tmp_path / "r")), started)


def test_an_out_folder_that_cannot_be_written_is_one_line():
    """/proc/1 takes no new files, not even from root."""
    started = time.monotonic()
    done = run_cli(
        "scenario", "generate", "--objects", "2", "--seed", "1", "--out", "/proc/1/s.yaml"
    )
    _check(done, started)


def test_a_full_disk_is_one_line(tmp_path):
    """A file-size limit makes a large write fail as a full disk does (Python ignores
    SIGXFSZ, so the write gets EFBIG)."""

    def small_files():
        resource.setrlimit(resource.RLIMIT_FSIZE, (4096, 4096))

    started = time.monotonic()
    done = subprocess.run(
        [sys.executable, "-m", "kbsearch", "export-owl", "--out", str(tmp_path / "kb.owl")],
        capture_output=True,
        text=True,
        timeout=120,
        preexec_fn=small_files,
    )
    _check(done, started)
    assert not list(tmp_path.iterdir())  # no half-written file is left


@pytest.mark.parametrize(
    "library",
    [b"\xff\xfe\x00 not text", b"@prefix broken", b"shape:X a kbs:Shape .", None],
    ids=["binary", "not turtle", "unknown prefix", "missing"],
)
def test_a_bad_shape_library_is_one_line(library, tmp_path):
    if library is not None:
        (tmp_path / "extra.ttl").write_bytes(library)
    scenario = (ROOT / "sim/scenarios/paper/s1.yaml").read_text() + "shapes: [extra.ttl]\n"
    (tmp_path / "s.yaml").write_text(scenario)
    started = time.monotonic()
    _check(
        run_cli("render", str(tmp_path / "s.yaml"), "--top", "--out", str(tmp_path / "m.png")),
        started,
    )


@pytest.mark.parametrize(
    "snapshot",
    [
        b"\x00\x01\x02",
        b"<a> <b> .",
        b'<http://a> <http://b> "x"^^<http://www.w3.org/2001/XMLSchema#integer> .',
    ],
    ids=["binary", "not turtle", "an integer of letters"],
)
def test_a_bad_snapshot_is_one_line(snapshot, tmp_path):
    (tmp_path / "kb.ttl").write_bytes(snapshot)
    started = time.monotonic()
    _check(run_cli("export-owl", "--load", str(tmp_path / "kb.ttl")), started)
