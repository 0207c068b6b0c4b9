"""The ``kbsearch`` command.

Every error a user can cause is a KbsearchError; it is printed as one line
on stderr with exit status 2, never as a traceback.
"""

import argparse
import math
import sys
from pathlib import Path

from kbsearch.errors import KbsearchError


def _open_kb(snapshot: Path | None):
    from kbsearch.kb import KnowledgeBase

    kb = KnowledgeBase()
    if snapshot is not None:
        kb.load_snapshot(snapshot)
    return kb


def cmd_repl(args: argparse.Namespace) -> int:
    """Open the SWI-Prolog toplevel with the KB loaded and the callbacks registered."""
    _open_kb(args.load).toplevel()
    return 0


def cmd_export_owl(args: argparse.Namespace) -> int:
    """Write the TBox and ABox as OWL."""
    from kbsearch.owl import export_owl

    text = export_owl(_open_kb(args.load), args.format, args.out)
    if args.out is None:
        sys.stdout.write(text)
    return 0


def cmd_plan(args: argparse.Namespace) -> int:
    """Solve a contingent PDDL problem online or offline; exit 0 solved, 1 not."""
    import json

    from kbsearch.contingent.planners import make_planner
    from kbsearch.contingent.solve import solve_files

    summary = solve_files(
        args.domain,
        args.problem,
        args.hidden,
        mode=args.mode,
        planner=make_planner(args.planner, args.time_limit),
        max_hidden=args.max_hidden,
        out=args.out,
        jobs=args.jobs,
        check=args.validate,
    )
    if args.json:
        print(json.dumps(summary.as_dict()))
    else:
        verdict = "solved" if summary.solved else "NOT solved"
        print(
            f"{args.problem}: {verdict} ({summary.mode}): {summary.hidden_states} hidden states, "
            f"{summary.steps} steps, {summary.replans} replans, {summary.planner_calls} planner "
            f"calls, {summary.time_s:.2f} s ({summary.planner_s:.2f} s planning)"
        )
        if summary.validated is not None:
            print(
                "validated: plan replayed in the PDDL, every step and the goal hold"
                if summary.validated
                else f"NOT validated: {summary.validation_failure}"
            )
    return 0 if summary.solved and summary.validated is not False else 1


