"""The search plan's actions carried out on the robot: the Environment a plan tree runs in."""

import time

import numpy as np

from kbsearch.errors import PlannerError
from kbsearch.geometry import Pose2D
from kbsearch.mission.context import MissionContext
from kbsearch.search.actions import Locate, Navigate, SenseViewCone, search_action
from kbsearch.tolerances import NEW_CANDIDATE_M, SEEN_AS_TOKEN_M


class RobotEnvironment:
    """Carries out the search plan's actions on the robot (an Environment).

    The round ends when a move fails, when the target may be somewhere the round's
    plan did not know of (the plan no longer matches the scenes), and after a look
    that was to see a target face whole and did not (:meth:`_after_telling_look`); in
    a round weighed by the belief, also after a look that saw a target candidate and
    made it likelier (:meth:`_after_look`).

    Args:
        telling: for waypoints (indices into the problem's), the (4, 3) corners of the
            target faces each sees whole in the map as it was when the round was planned.
        by_belief: the round's points were weighed, and its tours ordered, by the
            belief over the target's place.
    """

    def __init__(
        self,
        ctx: MissionContext,
        problem,
        apart: float = NEW_CANDIDATE_M,
        telling: dict[int, tuple[np.ndarray, ...]] | None = None,
        by_belief: bool = False,
    ):
        self.ctx, self.problem, self.apart = ctx, problem, apart
        self.telling = telling or {}
        self.sensed: set[int] = set()  # the waypoints looked from
        self.tokens = {t.name: t for t in problem.tokens}
        self.rebuild = False  # the round ends and the problem is built anew
        self.candidates = self._target_candidates()
        self.weights = self._candidate_weights() if by_belief else []

    def act(self, action) -> bool:
        step = search_action(action.schema, action.args)
        if isinstance(step, Navigate):
            return self.go_to(step.end)
        if isinstance(step, SenseViewCone):
            seen = self.ctx.sense()
            self._after_telling_look(step.waypoint, seen)
            self._after_look(step.waypoint, seen)
            return True
        if isinstance(step, Locate):  # what the plan knows; the KB says when it is so
            self.ctx.log(f"the plan takes the target to be at candidate c{step.candidate}")
            return True
        raise PlannerError(f"the search plan cannot act with {action.name!r}")

    def go_to(self, waypoint: int) -> bool:
        """Drive to a waypoint of the problem; a move that fails ends the round."""
        goal = self.problem.waypoints[waypoint]
        bumps = self.ctx.record.blocked_moves
        # A blocked move has marked the map; one new path around it may still get there.
        # A way that the map closed, as often as a move re-routes, or no way, ends the round.
        if not self.ctx.go_to(goal) and not (
            self.ctx.record.blocked_moves > bumps and self.ctx.go_to(goal)
        ):
            self.ctx.record.replans += 1
            self.rebuild = True
            return False
        return True

    def observe(self, action) -> bool:
        token = self.tokens[search_action(action.schema, action.args).token]
        here = self.ctx.robot.pose()
        self.ctx.turn_to(float(np.arctan2(token.centre[1] - here.y, token.centre[0] - here.x)))
        faces = self.ctx.sense()
        return any(
            f.colour == token.colour
            and np.linalg.norm(f.corners.mean(axis=0) - token.centre) < SEEN_AS_TOKEN_M
            for f in faces
        )

    def _target_candidates(self) -> list[Pose2D]:
        start = time.perf_counter()
        candidates = self.ctx.belief.target_candidates()
        self.ctx.record.kb_s += time.perf_counter() - start
        return candidates

    def _after_telling_look(self, waypoint: int, seen) -> None:
        """After a look that was to see a target face whole, saw none of its faces whole
        (``seen``: the capture's faces) and left the target's candidates as they were
        (there were some): it failed, for a reason the map of the round did not show.
        The look is kept as failed, so that later rounds do not count views beside it as
        seeing the face; and the rest of the plan does not look for the face again, so
        the round ends if the look's chance was at least that of the points left."""
        self.sensed.add(waypoint)
        faces = self.telling.get(waypoint, ())
        if not faces or not self.candidates or _any_seen_whole(faces, seen):
            return
        if self._candidates_moved():  # the look told something: the plan goes on
            return
        self.ctx.failed_looks.append((self.ctx.robot.pose(), faces))
        if self._chance(waypoint) < sum(map(self._chance, self._unsensed())):
            return  # the points left hold more than the look did: go on with them
        self.ctx.log(
            f"the look from w{waypoint} was to see a target face whole and left the target's "
            "candidates as they were: replan"
        )
        self.rebuild = True

    def _after_look(self, waypoint: int, seen) -> None:
        """After a look that saw a target candidate (``seen``: the capture's faces) and
        made it likelier, it was told apart in part from the shapes it could be, and
        the view that tells it apart now may be none of the round's points: the round
        ends. A look that only ruled other candidates out goes on, as the round's views
        of those left still tell them apart."""
        if self.rebuild or not self.weights:
            return
        now = self._candidate_weights()
        reach = self._target_reach()
        centres = [f.corners.mean(axis=0)[:2] for f in seen]
        if not any(
            w > w0 + 1e-6
            and np.hypot(x - x0, y - y0) <= self.apart
            and any(np.hypot(c[0] - x, c[1] - y) <= reach for c in centres)
            for x, y, w in now
            for x0, y0, w0 in self.weights
        ):
            return
        self.ctx.log(
            f"the look from w{waypoint} saw a target candidate and made it likelier "
            f"({_weights_text(self.weights)} to {_weights_text(now)}): replan"
        )
        self.rebuild = True

    def _target_reach(self) -> float:
        """How far from its pose (m, across the floor) a face of the target may lie."""
        lo, hi = self.ctx.belief.library[self.ctx.belief.target].bounds()
        return float(np.hypot(*np.maximum(np.abs(lo), np.abs(hi))[:2])) + SEEN_AS_TOKEN_M

    def _candidate_weights(self) -> list[tuple[float, float, float]]:
        """(x, y, weight) of each target candidate."""
        start = time.perf_counter()
        hypotheses = self.ctx.belief.target_hypotheses()
        self.ctx.record.kb_s += time.perf_counter() - start
        return [(h.x, h.y, h.weight) for h in hypotheses if h.where == "candidate"]

    def _chance(self, waypoint: int) -> float:
        """The chance the round gave a look from this waypoint of locating the target."""
        chances = self.problem.chances
        return chances[waypoint] if waypoint < len(chances) else 0.0

    def _unsensed(self) -> list[int]:
        return [w for w in self.problem.goal_points() if w not in self.sensed]

    def _candidates_moved(self) -> bool:
        """Whether the target's candidates are not the ones the round began with."""
        now = self._target_candidates()
        return len(now) != len(self.candidates) or not all(
            any(np.hypot(p.x - q.x, p.y - q.y) <= self.apart for q in self.candidates) for p in now
        )

    def finished(self) -> bool:
        if self.ctx.outcome is not None or self.rebuild:
            return True
        new = [
            p
            for p in self._target_candidates()
            if all(np.hypot(p.x - q.x, p.y - q.y) > self.apart for q in self.candidates)
        ]
        if new:
            self.ctx.log(
                f"the target may be at ({new[0].x:.2f}, {new[0].y:.2f}), which the round's "
                "plan did not know: replan"
            )
            self.rebuild = True
        return self.rebuild


def _weights_text(weights) -> str:
    """The candidates' (x, y, weight) as a log line shows them."""
    return ", ".join(f"{w:.2f} at ({x:.2f}, {y:.2f})" for x, y, w in weights) or "none"


def _any_seen_whole(faces, seen) -> bool:
    """Whether a complete face of ``seen`` has its centre where one of ``faces`` (each
    (4, 3) corners) has."""
    return any(
        f.complete and np.linalg.norm(f.corners.mean(axis=0) - c.mean(axis=0)) < SEEN_AS_TOKEN_M
        for f in seen
        for c in faces
    )
