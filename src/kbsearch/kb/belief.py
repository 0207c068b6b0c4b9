"""The belief state, asked of the KB: candidate scenes, updated view by view.

Python never keeps a copy of the scenes; every answer here is a query.
Faces with non-finite corners or an unknown colour are ignored and logged.
"""

import heapq
import logging
import time
from dataclasses import dataclass

import numpy as np

from kbsearch.geometry import Pose, Pose2D
from kbsearch.kb import Compound, KnowledgeBase, queries
from kbsearch.kb.callbacks import GeometryContext
from kbsearch.mapping.unexplored import hiding_cells, unexplored_regions
from kbsearch.observations import ObservedFace
from kbsearch.shapes import ShapeLibrary, posed_boxes
from kbsearch.tolerances import KB, SAME_OBSERVED_FACE_M

_log = logging.getLogger(__name__)

REVISE_AFTER = 3  # the weight of one face's unexplained sightings that rebuilds the scenes
#: the scene count as N, at most the largest 64-bit integer: a product of factors may be
#: larger, and pyswip takes no larger integer
_SCENE_COUNT = f"findall(C1, (scene_count(C0), C1 is min(C0, {2**63 - 1})), [N])"
#: an observed face F's colour C, centre P, normal N and size W x H, as _same_faces reads
_FACE_FORM = (
    "observed_face_colour(F, C), observed_face_centre(F, P, N), observed_face_size(F, W, H)"
)


@dataclass(frozen=True)
class ViewUpdate:
    """What one view did to the belief."""

    faces: int  # observed faces asserted
    ignored: int  # faces refused (non-finite corners, unknown colour)
    unexplained: int  # complete faces no scene could take in
    pruned: int  # scenes deleted by visibility
    scenes: int  # scenes after the view
    largest_factor: int  # ways of the belief's largest factor after the view (what the cap bounds)
    seconds: float  # wall time of the update, callbacks included
    #: the unexplained faces, each with why (face_rejection/2): "size", "fit", "floor",
    #: "aoi", "free_space", "contradicted", or "passed" (a candidate every scene refused)
    rejected: tuple[tuple[ObservedFace, str], ...] = ()


@dataclass(frozen=True)
class TargetHypothesis:
    """One place the target may be, with its probability (``target_hypothesis/3``)."""

    where: str  # "candidate" (a pose some scenes give it) or "unexplored" (unseen floor)
    x: float
    y: float
    weight: float
    yaw: float | None = None  # a candidate's
    area: float | None = None  # an unexplored region's floor where the target fits (m^2)


def _same_faces(rows) -> np.ndarray:
    """(K, K) bool: which of the observed faces (rows with ``_FACE_FORM``'s fields) are
    sightings of one face: of one colour, facing one way, alike in place and size."""
    centre = np.array([r["P"] for r in rows], float)
    normal = np.array([r["N"] for r in rows], float)
    size = np.sort(np.array([[r["W"], r["H"]] for r in rows], float), axis=1)
    colour = np.array([r["C"] for r in rows])
    return (
        (colour[:, None] == colour[None])
        & (np.linalg.norm(centre[:, None] - centre[None], axis=2) < SAME_OBSERVED_FACE_M)
        & (normal @ normal.T > 0.95)
        & (np.abs(size[:, None] - size[None]).max(axis=2) < SAME_OBSERVED_FACE_M)
    )


def _floor_pose(term) -> Pose2D:
    """The floor pose of a KB pose term: its x, y and the yaw of its quaternion."""
    pose = queries.term_pose(term)
    w, _, _, z = pose.quaternion
    return Pose2D(float(pose.position[0]), float(pose.position[1]), float(2 * np.arctan2(z, w)))


