"""What a researcher at a notebook relies on: keyword errors as TypeError,
schedulers re-registered with replace=True, reprs, a Python scheduler's
traceback kept, the module without NumPy (docs/contracts.md, "Python")."""
import os
import subprocess
import sys
import traceback

import pytest

import courier
from conftest import SOURCE

ABSTRACT = SOURCE / "scenarios" / "examples" / "abstract.yaml"
CORRIDOR = SOURCE / "scenarios" / "examples" / "corridor.yaml"


def deliberations(plan):
    return [leg["deliberation"] for leg in plan["legs"]]


def test_an_unknown_keyword_is_a_type_error_naming_it():
    with pytest.raises(TypeError, match="unexpected keyword argument 'trails'.*'trials'"):
        courier.compare(trails=3)
    with pytest.raises(TypeError, match="'tour_trial'"):
        courier.calibrate(tour_trial=2)
    with pytest.raises(TypeError, match="no_progress is a flag"):
        courier.compare(trials=2, no_progress="yes")
    with pytest.raises(TypeError):
        courier.run(CORRIDOR, "pr1")  # options are keyword-only
    # A known keyword with a bad value is the CLI's usage error, as before.
    with pytest.raises(courier.InputError, match="--trials"):
        courier.compare(trials=0)


def test_replace_true_replaces_a_python_scheduler_and_nothing_else():
    courier.register_scheduler("py-notebook", lambda p, legs: [1.0 for _ in legs], help="cell")
    assert deliberations(courier.plan(ABSTRACT, scheduler="py-notebook")) == [1.0, 1.0, 1.0]
    with pytest.raises(ValueError, match="exists already.*replace=True"):
        courier.register_scheduler("py-notebook", lambda p, legs: [0.5 for _ in legs], help="cell")
    courier.register_scheduler("py-notebook", lambda p, legs: [0.5 for _ in legs], help="cell",
                               replace=True)  # the cell run again, edited
    assert deliberations(courier.plan(ABSTRACT, scheduler="py-notebook")) == [0.5, 0.5, 0.5]
    assert [s["name"] for s in courier.schedulers()].count("py-notebook") == 1
    with pytest.raises(ValueError, match="another help or other traits"):
        courier.register_scheduler("py-notebook", lambda p, legs: [0.0 for _ in legs],
                                   help="other", replace=True)
    for builtin in ("pr1", "pr1-cl", "none"):
        with pytest.raises(ValueError, match="cannot be replaced"):
            courier.register_scheduler(builtin, lambda p, legs: [0.0 for _ in legs], replace=True)
    assert deliberations(courier.plan(ABSTRACT, scheduler="pr1")) == [5.0, 2.0, 3.5]
    # replace=True on a new name registers it.
    courier.register_scheduler("py-fresh", lambda p, legs: [2.0 for _ in legs], replace=True)
    assert deliberations(courier.plan(ABSTRACT, scheduler="py-fresh")) == [2.0, 2.0, 2.0]


def test_reprs_say_what_the_object_is(scenarios):
    run = courier.simulate(CORRIDOR, scheduler="pr1")
    text = repr(run)
    assert text.startswith("<courier.Run corridor seed 6 pr1: ")  # the corridor's seed
    assert f"{len(run.legs['end'])} legs" in text and "simulated" in text
    assert repr(courier.load_scenario(CORRIDOR)) == \
        f"<courier.Scenario corridor ({CORRIDOR}) seed 6 pr1>"
    assert repr(courier.Profile.paper(1, 2, 0.5)).startswith("<courier.Profile with ")
    assert type(run).__module__ == "courier"


def raises_deep_inside(profile, legs):
    def helper():
        raise KeyError("the table has no row for this leg")
    helper()


def frames(exception):
    return [frame.name for frame in traceback.extract_tb(exception.__traceback__)]


def test_a_python_schedulers_exception_keeps_its_type_and_traceback():
    courier.register_scheduler("py-raises", raises_deep_inside, replace=True)
    with pytest.raises(courier.InputError) as caught:
        courier.plan(ABSTRACT, scheduler="py-raises")
    assert "python scheduler py-raises: KeyError" in str(caught.value)
    cause = caught.value.__cause__
    assert type(cause) is KeyError and cause.args == ("the table has no row for this leg",)
    assert frames(cause)[-2:] == ["raises_deep_inside", "helper"]
    # From compare's worker threads too.
    with pytest.raises(courier.InputError) as caught:
        courier.compare(trials=2, schedulers=["py-raises"], threads=2)
    assert type(caught.value.__cause__) is KeyError
    assert frames(caught.value.__cause__)[-1] == "helper"
    # Printed as Python prints a chain: the original traceback, then ours.
    printed = "".join(traceback.format_exception(caught.value))
    assert "direct cause" in printed and "in helper" in printed


def test_without_numpy_every_column_is_a_list():
    # A child interpreter in which `import numpy` fails, whatever is installed.
    env = dict(os.environ, COURIER_SOURCE_DIR=str(SOURCE))
    done = subprocess.run([sys.executable, str(SOURCE / "tests" / "python" / "without_numpy.py"),
                           "--hide-numpy"], capture_output=True, text=True, env=env)
    assert done.returncode == 0, done.stderr
    assert "1 passed, 0 failed" in done.stdout



def test_a_dict_scenario_takes_paths_and_numpy_numbers_and_names_what_it_cannot_take():
    import pathlib

    import numpy

    plain = {"seed": 3, "world": {"width": 24, "height": 24}, "deliveries": 4}
    numbers = {"seed": numpy.uint64(3), "world": {"width": numpy.int64(24), "height": 24},
               "deliveries": numpy.int32(4)}
    assert courier.run_json(numbers) == courier.run_json(plain)
    with pytest.raises(courier.InputError) as caught:
        courier.run({"world": {"map": pathlib.Path("no-such.map")}, "deliveries": 2})
    assert str(caught.value).startswith("<dict>: world.map: no-such.map: no such map file")
    with pytest.raises(courier.InputError, match=r"^<dict>: a set is not a scenario value"):
        courier.run({"world": {"width": 8, "height": 8}, "deliveries": 2, "seed": {1}})
