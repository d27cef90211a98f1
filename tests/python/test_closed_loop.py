"""A closed-loop scheduler written in Python: decide(state) is called at
every decision point of a run, as pr1-cl's rescheduler is, and what it
returns is what the run plans with (docs/contracts.md, "Python")."""
import json
import math
import traceback

import pytest

import courier
from conftest import SOURCE

DEFAULT = SOURCE / "scenarios" / "default.yaml"
CORRIDOR = SOURCE / "scenarios" / "examples" / "corridor.yaml"


def sched1_up_front(profile, legs):
    return courier.sched1(profile, list(legs))


class AsPr1Cl:
    """decide: pr1-cl's own decision at each point, and a record of the states."""

    def __init__(self):
        self.states = []

    def __call__(self, state):
        self.states.append(state)
        return state.decide_as("pr1-cl")


def leg_columns(run):
    return {key: list(run.legs[key]) for key in ("begin", "end", "expansions",
                                                "scheduled_deliberation", "fallback_cells")}


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_deciding_as_pr1_cl_reproduces_pr1_cl_exactly(seed):
    scenario = courier.load_scenario(DEFAULT)
    scenario.seed = seed
    # Up front, pr1-cl's own schedule (Sched-1 with a profile per leg).
    up_front = [leg["deliberation"] for leg in courier.plan(scenario, scheduler="pr1-cl")["legs"]]
    decide = AsPr1Cl()
    courier.register_scheduler("py-as-pr1-cl", lambda profile, legs: up_front, decide=decide,
                               replace=True)
    reference = courier.simulate(scenario, scheduler="pr1-cl")
    mine = courier.simulate(scenario, scheduler="py-as-pr1-cl")
    assert mine.simulated_completion == reference.simulated_completion
    assert leg_columns(mine) == leg_columns(reference)
    assert list(mine.trace["time"]) == list(reference.trace["time"])
    # decide was called at every decision point the run took, and only there.
    assert mine.decisions == reference.decisions == len(decide.states) > 0


def test_decide_is_called_at_every_decision_point_of_the_trace(tmp_path):
    decide = AsPr1Cl()
    courier.register_scheduler("py-counted", sched1_up_front, decide=decide, replace=True)
    trace = tmp_path / "trace.jsonl"
    status, _, err = courier.cli("run", CORRIDOR, "--scheduler", "py-counted", "--trace", trace)
    assert status == 0, err
    events = [json.loads(line) for line in trace.read_text().splitlines()]
    # Each event the trace marks as a decision (its predicted_completion)
    # had its call, in order; the others were at the end of an allotment
    # that stopped a search short (the decision may plan on), untraced.
    decided = [e["time"] for e in events if "predicted_completion" in e]
    calls = [s.now for s in decide.states]
    assert 0 < len(decided) <= len(calls)
    assert all(t in calls for t in decided) and decided == sorted(decided)
    # Where the robot stood and which leg it was on, as the trace says at
    # that event (an event's robot is its cell after the event).
    on_leg = 0  # the leg of the last departure so far
    states = iter(decide.states)
    for e in events[1:]:
        if e["kind"] == "depart":
            on_leg = e["leg"]
        if "predicted_completion" in e:
            state = next(s for s in states if s.now == e["time"])  # the calls, in order
            assert state.robot == tuple(e["robot"]), (e, state)
            assert state.leg == on_leg, (e, state)
    # Counted by the execution itself: every decision point, one call each.
    decide.states.clear()
    assert courier.simulate(CORRIDOR, scheduler="py-counted").decisions == len(calls)
    assert len(decide.states) == len(calls)
    # The states make sense: time and planning move forward, the first open
    # leg's planning so far is never negative, the open legs shrink.
    for before, after in zip(decide.states, decide.states[1:]):
        assert before.now <= after.now and before.legs_done <= after.legs_done
        assert after.decision == before.decision + 1
    for state in decide.states:
        assert state.work_done >= 0 and state.robot_busy >= 0
        assert state.legs_done + len(state.open_distances) <= len(events)
        assert all(d >= 0 for d in state.open_distances)
    assert decide.states[0].allotments is None
    assert all(len(s.allotments) == len(s.open_distances) for s in decide.states[1:])


def test_a_closed_loop_decides_the_plan_and_the_run_arrives():
    # Nothing but 0.2 s per cell for every open leg, at every decision.
    calls = []

    def flat(state):
        calls.append(state.now)
        return [0.2 * d for d in state.open_distances]  # totals: work done included

    courier.register_scheduler("py-flat", lambda p, legs: [0.2 * d for d in legs], decide=flat,
                               replace=True)
    run = courier.simulate(CORRIDOR, scheduler="py-flat")
    assert run.violations == [] and run.decisions == len(calls) > 0
    n = len(run.legs["end"])
    assert run.legs["end"][-1] == run.simulated_completion
    assert all(run.legs["begin"][i] <= run.legs["end"][i] for i in range(n))
    # What decide returned is what each leg's slice was scheduled.
    assert [round(a, 9) for a in run.legs["scheduled_deliberation"]] == \
        [round(0.2 * d, 9) for d in run.legs["distance"]]
    # In compare too, from its worker threads, the same bytes on any count.
    one = courier.compare(trials=3, schedulers=["pr1", "py-flat"], threads=1)
    two = courier.compare(trials=3, schedulers=["pr1", "py-flat"], threads=2)
    assert one["csv"] == two["csv"]


@pytest.mark.parametrize("answer, message", [
    (lambda state: [1.0], r"decide returned 1 allotments for \d+ open legs"),
    (lambda state: [-1.0] * len(state.open_distances), "returned -1.0 seconds for open leg 0"),
    (lambda state: [math.nan] * len(state.open_distances), "returned nan seconds"),
    (lambda state: None, "returned NoneType, expected a sequence"),
])
def test_a_bad_decision_is_an_input_error_naming_it(answer, message):
    courier.register_scheduler("py-bad-decide", sched1_up_front, decide=answer, replace=True)
    with pytest.raises(courier.InputError, match=message) as caught:
        courier.simulate(CORRIDOR, scheduler="py-bad-decide")
    assert "python scheduler py-bad-decide: decide" in str(caught.value)


def test_an_exception_in_decide_keeps_its_traceback():
    def decide(state):
        return {"open": state.open_distances}["closed"]

    courier.register_scheduler("py-decide-raises", sched1_up_front, decide=decide, replace=True)
    with pytest.raises(courier.InputError, match="decide: KeyError") as caught:
        courier.simulate(CORRIDOR, scheduler="py-decide-raises")
    cause = caught.value.__cause__
    assert type(cause) is KeyError
    assert [f.name for f in traceback.extract_tb(cause.__traceback__)][-1] == "decide"


def test_the_closed_loop_example_runs():
    import runpy
    import sys

    argv = sys.argv
    sys.argv = ["closed_loop.py", "--trials", "2"]
    try:
        runpy.run_path(str(SOURCE / "tools" / "python" / "examples" / "closed_loop.py"),
                       run_name="__main__")
    finally:
        sys.argv = argv
