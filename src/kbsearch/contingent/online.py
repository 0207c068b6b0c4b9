"""Online contingent planning, as the K-replanner: plan under assumptions, act, observe, replan.

The robot (here, a simulated hidden state) carries out the optimistic plan
of the K(P) translation. When a sensing action's real outcome contradicts
the plan's assumption, or a step is no longer applicable, it replans from
what it now knows.
"""

import time
from dataclasses import dataclass, field

from kbsearch.contingent.sas import SasTask
from kbsearch.contingent.translation import Knowledge, progress, write_domain, write_problem
from kbsearch.errors import PlannerError, PlannerMissing


@dataclass
class OnlineRun:
    """What one online run did, on one hidden state."""

    solved: bool
    steps: int = 0  # actions carried out, sensing included
    replans: int = 0
    planner_calls: int = 0
    planner_s: float = 0.0
    time_s: float = 0.0
    trace: list[str] = field(default_factory=list)
    reason: str = ""  # why it stopped, when it did not reach the goal


KEEP_TASKS = 16  # compiled tasks whose text is kept: the last ones compiled


class Replanner:
    """Plans from a knowledge state, reusing the compiled task's text.

    A planner that reads Fast Downward's own format (``solve_sas``) gets it;
    any other gets PDDL. Plans are kept by the task and state they start
    from (``plan_key``), so runs on several hidden states share the planner
    calls they have in common (the first call of every run, at least). The
    texts, which are large, are kept for the last tasks compiled only.
    """

    def __init__(self, translation, planner):
        self.translation, self.planner = translation, planner
        self.calls, self.seconds = 0, 0.0
        self.texts: dict = {}  # task.key -> (its SAS or domain text, its actions by name)
        self.plans: dict = {}  # translation.plan_key(knowledge) -> plan

    def plan(self, knowledge) -> list:
        key = self.translation.plan_key(knowledge)
        if key not in self.plans:
            self.plans[key] = self._plan(*self.translation.classical(knowledge))
        return self.plans[key]

    def _plan(self, task, start: Knowledge) -> list:
        self.calls += 1
        if task.key not in self.texts:
            text = SasTask(task) if hasattr(self.planner, "solve_sas") else write_domain(task)
            self.texts[task.key] = (text, task.by_name())
            while len(self.texts) > KEEP_TASKS:
                del self.texts[next(iter(self.texts))]
        text, actions = self.texts[task.key]
        if isinstance(text, SasTask):
            result = self.planner.solve_sas(text.text(start))
        else:
            result = self.planner.solve(text, write_problem(task, start))
        self.seconds += result.seconds
        return without_detours(start, [actions[name] for name in result.actions])


def without_detours(knowledge: Knowledge, plan: list) -> list:
    """Drop every stretch of a compiled plan that comes back to a state it passed through.

    FF's search does not weigh costs, and may leave a detour in (there and back again);
    the rest of the plan runs the same from the earlier, identical state.
    """
    states = [knowledge]
    for step in plan:
        states.append(progress(states[-1], step))
    last = {state: i for i, state in enumerate(states)}
    kept, i = [], 0
    while i < len(plan):
        if last[states[i]] > i:
            i = last[states[i]]
            continue
        kept.append(plan[i])
        i += 1
    return kept


def run_online(
    translation,
    environment,
    planner,
    max_planner_calls: int = 200,
    time_limit: float = 600.0,
    on_plan=None,
) -> OnlineRun:
    """Run the K-replanner in ``environment`` until the goal is known to hold.

    Args:
        planner: a back end of :mod:`kbsearch.contingent.planners`, or a
            :class:`Replanner` that earlier runs have used.
        translation: a :class:`kbsearch.contingent.translation.Translation` or a
            :class:`kbsearch.contingent.worlds.WorldsTranslation`.
        environment: a :class:`kbsearch.contingent.execution.Environment`.
        on_plan: called with each new plan (a list of compiled actions).
    """
    start = time.perf_counter()
    t = translation
    replanner = planner if isinstance(planner, Replanner) else Replanner(t, planner)
    calls, seconds, plans = replanner.calls, replanner.seconds, 0
    knowledge = t.initial()
    run = OnlineRun(solved=False)

    def finish(solved: bool, reason: str = "") -> OnlineRun:
        run.solved, run.reason = solved, reason
        run.planner_calls = replanner.calls - calls
        run.planner_s = replanner.seconds - seconds
        run.time_s = time.perf_counter() - start
        return run

    while not t.goal_known(knowledge):
        if environment.finished():
            return finish(True)
        if plans >= max_planner_calls or time.perf_counter() - start > time_limit:
            return finish(False, "planner call or time budget spent")
        if plans:
            run.replans += 1
        plans += 1
        try:
            plan = replanner.plan(knowledge)
        except PlannerMissing:
            raise
        except PlannerError as error:
            return finish(False, str(error))
        if on_plan is not None:
            on_plan(plan)
        for step in plan:
            if not t.applicable(knowledge, step):
                break  # the plan no longer fits what is known: replan
            if step.kind in ("infer", "goal"):
                knowledge = t.after(knowledge, step)
                continue
            action = step.source
            if step.kind == "act":
                if not environment.act(action):
                    run.trace.append(f"{action.name} -> failed")
                    run.steps += 1
                    break
                knowledge = t.after(knowledge, step)
                run.trace.append(action.name)
                as_planned = True
            else:
                seen = environment.observe(action)
                as_planned = seen == t.expects(knowledge, step)
                knowledge = t.sensed(knowledge, step, seen)
                run.trace.append(f"{action.name} -> {'yes' if seen else 'no'}")
            run.steps += 1
            if environment.finished() or t.goal_known(knowledge) or not as_planned:
                break
    return finish(True)
