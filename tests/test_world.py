"""The simulated world: scenario checks, rendering, depth, motion, the clock, ground truth."""

import copy

import numpy as np
import pytest
import yaml

from conftest import ROOT, run_cli
from kbsearch.errors import ScenarioError
from kbsearch.experiment.generate import generate_scenario
from kbsearch.experiment.truth import undiscernible_from
from kbsearch.geometry import Pose2D
from kbsearch.kb import KnowledgeBase, queries
from kbsearch.loading import open_scenario
from kbsearch.world.scenario import check_scenario
from kbsearch.world.sim import SimulatedWorld, _hidden_share, depth_sigma

BASE = {
    "name": "test",
    "aoi": [9.0, 7.0],
    "robot": [1.0, 1.0, 0.0],
    "target": "TargetBox",
    "objects": [{"shape": "TargetBox", "pose": [4.0, 1.0, 0.0]}],
    "obstacles": [{"size": [1.0, 0.6, 1.0], "pose": [6.0, 1.0, 0.0]}],
}


@pytest.fixture(scope="module")
def library():
    return queries.shape_library(KnowledgeBase())


@pytest.fixture(scope="module")
def palette():
    return queries.palette(KnowledgeBase())


def scenario(library, **changes):
    raw = copy.deepcopy(BASE)
    raw.update(changes)
    return check_scenario(raw, library)


def world(library, palette, seed=0, **changes):
    return SimulatedWorld(
        scenario(library, **changes), library, palette, np.random.default_rng(seed)
    )


@pytest.mark.parametrize(
    "changes, reason",
    [
        ({"colour": "red"}, "colour: unknown key"),
        (
            {
                "objects": [
                    {"shape": "TargetBox", "pose": [4, 1, 0]},
                    {"shape": "Teapot", "pose": [5, 5, 0]},
                ]
            },
            "unknown shape 'Teapot'",
        ),
        ({"objects": [{"shape": "TargetBox", "pose": [8.9, 1, 0]}]}, "outside the AoI"),
        ({"obstacles": [{"size": [1, 1, 1], "pose": [4.2, 1.0, 0]}]}, "overlaps"),
        ({"objects": [{"shape": "RedPost", "pose": [4, 1, 0]}]}, "exactly one TargetBox"),
        (
            {
                "objects": [
                    {"shape": "TargetBox", "pose": [4, 1, 0]},
                    {"shape": "TargetBox", "pose": [4, 4, 0]},
                ]
            },
            "found 2",
        ),
        ({"robot": [4.0, 1.1, 0.0]}, r"the start is inside objects\[0\]"),
        ({"robot": [0.1, 1.0, 0.0]}, "against its wall"),
        ({"objects": [{"shape": "TargetBox", "pose": [4, 1]}]}, "expected a list of 3 numbers"),
        (
            {"objects": [{"shape": "TargetBox", "pose": [4, 1, 0], "scale": 2}]},
            "unknown key 'scale'",
        ),
    ],
)
def test_scenario_refusals(library, changes, reason):
    with pytest.raises(ScenarioError, match=reason):
        scenario(library, **changes)


def test_bad_scenario_is_one_line_and_status_2(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump({**BASE, "target": "Teapot"}))
    done = run_cli("render", str(bad), "--top", "--out", str(tmp_path / "x.png"))
    assert done.returncode == 2
    assert done.stderr.count("\n") == 1 and "target: unknown shape 'Teapot'" in done.stderr
    bad.write_text("aoi: [9, 7\nrobot: x\n")
    done = run_cli("render", str(bad), "--top", "--out", str(tmp_path / "x.png"))
    assert done.returncode == 2 and "not valid YAML" in done.stderr


def test_every_face_renders_in_its_own_colour(library, palette):
    names = sorted(palette)
    rgb = np.array([[int(palette[n][i : i + 2], 16) for i in (1, 3, 5)] for n in names], float)
    checked = 0
    for shape_name, shape in library.items():
        objects = [{"shape": shape_name, "pose": [4.5, 3.5, 0.0]}]
        if shape_name != "TargetBox":
            objects.append({"shape": "TargetBox", "pose": [8.0, 6.5, 0.0]})
        w = world(library, palette, objects=objects, obstacles=[], robot=[1.0, 1.0, 0.0])
        for j, face in enumerate(shape.faces):
            normal = face.normal()
            centre = face.placement.position + np.array([4.5, 3.5, 0.0])
            if normal[2] > 0.5:
                if centre[2] > 0.45:
                    continue  # a top above the camera cannot be seen from the floor
                horizontal, distance = np.array([1.0, 0.3]), 0.9
            else:
                horizontal, distance = normal[:2], 1.4
            horizontal = horizontal / np.linalg.norm(horizontal)
            x, y = centre[:2] + horizontal * distance
            w.teleport(Pose2D(x, y, float(np.arctan2(-horizontal[1], -horizontal[0]))))
            seg = w.render_segmentation()
            mask = seg == w.face_geom(0, j)
            assert mask.sum() > 30, (shape_name, face.iri)
            image, _ = w.render_rgbd()
            mean = image[mask].astype(float).mean(axis=0)
            seen = names[
                int(
                    np.argmin(
                        np.linalg.norm(
                            rgb / rgb.max(axis=1, keepdims=True) - mean / mean.max(), axis=1
                        )
                    )
                )
            ]
            assert seen == face.colour, (shape_name, face.iri, mean)
            checked += 1
        w.close()
    assert checked >= 40


