"""courier: Boddy & Dean's robot courier from Python.

Scenarios, runs, plans, comparisons and calibrations, with results equal to
the `courier` command line's, and schedulers written in Python: open loop
(allotments decided up front) or closed loop (decided again at every
decision point of a run). The contract is docs/contracts.md ("Python") in
the courier repository; tools/python/README.md there shows it in use.

A source is a scenario file (str or os.PathLike), a dict in the YAML schema
(scenarios/README.md) or a Scenario. Bad input raises InputError (a
ValueError) with the CLI's one-line message; an exception raised inside a
Python scheduler is that InputError's __cause__, its traceback kept.

Columns of numbers (Run.legs, Run.trace, compare's trials, Profile
breakpoints, the legs a scheduler is given) are NumPy arrays when NumPy can
be imported, else plain lists.
"""
import csv as _csv
import difflib as _difflib
import os as _os
import tempfile as _tempfile

from . import _courier
from ._courier import DecisionState, InputError, Profile, Run, Scenario
# The resolved scenario's digest, for tests: equal to `courier run --resolved`.
from ._courier import _resolved

for _type in (DecisionState, InputError, Profile, Run, Scenario):
    _type.__module__ = __name__  # courier.Run, not courier._courier.Run

__all__ = [
    "DecisionState", "InputError", "Profile", "Run", "Scenario",
    "calibrate", "cli", "compare", "load_scenario", "plan", "plan_json", "planners",
    "register_scheduler", "run", "run_json", "sched1", "schedulers", "simulate",
]


def run(source, *, scheduler=None, seed=None, planner=None):
    """As `courier run --json`: a dict. scheduler, seed and planner override
    the scenario's."""
    return _courier.run(source, scheduler=scheduler, seed=seed, planner=planner)


def run_json(source, *, scheduler=None, seed=None, planner=None):
    """The line `courier run --json` prints, byte for byte."""
    return _courier.run_json(source, scheduler=scheduler, seed=seed, planner=planner)


def simulate(source, *, scheduler=None, seed=None, planner=None):
    """Simulate a grid scenario: a Run (its legs and trace as columns)."""
    return _courier.simulate(source, scheduler=scheduler, seed=seed, planner=planner)


def plan(source, *, scheduler=None, profile=None):
    """As `courier plan --json`: a dict. profile: a Profile or a profile file."""
    return _courier.plan(source, scheduler=scheduler, profile=profile)


def plan_json(source, *, scheduler=None, profile=None):
    """The line `courier plan --json` prints, byte for byte."""
    return _courier.plan_json(source, scheduler=scheduler, profile=profile)


def load_scenario(source):
    """A Scenario from a file name or a dict in the YAML schema."""
    return _courier.load_scenario(source)


def register_scheduler(name, function, *, help="a scheduler written in Python", decide=None,
                       replace=False, baseline=False, plans_until_complete=False,
                       departs_after_arrival=False, plans_everything_first=False,
                       improved_profile=False):
    """Register a scheduler written in Python under `name`, known everywhere
    (run, plan, compare, `scheduler:` in a scenario).

    function(profile, legs) -> deliberation seconds per leg, decided up front
    (legs: the leg distances). decide(state) -> seconds per open leg, if
    given, makes it a closed loop: called at every decision point of a run
    (each arrival and each end of a planning slice, as pr1-cl) with a
    DecisionState, it returns the open legs' allotments (each a finite number
    >= 0, the first open leg's counting its work done).

    replace=True replaces a scheduler registered from Python under that name
    (its function and decide; its help and traits must stay the same), as
    re-running a notebook cell does; without it a taken name is a ValueError.
    Built-in schedulers are never replaced. The traits are
    scheduling/scheduler.hpp's; improved_profile plans with the profile of
    legs in 2-opt's improved order."""
    _courier.register_scheduler(
        name, function, help=help, decide=decide, replace=replace, baseline=baseline,
        plans_until_complete=plans_until_complete, departs_after_arrival=departs_after_arrival,
        plans_everything_first=plans_everything_first, improved_profile=improved_profile)


def sched1(profile, legs):
    """Sched-1 (Pr-I, optimal for a fixed tour): deliberation seconds per leg
    for legs of these distances, planned from scratch."""
    return _courier.sched1(profile, legs)