class Belief:
    """The candidate scenes of one mission."""

    def __init__(
        self,
        kb: KnowledgeBase,
        library: ShapeLibrary,
        target: str,
        aoi: tuple[float, float],
        max_scenes: int = 500,
        geometry: GeometryContext | None = None,
    ):
        """The belief of a mission over ``kb``.

        Args:
            geometry: what the KB's callbacks compute with (the library's solids, the
                map, the camera); by default the library's, with no map and the default
                robot's camera.
        """
        self.geometry = geometry or GeometryContext.of(library)
        self.kb = kb = kb.with_geometry(self.geometry)
        self.library, self.target = library, target
        self.max_scenes = max_scenes
        self.target_iri = library[target].iri
        kb.tell("belief_reset")
        kb.tell(
            "belief_configure(%p)",
            [
                Compound("aoi", ([float(aoi[0]), float(aoi[1])],)),
                Compound("max_scenes", (int(max_scenes),)),
                *(Compound(name, (value,)) for name, value in KB.items()),
            ],
        )
        kb.tell("search_set_target(%p)", self.target_iri)
        self.names = {shape.iri: name for name, shape in library.items()}
        self._revised: set[str] = set()  # faces whose wedge a rebuild has dealt with
        #: the map's passes behind each unexplained face when last looked at (_seen_through)
        self._passes_behind: dict[str, int] = {}
        self.revisions = 0  # rebuilds of the scenes (see _revise_if_wedged)

    def add_view(self, faces: list[ObservedFace], camera: Pose) -> ViewUpdate:
        """Add the faces seen in one view, update the scenes, and prune by visibility:
        one KB query (``belief_add_view/3``), with the faces as terms."""
        start = time.perf_counter()
        finite = [f for f in faces if np.isfinite(f.corners).all()]
        for face in faces:
            if not np.isfinite(face.corners).all():
                _log.warning("ignored a %s face with non-finite corners", face.colour)
        terms = [
            Compound("face", (f.colour, f.corners, [Compound("complete", (bool(f.complete),))]))
            for f in finite
        ]
        update = self.kb.tell(
            "belief_add_view(%p, %p, view(A, R, U, P, _)), factor_ways_max(W), "
            "findall([F, C, D], (unexplained_face(F), observed_face_centre(F, C, D)), Us), "
            + _SCENE_COUNT,
            terms,
            queries.pose_term(camera),
        )
        for message in update["R"]:
            _log.warning("ignored a face: %s", message)
        self._seen_through(update["Us"])
        rejected = ()
        if update["U"]:
            rejected = self._rejections(update["A"])
            self._revise_if_wedged()
            scenes = self.scene_count()
        else:
            scenes = update["N"]
        return ViewUpdate(
            len(update["A"]),
            len(faces) - len(update["A"]),
            update["U"],
            update["P"],
            scenes,
            self.largest_factor() if update["U"] else update["W"],
            time.perf_counter() - start,
            rejected,
        )

    def _rejections(self, faces: list[str]) -> tuple[tuple[ObservedFace, str], ...]:
        """Which of ``faces`` (observed face individuals) are unexplained, and why."""
        rows = self.kb.ask(
            "member(F, %p), unexplained_face(F), face_rejection(F, T), "
            "observed_face_colour(F, C), observed_face_corners(F, K)",
            faces,
        )
        return tuple((ObservedFace.from_corners(r["C"], r["K"]), r["T"]) for r in rows)

    # ---- recovering from a false face ------------------------------------------------

    def _seen_through(self, unexplained: list) -> None:
        """Count, for each unexplained face, a view whose rays passed through the map
        just behind it (``belief_seen_consistently/1``): were the face there, its object
        would have stopped them. The view that marked the face sets where its count
        starts; the map's counts are per frame, so a view counts once.

        Args:
            unexplained: [face, centre, normal] of each unexplained face.
        """
        voxels = self.geometry.voxels
        if voxels is None or not unexplained:
            return
        centre = np.array([c for _, c, _ in unexplained], float)
        normal = np.array([n for _, _, n in unexplained], float)
        # A voxel and a half behind the face: wholly behind its plane, though the plane be
        # a few cm off, so rays that end on the face itself do not pass through it.
        passes = voxels.passes_at(centre - normal * 1.5 * voxels.resolution)
        through = []
        for (face, _, _), n in zip(unexplained, passes, strict=True):
            if n > self._passes_behind.setdefault(face, n):
                through.append(face)
            self._passes_behind[face] = n
        if through:
            self.kb.tell("maplist(belief_seen_consistently, %p)", through)

    def _revise_if_wedged(self) -> None:
        """Rebuild the scenes when one face, seen complete again and again, is unexplained
        each time: an earlier false face (a part taken for a whole) has put a wrong object
        there in every scene. Only a face that some shape would take in, but no scene,
        counts (``face_rejection/2`` says "passed"): a face no shape fits (a part seen as
        a whole, of a size no shape has) is unexplained in any belief, and a rebuild would
        not change that. Each sighting counts by its weight (``unexplained_face_weight/2``):
        one whose place later views saw consistently with the scenes counts less. A face
        that stays unexplained after a rebuild triggers no other.

        The rebuild replays the complete faces: the wedged face first, then the faces
        that placed the target's candidates, then the rest, the best supported first. So
        the false face comes after what contradicts it, and every candidate pose of the
        target that the wedged face leaves possible is kept."""
        # Whether a face is wedged depends only on the faces that weigh (unexplained, of
        # a size some shape takes) and on those a rebuild has dealt with: those first.
        weighing = self.kb.ask(
            "( unexplained_face(F) ; member(F, %p), \\+ unexplained_face(F) ), "
            "observed_face_complete(F), "
            "( unexplained_face(F), face_rejection(F, passed) "
            "-> unexplained_face_weight(F, U) ; U = 0 ), " + _FACE_FORM,
            sorted(self._revised),
        )
        if not self._wedged(weighing):
            return
        rows = self.kb.ask(
            "is_observed_face(F), observed_face_complete(F), kb_individual_number(F, Q), "
            "( unexplained_face(F), face_rejection(F, passed) "
            "-> unexplained_face_weight(F, U) ; U = 0 ), " + _FACE_FORM + ", "
            "( face_used_by(F, O), object_shape(O, %p), belief_object(O) -> T = true "
            "; T = false )",
            self.target_iri,
        )
        same = _same_faces(rows)
        wedged = self._wedged(rows, same)
        if not wedged:
            return
        support = same.sum(axis=1)
        first = same[wedged].any(axis=0)
        target = np.array([r["T"] == "true" for r in rows])
        order = sorted(  # among equals, the face seen first
            range(len(rows)), key=lambda i: (not first[i], not target[i], -support[i], rows[i]["Q"])
        )
        faces = [rows[i]["F"] for i in order]
        left = self.kb.tell("belief_replay(%p, U)", faces)["U"]
        self._revised |= {rows[j]["F"] for j in np.flatnonzero(first)}
        self.revisions += 1
        _log.info(
            "a face seen %d times was unexplained each time: the scenes were rebuilt from "
            "%d faces (%d unexplained now)",
            int(support[wedged[0]]),
            len(faces),
            left,
        )

    def _wedged(self, rows, same: np.ndarray | None = None) -> list[int]:
        """The faces of ``rows`` (as :meth:`_revise_if_wedged` asks for them) whose
        sightings, each by its weight, reach ``REVISE_AFTER``, and of which no sighting
        has been revised: a face counts as revised once any sighting of it has been, so
        later sightings of it, still unexplained, trigger no other rebuild."""
        if not rows:
            return []
        same = _same_faces(rows) if same is None else same
        weight = np.array([float(r["U"]) for r in rows])
        revised = np.array([r["F"] in self._revised for r in rows])
        return [
            i
            for i in np.flatnonzero(weight > 0)
            if same[i] @ weight >= REVISE_AFTER - 1e-9 and not (same[i] & revised).any()
        ]

    # ---- questions ------------------------------------------------------------------

    def scene_count(self) -> int:
        """The number of scenes (``scene_count/1``), at most 2^63 - 1."""
        return self.kb.tell(_SCENE_COUNT)["N"]

    def largest_factor(self) -> int:
        """The number of ways of the belief's largest factor: what the cap bounds."""
        return self.kb.tell("factor_ways_max(N)")["N"]

    def factors(self) -> list[list[list[tuple[str, Pose2D]]]]:
        """The belief's factors, in the KB's order, each as its ways: each way its
        objects' (shape name, floor pose), sorted, the fewest objects first."""
        rows = self.kb.ask("belief_factor(F), factor_alternatives(F, Ws)")
        placed = {
            r["O"]: (self.names[r["Sh"]], _floor_pose(r["P"]))
            for r in self.kb.ask("belief_object(O), object_shape(O, Sh), object_pose(O, P)")
        }
        return [sorted((sorted(placed[o] for o in way) for way in r["Ws"]), key=len) for r in rows]

    def scenes(self, limit: int | None = None) -> list[list[tuple[str, Pose2D]]]:
        """The scenes, each as its objects' (shape name, floor pose), sorted: one way of
        each factor, at most ``limit`` of them (by default the belief's cap on the ways of
        a factor). The scenes with the fewest objects come first, and of those the ones
        nearest the most economical scene (the fewest factors not in their first way):
        a few scenes show each way of each factor before they show ways combined."""
        factors = self.factors()
        if not factors:
            return []
        limit = self.max_scenes if limit is None else limit
        sizes = [[len(way) for way in ways] for ways in factors]
        start = (0,) * len(factors)
        heap, out = [(sum(s[0] for s in sizes), 0, start)], []
        while heap and len(out) < limit:
            total, moved, choice = heapq.heappop(heap)
            out.append(sorted(o for ways, k in zip(factors, choice, strict=True) for o in ways[k]))
            # Each choice is reached once: from the one before it in its last changed place.
            # A choice's key is never below the one it came from: the heap gives them in order.
            last = max((i for i, k in enumerate(choice) if k), default=0)
            for i in range(last, len(choice)):
                k = choice[i]
                if k + 1 < len(sizes[i]):
                    nxt = choice[:i] + (k + 1,) + choice[i + 1 :]
                    more = total - sizes[i][k] + sizes[i][k + 1]
                    heapq.heappush(heap, (more, moved + (k == 0), nxt))
        return out

    def exact(self) -> bool:
        """Whether no scene was dropped by the cap."""
        return self.kb.holds("belief_exact")

    def unexplained_faces(self) -> int:
        return len(self.kb.ask("unexplained_face(F)"))

    def target_location(self) -> Pose2D | None:
        """Where the target is located (``target_located/2``): every scene agrees, and
        either the cap has dropped none or the faces seen near the place allow no world
        without the target there; else None."""
        row = self.kb.ask_one("target_located(%p, P)", self.target_iri)
        return None if row is None else _floor_pose(row["P"])

    def target_candidates(self) -> list[Pose2D]:
        """Where the target may be: the floor pose of each object of its shape in a scene,
        in the order the KB made them."""
        rows = self.kb.ask(
            "belief_object(O), object_shape(O, %p), kb_individual_number(O, N), object_pose(O, P)",
            self.target_iri,
        )
        return [_floor_pose(r["P"]) for r in sorted(rows, key=lambda r: r["N"])]

    def face_targets(self, recent: int = 12, ranked: int = 3) -> list[tuple[np.ndarray, ...]]:
        """Faces worth seeing whole, each as world corners (4, 3) of its alternatives, the
        best first: for each target candidate, up to ``ranked`` of its disambiguating
        faces (the best may face a wall); and the latest faces seen only in part."""
        return [alternatives for _, _, alternatives in self._face_targets(recent, ranked)]

    def face_target_weights(
        self, hypotheses: list[TargetHypothesis], recent: int = 12, ranked: int = 3
    ) -> tuple[list[tuple[np.ndarray, ...]], list[float]]:
        """:meth:`face_targets`, and the chance that seeing each whole locates the target:
        for a candidate's faces, the candidate's weight; for a face seen in part, the
        weight on unseen floor, times the share of the scenes with no object under it
        (``face_unexplained_share/2``), over the number of the library's shapes with a
        face of its colour (the object it is of may be any of them)."""
        unseen = sum(h.weight for h in hypotheses if h.where == "unexplored")
        colours = [{f.colour for f in shape.faces} for shape in self.library.values()]
        mine = {f.colour for f in self.library[self.target].faces}
        targets, weights = [], []
        for obj, face, alternatives in self._face_targets(recent, ranked):
            targets.append(alternatives)
            if obj is None:
                row = self.kb.ask_one(
                    "observed_face_colour(%p, C), face_unexplained_share(%p, S)", face, face
                )
                shapes = sum(row["C"] in c for c in colours)
                weights.append(unseen * row["S"] / shapes if row["C"] in mine else 0.0)
                continue
            at = _floor_pose(self.kb.ask_one("object_pose(%p, P)", obj)["P"])
            x, y, yaw = at.x, at.y, at.yaw
            weights.append(
                sum(
                    h.weight
                    for h in hypotheses
                    if h.where == "candidate"
                    and np.hypot(h.x - x, h.y - y) <= KB["same_position"]
                    and abs(np.arctan2(np.sin(h.yaw - yaw), np.cos(h.yaw - yaw))) <= KB["same_yaw"]
                )
            )
        return targets, weights

    def _face_targets(self, recent: int, ranked: int) -> list[tuple[str | None, str, tuple]]:
        """(target candidate, or None and the observed face seen in part; alternatives) of
        each :meth:`face_targets`."""
        faces: dict[str, list[np.ndarray]] = {}
        for hint in self.disambiguations()[:ranked]:
            for obj in hint.placements:
                row = self.kb.ask_one("object_face_corners(%p, %p, C)", obj, hint.face)
                if row:
                    faces.setdefault(obj, []).append(np.array(row["C"], dtype=float))
        out = [(obj, "", tuple(alternatives)) for obj, alternatives in faces.items()]
        # The latest by when they were made: the store's own order is not that one, and
        # not the same in two runs.
        rows = self.kb.ask(
            "is_observed_face(F), \\+ observed_face_complete(F), kb_individual_number(F, N), "
            "observed_face_corners(F, C)"
        )
        rows.sort(key=lambda r: r["N"])
        out += [(None, r["F"], (np.array(r["C"], dtype=float),)) for r in rows[-recent:]]
        return out

    # ---- where the target is ---------------------------------------------------------

    def update_unexplored(self) -> np.ndarray | None:
        """Tell the KB where the target could stand unseen, by the map as it is now
        (:mod:`kbsearch.mapping.unexplored`), outside the objects every scene holds;
        return those floor cells (None without a map)."""
        voxels = self.geometry.voxels
        regions, hiding = [], None
        if voxels is not None:
            rows = self.kb.ask("certain_object(O), object_shape(O, Sh), object_pose(O, P)")
            known = posed_boxes(
                [(self.library[self.names[r["Sh"]]], queries.term_pose(r["P"])) for r in rows]
            )
            hiding = hiding_cells(voxels, self.library[self.target], known)
            regions = unexplored_regions(hiding, voxels.resolution)
        self.kb.tell(
            "unexplored_set(%p)",
            [Compound("region", ([r.centre[0], r.centre[1]], r.area)) for r in regions],
        )
        return hiding

    def target_hypotheses(self) -> list[TargetHypothesis]:
        """Where the target may be, each place with its probability: the candidates, the
        heaviest first, then the unexplored regions (``target_hypothesis/3``); the
        regions are as :meth:`update_unexplored` last told them."""
        # One query, one list: the scenes gone over once, and no answer a row at a time.
        query = (
            "findall(h(H, W, C, A), ( target_hypothesis(%p, H, W), "
            "( H = unexplored(R) -> unexplored_region(R, C, A) ; C = [], A = 0 ) ), Hs)"
        )
        out = []
        for where, weight, centre, area in (
            h.args for h in self.kb.ask_one(query, self.target_iri)["Hs"]
        ):
            if where.name == "at":
                pose = _floor_pose(where.args[0])
                out.append(TargetHypothesis("candidate", pose.x, pose.y, float(weight), pose.yaw))
            else:
                x, y = centre
                out.append(
                    TargetHypothesis("unexplored", float(x), float(y), float(weight), area=area)
                )
        return out

    def disambiguations(self) -> list[queries.Disambiguation]:
        """The faces to look at next, the best first, over the target candidates in all
        scenes."""
        rows = self.kb.ask("belief_object(O), object_shape(O, Sh)")
        targets = sorted(r["O"] for r in rows if r["Sh"] == self.target_iri)
        if not targets:
            return []
        distractors = sorted(r["O"] for r in rows if r["Sh"] != self.target_iri)
        return queries.disambiguating_faces(self.kb, targets, distractors)