def test_depth_matches_the_distance_to_a_wall(library, palette):
    w = world(library, palette, robot=[6.0, 5.0, 0.0], obstacles=[])
    frame = w.capture()
    distance = 9.0 - frame.camera.position[0]
    centre = frame.depth[100:140, 140:180]
    assert np.isfinite(centre).all()
    assert abs(float(np.median(centre)) - distance) < 0.01
    assert 0.6 < float(np.std(centre)) / depth_sigma(distance) < 1.5
    far = world(library, palette, robot=[1.0, 5.0, 0.0], obstacles=[]).capture()
    assert np.isnan(far.depth[120, 160])  # the wall at 8 m is out of range
    assert np.isnan(far.depth[5, 160])  # and so is the sky


def test_a_face_nearer_than_the_range_is_no_window_in_a_large_world(library, palette):
    """In a 30 x 20 m world, a container 0.3 m in front of the camera gives no depth (it is
    nearer than the camera's range); it is not clipped away to show what lies behind."""
    w = world(
        library,
        palette,
        aoi=[30.0, 20.0],
        robot=[1.0, 5.0, 0.0],
        objects=[{"shape": "TargetBox", "pose": [4.0, 5.0, 0.0]}],
        obstacles=[{"size": [0.2, 2.0, 1.0], "pose": [1.55, 5.0, 0.0]}],
    )
    ahead = w.capture().depth[100:140, 140:180]
    assert 0.25 < 1.45 - w.camera_pose().position[0] < 0.5
    assert np.isnan(ahead).all()


def test_intrinsics_project_the_camera_axis_to_the_centre(library, palette):
    k = world(library, palette).intrinsics()
    assert (k.cx, k.cy) == (160, 120)
    assert np.isclose(2 * np.degrees(np.arctan(120 / k.fy)), 43.0)


def test_a_move_into_a_container_stops_in_front_of_it(library, palette):
    w = world(
        library,
        palette,
        robot=[5.0, 3.0, 0.0],
        objects=[{"shape": "TargetBox", "pose": [2.0, 6.0, 0.0]}],
        obstacles=[{"size": [1.0, 2.0, 1.0], "pose": [7.0, 3.0, 0.0]}],
    )
    result = w.follow([Pose2D(6.0, 3.0, 0.0), Pose2D(8.0, 3.0, 0.0)])
    assert not result.completed and result.failed_step == 1
    # The container's face is at x = 6.5; the base has a radius of 0.18 m.
    assert 6.5 - 0.18 - 0.05 <= result.pose.x <= 6.5 - 0.18
    assert w.pose() == result.pose


def test_the_clock_adds_motion_turns_and_dwell(library, palette):
    w = world(
        library,
        palette,
        robot=[1.0, 3.0, 0.0],
        obstacles=[],
        objects=[{"shape": "TargetBox", "pose": [6.0, 6.0, 0.0]}],
    )
    result = w.follow([Pose2D(4.0, 3.0, 0.0), Pose2D(4.0, 4.5, np.pi)])
    assert result.completed
    turns = np.pi / 2 + np.pi / 2  # to face +y, then to face -x
    assert np.isclose(w.clock(), 4.5 / 0.3 + turns / 0.8)
    w.capture()
    w.capture()
    assert np.isclose(w.clock(), 4.5 / 0.3 + turns / 0.8 + 2.0)


def test_ground_truth_tells_complete_from_occluded_faces(library, palette):
    # The post stands between the camera and part of the target's back face.
    w = world(
        library,
        palette,
        robot=[1.2, 3.0, 0.0],
        obstacles=[],
        objects=[
            {"shape": "TargetBox", "pose": [4.0, 3.0, 0.0]},
            {"shape": "RedPost", "pose": [3.2, 3.1, 0.0]},
        ],
    )
    sightings = {(s.object_index, s.face_index): s for s in w.visible_faces()}
    front = next(j for j, f in enumerate(library["TargetBox"].faces) if f.iri.endswith("_back"))
    assert sightings[(0, front)].pixels > 0 and not sightings[(0, front)].complete
    post = next(j for j, f in enumerate(library["RedPost"].faces) if f.iri.endswith("_back"))
    assert sightings[(1, post)].complete