def _pose(text: str):
    from kbsearch.geometry import Pose2D

    try:
        x, y, yaw = (float(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"expected X,Y,YAW (metres, radians), found {text[:40]!r}"
        ) from None
    if not all(math.isfinite(v) and abs(v) <= 1e4 for v in (x, y, yaw)):
        raise argparse.ArgumentTypeError(f"expected finite X,Y,YAW, found {text[:40]!r}")
    return Pose2D(x, y, yaw)


def _whole(low: int, high: int):
    """An argument type: a whole number from ``low`` to ``high``."""

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(
                f"expected a whole number, found {text[:40]!r}"
            ) from None
        if not low <= value <= high:
            raise argparse.ArgumentTypeError(f"expected {low} to {high}, found {value}")
        return value

    return parse


def _seconds(high: float):
    """An argument type: a positive, finite number of seconds, at most ``high``."""

    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected seconds, found {text[:40]!r}") from None
        if not (math.isfinite(value) and 0 < value <= high):
            raise argparse.ArgumentTypeError(
                f"expected more than 0 and at most {high:g} s, found {text[:40]}"
            )
        return value

    return parse


def _area(text: str) -> tuple[float, float]:
    """An argument type: the AoI as WIDTH,DEPTH in metres, each 4 to 100."""
    try:
        width, depth = (float(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected WIDTH,DEPTH, found {text[:40]!r}") from None
    if not all(4.0 <= v <= 100.0 for v in (width, depth)):
        raise argparse.ArgumentTypeError(f"expected 4 to 100 m each side, found {text[:40]}")
    return width, depth


#: the keys of kbsearch.mission.executive.STRATEGIES, named here so that parsing the
#: command line imports no simulator (a test checks that the two agree)
STRATEGY_NAMES = (
    "planned",
    "planned-paper",
    "planned-knowledge",
    "planned-no-branch",
    "reactive",
    "frontier",
)
SEED = _whole(0, 2**63 - 1)
JOBS = _whole(1, 64)


class _Parser(argparse.ArgumentParser):
    """Usage errors as one line and exit status 2, like every other error."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: error: {message}\n")


def cmd_render(args: argparse.Namespace) -> int:
    """Draw a scenario from above, or render the robot's camera at a pose."""
    import numpy as np

    from kbsearch.loading import open_scenario

    loaded = open_scenario(args.scenario)  # a bad scenario is refused before matplotlib loads
    from kbsearch.mission import pictures

    if args.top:
        pictures.save_scenario_map(args.out, loaded.scenario, loaded.library, loaded.palette)
    else:
        from kbsearch.world.sim import SimulatedWorld

        with SimulatedWorld(
            loaded.scenario, loaded.library, loaded.palette, np.random.default_rng(args.seed)
        ) as world:
            world.teleport(args.pose)
            p = args.pose
            pictures.save_rgbd(
                args.out,
                world.capture(),
                f"{loaded.scenario.name} from ({p.x:g}, {p.y:g}, yaw {p.yaw:g})",
            )
    print(f"wrote {args.out}")
    return 0


def cmd_scenario_generate(args: argparse.Namespace) -> int:
    """Write a random valid scenario as YAML."""
    import numpy as np
    import yaml

    from kbsearch.experiment.generate import generate_scenario
    from kbsearch.files import check_writable, write_text_atomically
    from kbsearch.kb import KnowledgeBase, queries

    if args.out is not None:
        check_writable(args.out)  # before the seconds that making the scenario takes
    kb = KnowledgeBase()
    kb.reset()
    beside = (args.out.parent if args.out else Path.cwd()).resolve()
    for library_file in args.shapes:
        kb.load_shapes(beside / library_file)
    library = queries.shape_library(kb)
    name = args.name or f"generated-{args.objects}-{args.seed}"
    raw = generate_scenario(
        args.objects,
        np.random.default_rng(args.seed),
        library,
        name,
        target=args.target,
        aoi=args.aoi,
        layout=args.layout,
        shapes=tuple(args.shapes),
    )
    command = f"kbsearch scenario generate --objects {args.objects} --seed {args.seed}"
    for flag, value, default in (
        ("--aoi", ",".join(f"{v:g}" for v in args.aoi), "9,7"),
        ("--layout", args.layout, "rows"),
        ("--target", args.target, "TargetBox"),
    ):
        command += f" {flag} {value}" if value != default else ""
    command += "".join(f" --shapes {library_file}" for library_file in args.shapes)
    command += f" --name {args.name}" if args.name else ""
    text = f"# {command}\n" + yaml.safe_dump(raw, sort_keys=False, default_flow_style=None)
    if args.out is None:
        sys.stdout.write(text)
    else:
        write_text_atomically(args.out, text)
        print(f"wrote {args.out}")
    return 0


def cmd_run(args: argparse.Namespace) -> int:
    """Run one search mission; exit 0 when the target is found, 1 when not."""
    from kbsearch.mission.executive import MissionConfig, run_mission
    from kbsearch.mission.output import clear_mission
    from kbsearch.resources import sim_dir

    scenario = args.scenario or sim_dir() / "scenarios" / "paper" / "s4.yaml"
    out = args.out or Path("results") / f"run-{scenario.stem}-{args.strategy}-{args.seed}"
    clear_mission(out, args.force)
    result = run_mission(
        MissionConfig(
            scenario,
            args.strategy,
            args.seed,
            out,
            args.time_limit,
            not args.no_compute_time,
            max_scenes=args.max_scenes,
            planner=args.planner,
            progress=sys.stderr.isatty() or args.progress,
            pictures=not args.no_pictures,
            record=not args.no_record,
            live_port=args.port if args.live else None,
            live_host=args.host,
        )
    )
    print(("\n" if sys.stderr.isatty() else "") + result.summary_line())
    print(f"wrote {out}/result.json")
    if result.outcome == "error":
        print(f"kbsearch: mission failed: {result.error}", file=sys.stderr)
    return 0 if result.outcome == "found" else 1


def cmd_record_info(args: argparse.Namespace) -> int:
    """Print a recording's channels, message counts and time span, read back with mcap."""
    import json

    from kbsearch.mission.playback import describe

    info = describe(args.mission)
    if args.picture is not None:
        from kbsearch.mission.pictures import save_recording_picture
        from kbsearch.mission.playback import last_moment

        save_recording_picture(args.picture, last_moment(args.mission))
    if args.json:
        print(json.dumps(info))
        return 0
    print(
        f"{info['file']}: {info['messages']} messages, mission time "
        f"{info['start_s']:.1f} to {info['end_s']:.1f} s"
    )
    for topic, channel in info["channels"].items():
        print(f"  {topic:22s} {channel['schema']:22s} {channel['messages']:7d}")
    return 0


BENCHMARKS = ("kb", "world", "perception", "belief", "planner", "search", "recording")


def cmd_bench(args: argparse.Namespace) -> int:
    """Run component benchmarks and write each one's figures to a results file."""
    import importlib
    import json

    from kbsearch.experiment.results import write_results

    strategies = tuple(args.strategies.split(","))
    unknown = set(strategies) - set(STRATEGY_NAMES)
    if unknown:
        raise KbsearchError(f"unknown strategies {', '.join(sorted(unknown))[:80]}")
    target = args.target or ("missions" if args.suite else "all")
    if target == "missions":
        from kbsearch.experiment import bench_missions

        summary = bench_missions.run(
            args.out / "missions.jsonl",
            args.suite or "paper",
            strategies,
            args.trials,
            args.jobs,
            args.time_limit,
            args.resume,
            args.scheduler,
            max_scenes=args.max_scenes,
        )
        print(json.dumps(summary, indent=1))
        return 0
    names = BENCHMARKS if target == "all" else (target,)
    for name in names:
        module = importlib.import_module(f"kbsearch.experiment.bench_{name}")
        path = args.out / f"bench-{name}.json"
        figures = module.run(out=path)
        write_results(path, name, figures)
        print(f"bench {name}: wrote {path}")
        for key, value in figures.items():
            if key == "rows":
                continue
            print(f"  {key}: {value:.4g}" if isinstance(value, float) else f"  {key}: {value}")
    return 0


def cmd_report(args: argparse.Namespace) -> int:
    """Print the sweep's markdown tables; write them and the figures."""
    from kbsearch.experiment.report import write_report

    if not args.results.is_file():
        raise KbsearchError(f"{args.results}: no such results file")
    text, written = write_report(args.results, args.out or args.results.parent, not args.no_oracle)
    print(text, end="")
    print("wrote " + ", ".join(str(p) for p in written))
    return 0


def cmd_draw_plan(args: argparse.Namespace) -> int:
    """Draw one round's search plan of a mission over the top-down map."""
    import json

    from kbsearch.loading import open_scenario
    from kbsearch.mission import pictures
    from kbsearch.mission.output import PDDL_FOLDER, read_mission

    result, _ = read_mission(args.mission)
    rounds = sorted(
        (args.mission / PDDL_FOLDER).glob("search-*.plan.json"),
        key=lambda p: int(p.name.split("-")[1].split(".")[0]),
    )
    if not rounds:
        raise KbsearchError(f"{args.mission}: the mission kept no plans")
    chosen = (
        [p for p in rounds if p.name == f"search-{args.round}.plan.json"]
        if args.round
        else rounds[-1:]
    )
    if not chosen:
        raise KbsearchError(f"{args.mission}: no plan of round {args.round}")
    loaded = open_scenario(Path(result.scenario))
    document = json.loads(chosen[0].read_text())
    out = args.out or chosen[0].with_suffix(".png")
    pictures.save_plan_map(out, loaded.scenario, loaded.library, loaded.palette, document)
    print(f"wrote {out}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    """Return the argument parser of every subcommand."""
    parser = _Parser(prog="kbsearch", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    repl = sub.add_parser("repl", help="the Prolog toplevel over the KB")
    repl.add_argument("--load", type=Path, metavar="SNAPSHOT", help="a KB snapshot (Turtle)")
    repl.set_defaults(run=cmd_repl)

    export = sub.add_parser("export-owl", help="write the ontology (TBox and ABox) as OWL")
    export.add_argument("--load", type=Path, metavar="SNAPSHOT", help="a KB snapshot (Turtle)")
    export.add_argument("--format", choices=["xml", "turtle"], default="xml")
    export.add_argument("--out", type=Path, metavar="FILE", help="default: standard output")
    export.set_defaults(run=cmd_export_owl)

    run = sub.add_parser("run", help="run one search mission")
    run.add_argument("scenario", type=Path, nargs="?", help="default: sim/scenarios/paper/s4.yaml")
    run.add_argument("--strategy", choices=STRATEGY_NAMES, default="planned")
    run.add_argument("--seed", type=SEED, default=0)
    run.add_argument("--out", type=Path, metavar="DIR")
    run.add_argument(
        "--force", action="store_true", help="replace the mission an --out folder holds"
    )
    run.add_argument("--time-limit", type=_seconds(864_000), default=1800.0, metavar="S")
    run.add_argument(
        "--max-scenes", type=_whole(1, 100_000), default=500, metavar="N", help="the scene cap"
    )
    run.add_argument(
        "--no-compute-time",
        action="store_true",
        help="leave compute time out of mission time, for exact repeatability",
    )
    run.add_argument("--planner", choices=["fd", "ff"], default="fd")
    run.add_argument("--progress", action="store_true", help="show progress even when piped")
    run.add_argument("--no-pictures", action="store_true", help="skip map.png and mission.gif")
    run.add_argument("--no-record", action="store_true", help="skip mission.mcap")
    run.add_argument(
        "--live", action="store_true", help="serve the recording live (Foxglove WebSocket)"
    )
    run.add_argument("--port", type=_whole(0, 65535), default=8765, metavar="N", help="for --live")
    run.add_argument(
        "--host", default="127.0.0.1", help="for --live: the address to bind (default loopback)"
    )
    run.set_defaults(run=cmd_run)

    info = sub.add_parser("record-info", help="the channels, counts and time span of a recording")
    info.add_argument("mission", type=Path, metavar="MISSION_DIR", help="or a .mcap file")
    info.add_argument("--json", action="store_true", help="print one JSON object")
    info.add_argument(
        "--picture", type=Path, metavar="FILE.png", help="draw the map and scenes at its end"
    )
    info.set_defaults(run=cmd_record_info)

    render = sub.add_parser("render", help="draw a scenario, or render the camera at a pose")
    render.add_argument("scenario", type=Path)
    view = render.add_mutually_exclusive_group(required=True)
    view.add_argument("--pose", type=_pose, metavar="X,Y,YAW")
    view.add_argument("--top", action="store_true", help="a top-down overview")
    render.add_argument("--out", type=Path, required=True, metavar="FILE.png")
    render.add_argument("--seed", type=SEED, default=0, help="depth noise")
    render.set_defaults(run=cmd_render)

    scenario = sub.add_parser("scenario", help="make scenarios")
    scenario_sub = scenario.add_subparsers(dest="action", required=True, metavar="ACTION")
    generate = scenario_sub.add_parser("generate", help="write a random valid scenario")
    generate.add_argument("--objects", type=_whole(1, 60), required=True, metavar="N")
    generate.add_argument("--seed", type=SEED, required=True, metavar="S")
    generate.add_argument("--name")
    generate.add_argument(
        "--aoi", type=_area, default=(9.0, 7.0), metavar="W,D", help="the area, in metres"
    )
    generate.add_argument("--layout", default="rows", help="rows, corridor, dead-ends or warehouse")
    generate.add_argument("--target", default="TargetBox", metavar="SHAPE")
    generate.add_argument(
        "--shapes",
        action="append",
        default=[],
        metavar="FILE",
        help="a shape library of the scenario's own, beside --out (may be repeated)",
    )
    generate.add_argument("--out", type=Path, metavar="FILE")
    generate.set_defaults(run=cmd_scenario_generate)

    plan = sub.add_parser("plan", help="solve a contingent PDDL problem")
    plan.add_argument("domain", type=Path)
    plan.add_argument("problem", type=Path)
    plan.add_argument("--hidden", type=Path, metavar="FILE", help="hidden initial states")
    plan.add_argument("--max-hidden", type=_whole(1, 100_000), default=20, metavar="N")
    plan.add_argument("--mode", choices=["online", "offline"], default="online")
    plan.add_argument("--planner", choices=["fd", "ff"], default="fd")
    plan.add_argument(
        "--time-limit", type=_seconds(86_400), default=60.0, metavar="S", help="per planner call"
    )
    plan.add_argument(
        "--jobs", type=JOBS, default=1, metavar="N", help="processes for the online runs"
    )
    plan.add_argument("--out", type=Path, metavar="DIR")
    plan.add_argument("--json", action="store_true", help="print one JSON object")
    plan.add_argument(
        "--validate",
        action="store_true",
        help="replay every run or branch in its hidden state, apart from the planner",
    )
    plan.set_defaults(run=cmd_plan)

    bench = sub.add_parser("bench", help="measure the components; write results files")
    bench.add_argument(
        "target",
        choices=["all", *BENCHMARKS, "missions"],
        nargs="?",
        help="a component, or missions over a suite (the default with --suite; else all)",
    )
    bench.add_argument("--suite", help="missions: paper (the default), scaling, search or a FILE")
    bench.add_argument("--strategies", default="planned,reactive")
    bench.add_argument("--trials", type=_whole(1, 1000), default=5)
    bench.add_argument("--jobs", type=JOBS, default=2, help="local processes")
    bench.add_argument("--scheduler", metavar="tcp://HOST:PORT", help="a Dask scheduler")
    bench.add_argument("--time-limit", type=_seconds(864_000), default=1800.0, metavar="S")
    bench.add_argument(
        "--max-scenes", type=_whole(1, 100_000), default=500, metavar="N", help="the scene cap"
    )
    bench.add_argument(
        "--resume", action="store_true", help="go on with the trials the results file holds"
    )
    bench.add_argument("--out", type=Path, default=Path("results"), metavar="DIR")
    bench.set_defaults(run=cmd_bench)

    draw = sub.add_parser("draw-plan", help="draw a mission's search plan over the map")
    draw.add_argument("mission", type=Path, help="a mission's output folder")
    draw.add_argument("--round", type=int, metavar="N", help="default: the last round")
    draw.add_argument("--out", type=Path, metavar="FILE.png")
    draw.set_defaults(run=cmd_draw_plan)

    report = sub.add_parser("report", help="tables and figures from a mission sweep")
    report.add_argument("results", type=Path, help="a results file (JSON lines)")
    report.add_argument("--out", type=Path, metavar="DIR", help="default: beside RESULTS")
    report.add_argument("--no-oracle", action="store_true", help="skip the oracle times")
    report.set_defaults(run=cmd_report)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Run the command line; return the exit status."""
    args = build_parser().parse_args(argv)
    try:
        return args.run(args)
    except KbsearchError as error:
        print(f"kbsearch: error: {error}", file=sys.stderr)
        return 2
    except OSError as error:  # a folder that cannot be written, a full disk, ...
        where = f"{error.filename}: " if error.filename else ""
        print(f"kbsearch: error: {where}{error.strerror or error}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("kbsearch: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
