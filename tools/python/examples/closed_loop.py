#!/usr/bin/env python3
"""A closed-loop scheduler in Python: at every decision point of a run (each
arrival and each end of a planning slice, where pr1-cl decides again) the
rule below re-runs Sched-1 on the legs still to plan, as if their planning
started now, and keeps what the first of them has been planned so far. It is
compared against pr1 (decided once, up front) and pr1-cl (the exact re-solve,
which also prices the robot's travel still ahead and what an incomplete
search has left to give).

    PYTHONPATH=build/release/python python3 tools/python/examples/closed_loop.py --trials 20
"""
import argparse

import courier


def up_front(profile, legs):
    """The first decision: Sched-1 over the whole tour (what pr1 does)."""
    return courier.sched1(profile, list(legs))


def resolve(state):
    """Every later one: Sched-1 on the open legs, the first one's planning so
    far counted in its allotment (an allotment is the leg's total)."""
    allotments = courier.sched1(state.profile, state.open_distances)
    if allotments:
        allotments[0] += state.work_done
    return allotments


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=20)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()

    courier.register_scheduler("py-resolve", up_front, decide=resolve, replace=True,
                               help="Sched-1 re-run on the open legs at every decision point")
    world = {"world": {"width": 32, "height": 32, "obstacle_density": 0.2}, "deliveries": 8}
    run = courier.simulate(dict(world, seed=args.seed), scheduler="py-resolve")
    print(run)  # its decisions: one per arrival and per end of a planning slice
    result = courier.compare(trials=args.trials, seed=args.seed,
                             schedulers=["pr1", "pr1-cl", "py-resolve"])
    print(result["report"])


if __name__ == "__main__":
    main()