def test_a_face_with_a_sliver_hidden_is_not_seen_whole():
    """Ground truth counts a face complete only when every pixel inside its outline shows
    it; a post hiding 4 % of it (which a share-of-pixels rule of 92 % would pass) fails."""
    seg = np.full((100, 100), -1)
    seg[20:80, 20:80] = 7
    outline = np.array([[20, 20], [80, 20], [80, 80], [20, 80]], float)
    assert _hidden_share(seg, outline, 7) == 0.0
    seg[20:80, 76:80] = 3  # a post in front of the right edge
    assert 0.03 < _hidden_share(seg, outline, 7) < 0.06


@pytest.mark.parametrize("number", range(1, 9))
def test_paper_scenarios_load_and_render(number):
    loaded = open_scenario(ROOT / "sim" / "scenarios" / "paper" / f"s{number}.yaml")
    assert len(loaded.scenario.objects) == [2, 3, 4, 4, 5, 6, 7, 8][number - 1]
    assert len(loaded.scenario.obstacles) >= 4
    with SimulatedWorld(
        loaded.scenario, loaded.library, loaded.palette, np.random.default_rng(0)
    ) as w:
        frame = w.capture()
        assert frame.rgb.std() > 10 and np.isfinite(frame.depth).mean() > 0.2
    # The target can be told from every other shape of the library, from some view.
    assert undiscernible_from(loaded.scenario, loaded.library) == []


@pytest.mark.parametrize("objects", [12, 16, 24])
def test_generated_scenarios_are_valid(library, objects):
    raw = generate_scenario(objects, np.random.default_rng(objects), library, "g")
    s = check_scenario(raw, library)
    assert len(s.objects) == objects and sum(o.shape == "TargetBox" for o in s.objects) == 1
    assert undiscernible_from(s, library) == []


@pytest.mark.parametrize("layout", ["corridor", "dead-ends", "warehouse"])
def test_generated_layouts_are_valid_in_a_larger_area(library, layout):
    raw = generate_scenario(
        6, np.random.default_rng(3), library, "g", aoi=(12.0, 8.0), layout=layout
    )
    s = check_scenario(raw, library)
    assert s.aoi == (12.0, 8.0) and len(s.objects) == 6 and len(s.obstacles) >= 3
    assert undiscernible_from(s, library) == []


def test_an_unknown_layout_is_refused(library):
    with pytest.raises(ScenarioError, match="unknown layout 'maze'"):
        generate_scenario(3, np.random.default_rng(0), library, "g", layout="maze")


def _suite(name: str, size: int, objects: tuple[int, int], areas: tuple) -> tuple:
    """A generated suite's files and scenarios, checked for their number, their fewest and
    most objects and their smallest and largest areas."""
    files = sorted((ROOT / "sim" / "scenarios" / name).glob(f"{name}*.yaml"))
    assert len(files) == size
    loaded = [open_scenario(f) for f in files]
    counts = [len(x.scenario.objects) for x in loaded]
    assert (min(counts), max(counts)) == objects
    assert set(areas) <= {tuple(x.scenario.aoi) for x in loaded}
    return files, loaded


def test_the_search_suite_spans_what_it_promises():
    """24 scenarios, 3 to 14 objects, 9 x 7 up to 18 x 12 m, the three layouts, some with
    shapes of their own; each loads, and its header is the command that made it."""
    files, loaded = _suite("search", 24, (3, 14), ((9.0, 7.0), (18.0, 12.0)))
    headers = [f.read_text().splitlines()[0] for f in files]
    assert all(h.startswith("# kbsearch scenario generate ") for h in headers)
    assert all(any(f"--layout {k}" in h for h in headers) for k in ("corridor", "dead-ends"))
    own = [x for x in loaded if "Lantern" in x.library]
    assert any(x.scenario.target_object().shape == "Lantern" for x in own)


def test_the_warehouse_suite_spans_what_it_promises():
    """6 scenarios, 30 to 50 objects, 20 x 15 up to 30 x 20 m, racks in rows with cross
    aisles (each rack row cut at the same places), some with the search suite's shapes."""
    files, loaded = _suite("warehouse", 6, (30, 50), ((20.0, 15.0), (30.0, 20.0)))
    assert all("--layout warehouse" in f.read_text().splitlines()[0] for f in files)
    assert any("Lantern" in x.library for x in loaded)
    for x in loaded:
        rows = {}
        for o in x.scenario.obstacles:
            rows.setdefault(round(o.pose.y, 2), []).append(round(o.pose.x - o.size[0] / 2, 2))
        assert len(rows) >= 3 and len({tuple(sorted(v)) for v in rows.values()}) == 1


def test_render_commands_write_pictures(tmp_path):
    s4 = ROOT / "sim" / "scenarios" / "paper" / "s4.yaml"
    for view in (["--top"], ["--pose", "1.2,2.7,0.0"]):
        out = tmp_path / f"{view[0][2:]}.png"
        done = run_cli("render", str(s4), *view, "--out", str(out))
        assert done.returncode == 0, done.stderr
        assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