def schedulers():
    """Every scheduler's row: name, help and traits (built-in, then registered)."""
    return _courier.schedulers()


def planners():
    """The path planners' names, comma-separated."""
    return _courier.planners()


def cli(*args):
    """courier ARGS...: (exit status, stdout, stderr), in-process."""
    return _courier.cli(*map(str, args))


def _numbers(values, dtype):
    try:
        import numpy
    except ImportError:
        return list(values)
    return numpy.array(list(values), dtype=dtype)


def _arguments(command, options):
    """Keyword options as the CLI's arguments: trials=20 -> --trials 20,
    no_progress=True -> --no-progress, schedulers=["none", "pr1"] ->
    --schedulers none,pr1, merge=[a, b] -> --merge a b; None and False are
    left out. An unknown keyword is a TypeError naming it."""
    known = {name: (flag, many) for name, flag, many in _courier._command_options(command)}
    args = []
    for key, value in options.items():
        if key not in known:
            close = _difflib.get_close_matches(key, known, n=1)
            hint = f" (did you mean {close[0]!r}?)" if close else ""
            raise TypeError(f"{command}() got an unexpected keyword argument {key!r}{hint}")
        flag, many = known[key]
        name = "--" + key.replace("_", "-")
        if value is None or value is False:
            continue
        if flag:
            if value is not True:
                raise TypeError(f"{command}(): {key} is a flag: True or False, not {value!r}")
            args.append(name)
        elif isinstance(value, (list, tuple)):
            items = [str(_os.fspath(v)) if hasattr(v, "__fspath__") else str(v) for v in value]
            args += [name, *items] if many else [name, ",".join(items)]
        else:
            args += [name, str(_os.fspath(value)) if hasattr(value, "__fspath__") else str(value)]
    return args


def compare(*scenarios, **options):
    """courier compare SCENARIOS... with the CLI's options as keywords
    (trials=20, seed=1, schedulers=["pr1", "mine"], expansion_cost=0.9,
    threads=2, csv=FILE, plots=DIR, ...; `courier compare --help` lists them).
    An unknown keyword raises TypeError; a bad value, InputError. Returns a
    dict: 'report' (what the CLI prints), 'csv' (the --csv text, byte for
    byte), 'schedulers' (labels in order) and 'trials' ({label: {'predicted',
    'simulated', 'seed'}}: NumPy arrays, or lists without NumPy)."""
    with _tempfile.TemporaryDirectory() as scratch:
        csv_file = options.pop("csv", None) or _os.path.join(scratch, "compare.csv")
        options.setdefault("no_progress", "progress" not in options)
        args = ["compare", *map(_os.fspath, scenarios),
                *_arguments("compare", dict(options, csv=csv_file))]
        report = _courier._cli_checked(args)
        with open(csv_file, newline="") as f:
            text = f.read()
    rows = list(_csv.DictReader(text.splitlines()))
    labels = list(dict.fromkeys(r["scheduler"] for r in rows))
    trials = {}
    for label in labels:
        mine = [r for r in rows if r["scheduler"] == label]
        trials[label] = {
            "predicted": _numbers((float(r["predicted"]) for r in mine), "float64"),
            "simulated": _numbers((float(r["simulated"]) for r in mine), "float64"),
            "seed": _numbers((int(r["seed"]) for r in mine), "uint64"),
        }
    return {"report": report, "csv": text, "schedulers": labels, "trials": trials}


def calibrate(**options):
    """courier calibrate with the CLI's options as keywords (legs=2400,
    tour_trials=300, seed=1, out=FILE, plots=DIR, threads=2, ...). An unknown
    keyword raises TypeError. Returns a dict: 'report' (what the CLI prints),
    'profile_yaml' (the --out text, byte for byte) and 'profile' (its path
    profile, a Profile)."""
    with _tempfile.TemporaryDirectory() as scratch:
        out = options.pop("out", None) or _os.path.join(scratch, "profile.yaml")
        options.setdefault("no_progress", "progress" not in options)
        report = _courier._cli_checked(["calibrate", *_arguments("calibrate", dict(options, out=out))])
        with open(out) as f:
            text = f.read()
        profile = Profile.load(out)
    return {"report": report, "profile_yaml": text, "profile": profile}
