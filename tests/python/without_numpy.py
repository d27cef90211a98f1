"""The module without NumPy: every column is a plain list. Run as a script
by the Python tests (NumPy hidden from a child interpreter) and by tools/test
in a venv that has no NumPy at all; exits non-zero on a failure."""
import os
import pathlib
import sys

SOURCE = pathlib.Path(os.environ.get("COURIER_SOURCE_DIR", pathlib.Path(__file__).parents[2]))


def check():
    try:
        import numpy  # noqa: F401
        raise AssertionError("numpy is importable: this check needs an environment without it")
    except ImportError:
        pass
    import courier

    corridor = SOURCE / "scenarios" / "examples" / "corridor.yaml"
    run = courier.simulate(corridor)
    for name, values in [*run.legs.items(), *run.trace.items()]:
        assert type(values) is list, (name, type(values))
    assert run.legs["end"][-1] == run.simulated_completion
    assert len(run.trace["event"]) == run.json["simulation"]["events"]
    assert set(run.trace["kind"]) <= {"slice_end", "depart", "move"}
    assert all(type(b) is bool for b in run.trace["along_plan"])

    seen = []

    def half(profile, legs):
        seen.append(type(legs))
        return [profile.max_useful_deliberation(d) / 2 for d in legs]

    courier.register_scheduler("py-half-no-numpy", half)
    result = courier.compare(trials=2, seed=3, schedulers=["pr1", "py-half-no-numpy"])
    for columns in result["trials"].values():
        assert all(type(v) is list for v in columns.values()), columns
        assert columns["seed"] == [3, 4]
    assert seen and set(seen) == {list}
    profile = courier.Profile.load(SOURCE / "scenarios" / "profiles" / "standard.yaml")
    assert type(profile.breakpoints) is list and len(profile.breakpoints[0]) == 2
    smooth = courier.Profile.from_function(lambda t: 1 + 2 / (1 + t), [0.0, 0.5, 1.0, 2.0])
    assert smooth.per_cell_travel(0) == 3.0


if __name__ == "__main__":
    if "--hide-numpy" in sys.argv:
        sys.modules["numpy"] = None  # import numpy raises ImportError
    check()
    print("without_numpy: 1 passed, 0 failed")
