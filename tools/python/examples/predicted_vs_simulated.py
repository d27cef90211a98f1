#!/usr/bin/env python3
"""A small compare from Python: a scheduler written here beside Sched-1
(pr1) and the no-planning baseline, on standard worlds, then predicted
against simulated completion with matplotlib.

    PYTHONPATH=build/release/python python3 tools/python/examples/predicted_vs_simulated.py \
        --trials 40 --out predicted-vs-simulated.png
"""
import argparse

import matplotlib

matplotlib.use("Agg")  # files only: no display needed
import matplotlib.pyplot as plt

import courier


def proportional(profile, legs):
    """Deliberation proportional to each leg: the profile's first breakpoint
    past 0 per cell, the steepest part of the curve, and no more."""
    x1 = profile.breakpoints[1][0] if profile.segments else 0.0
    return [x1 * d for d in legs]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=40)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--out", default="predicted-vs-simulated.png")
    args = parser.parse_args()

    if "py-proportional" not in [s["name"] for s in courier.schedulers()]:
        courier.register_scheduler("py-proportional", proportional,
                                   help="x_1 seconds per cell on every leg")
    result = courier.compare(trials=args.trials, seed=args.seed,
                             schedulers=["none", "pr1", "py-proportional"])
    print(result["report"])

    fig, ax = plt.subplots(figsize=(6, 6))
    high = 0.0
    for label in result["schedulers"]:
        t = result["trials"][label]
        ax.scatter(t["simulated"], t["predicted"], s=12, label=label)
        high = max(high, t["simulated"].max(), t["predicted"].max())
    ax.plot([0, high], [0, high], color="gray", linewidth=1, label="predicted = simulated")
    ax.set_xlabel("simulated completion (s)")
    ax.set_ylabel("predicted completion (s)")
    ax.set_title(f"Predicted against simulated ({args.trials} standard worlds)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(args.out, dpi=100)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
