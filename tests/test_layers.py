"""The package's floors (see kbsearch/__init__.py): no module imports from a floor
above its own, and each heavy dependency is imported in one place."""

import ast
from pathlib import Path

import kbsearch

PACKAGE = Path(kbsearch.__file__).parent
FLOOR = {name: floor for floor, names in kbsearch.FLOORS for name in names}
#: heavy dependency -> the one top-level module or package that may import it
HEAVY = {
    "pyswip": "kb",
    "fcl": "collision",
    "mujoco": "world",
    "cv2": "perception",
    "rdflib": "owl",
    "matplotlib": None,  # set up in plotting; drawn with in pictures and figures
    "distributed": "experiment",
    "foxglove": "mission",  # the recording
    "mcap": "mission",  # and its reader
    "mcap_protobuf": "mission",
}


def _room(path: Path) -> str:
    return path.relative_to(PACKAGE).parts[0].removesuffix(".py")


def _imports(path: Path):
    """Every module a file imports, at any depth (absolute names)."""
    tree = ast.parse(path.read_text(), str(path))
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield node.lineno, alias.name
        elif isinstance(node, ast.ImportFrom) and node.module:
            if node.module == "kbsearch":  # from kbsearch import x: x is the module
                for alias in node.names:
                    yield node.lineno, f"kbsearch.{alias.name}"
            else:
                yield node.lineno, node.module


def _kbsearch_imports():
    for path in sorted(PACKAGE.rglob("*.py")):
        for line, name in _imports(path):
            parts = name.split(".")
            if parts[0] == "kbsearch" and len(parts) > 1:
                yield path, line, parts[1]


def test_every_module_has_a_floor():
    rooms = {_room(p) for p in PACKAGE.rglob("*.py")} - {"__init__"}
    assert rooms <= FLOOR.keys(), sorted(rooms - FLOOR.keys())


def test_no_module_imports_from_a_floor_above():
    upward = [
        f"{path.relative_to(PACKAGE)}:{line} imports kbsearch.{room} (floor {FLOOR[room]})"
        for path, line, room in _kbsearch_imports()
        if _room(path) != "__init__" and FLOOR[room] > FLOOR[_room(path)]
    ]
    assert not upward, "\n".join(upward)


def test_no_cycle_between_packages_of_one_floor():
    edges = {
        (_room(path), room)
        for path, _, room in _kbsearch_imports()
        if _room(path) != room and FLOOR[room] == FLOOR.get(_room(path))
    }
    cycles = sorted((a, b) for a, b in edges if (b, a) in edges)
    assert not cycles, cycles


def test_the_contingent_planner_stands_alone():
    """It imports only floor 0 and itself: nothing of the robot, the KB or the world."""
    outside = [
        f"{path.relative_to(PACKAGE)}:{line} imports kbsearch.{room}"
        for path, line, room in _kbsearch_imports()
        if _room(path) == "contingent" and room != "contingent" and FLOOR[room] > 0
    ]
    assert not outside, "\n".join(outside)


def test_each_heavy_dependency_is_imported_in_one_place():
    allowed_matplotlib = {"plotting", "mission/pictures.py"}
    wrong = []
    for path in sorted(PACKAGE.rglob("*.py")):
        where = str(path.relative_to(PACKAGE))
        for line, name in _imports(path):
            top = name.split(".")[0]
            if top not in HEAVY:
                continue
            if top == "matplotlib":
                ok = _room(path) in allowed_matplotlib or where in allowed_matplotlib
            else:
                ok = _room(path) == HEAVY[top]
            if not ok:
                wrong.append(f"{where}:{line} imports {name}")
    assert not wrong, "\n".join(wrong)


def test_the_layer_check_sees_an_upward_import(tmp_path):
    """The walker is not blind: a world module that imported the search would be caught."""
    probe = tmp_path / "probe.py"
    probe.write_text("def f():\n    from kbsearch.search.inspection import clear_view\n")
    assert [name for _, name in _imports(probe)] == ["kbsearch.search.inspection"]
