"""The Python module `courier` against the CLI (docs/contracts.md, "Python")."""
import json

import numpy
import pytest

import courier
from conftest import SOURCE, cli


def test_run_is_the_cli_json(scenarios):
    corridor = scenarios / "examples" / "corridor.yaml"
    _, out, _ = cli("run", corridor, "--json")
    assert courier.run_json(corridor) == out.rstrip("\n")  # byte for byte
    assert courier.run(str(corridor)) == json.loads(out)  # same keys, same values
    _, out, _ = cli("run", corridor, "--json", "--scheduler", "pr2", "--seed", 7)
    assert courier.run(corridor, scheduler="pr2", seed=7) == json.loads(out)


def test_regression_scenarios_byte_for_byte(scenarios):
    for yaml in sorted((scenarios / "regression").glob("*.yaml"))[:4]:
        _, out, _ = cli("run", yaml, "--json")
        assert courier.run_json(yaml) == out.rstrip("\n"), yaml.name


def test_plan_is_the_cli_json(scenarios):
    abstract = scenarios / "examples" / "abstract.yaml"
    _, out, _ = cli("plan", abstract, "--json")
    assert courier.plan_json(abstract) == out.rstrip("\n")
    plan = courier.plan(abstract)
    assert plan == json.loads(out)
    assert plan["predicted_completion"] == 26.0
    assert [leg["deliberation"] for leg in plan["legs"]] == [5.0, 2.0, 3.5]


def test_a_dict_is_a_scenario(tmp_path):
    scenario = {
        "name": "from-python",
        "seed": 3,
        "world": {"width": 24, "height": 24, "obstacle_density": 0.1},
        "deliveries": 4,
        "scheduler": "pr1",
    }
    file = tmp_path / "from-python.yaml"
    file.write_text(json.dumps(scenario))  # JSON is YAML
    _, out, _ = cli("run", file, "--json")
    assert courier.run(scenario) == json.loads(out)
    loaded = courier.load_scenario(scenario)
    assert (loaded.name, loaded.seed, loaded.scheduler) == ("from-python", 3, "pr1")
    loaded.seed = 4
    _, out4, _ = cli("run", file, "--json", "--seed", 4)
    assert courier.run(loaded) == json.loads(out4)


def test_simulate_gives_arrays_that_agree_with_the_json(scenarios):
    run = courier.simulate(scenarios / "examples" / "corridor.yaml")
    legs = run.json["simulation"]["legs"]
    assert isinstance(run.legs["end"], numpy.ndarray)
    assert len(run.legs["end"]) == len(legs)
    for key in ("predicted_begin", "predicted_end", "begin", "end", "expansions"):
        assert numpy.array_equal(run.legs[key], [leg[key] for leg in legs]), key
    assert run.simulated_completion == run.json["simulated_completion"]
    assert run.predicted_completion == run.json["predicted_completion"]
    assert run.legs["end"][-1] == run.simulated_completion
    # The trace: one entry per kernel event, in time order.
    assert len(run.trace["event"]) == run.json["simulation"]["events"]
    assert numpy.all(numpy.diff(run.trace["time"]) >= 0)
    assert set(run.trace["kind"]) <= {"slice_end", "depart", "move"}
    moves = run.trace["kind"] == "move"
    assert moves.sum() == sum(leg["planned_cells"] + leg["fallback_cells"] for leg in legs)
    assert run.violations == []


def cli_message(*args):
    status, _, err = cli(*args, check=False)
    assert status == 2
    line = err.strip()
    assert line.startswith("courier: ")
    return line[len("courier: "):]


def test_errors_carry_the_cli_message(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("seed: 1\nworld: {width: 8, height: 8}\ndeliveries: 2\nschedulr: pr1\n")
    with pytest.raises(courier.InputError) as caught:
        courier.run(bad)
    assert str(caught.value) == cli_message("run", bad, "--json")
    assert f"{bad}:4:1" in str(caught.value)
    assert (caught.value.file, caught.value.line, caught.value.column) == (str(bad), 4, 1)
    assert isinstance(caught.value, ValueError)

    missing = tmp_path / "missing.yaml"
    with pytest.raises(courier.InputError) as caught:
        courier.plan(missing)
    assert str(caught.value) == cli_message("plan", missing)
    assert caught.value.kind == "file"

    with pytest.raises(courier.InputError, match="<dict>:.*unknown key"):
        courier.run({"world": {"width": 8, "height": 8}, "deliveries": 2, "robots": 1})
    with pytest.raises(courier.InputError, match="unknown scheduler 'pr9'"):
        courier.run(SOURCE / "scenarios" / "examples" / "corridor.yaml", scheduler="pr9")
    # Usage errors of compare and calibrate: the option named, as the CLI does.
    with pytest.raises(courier.InputError, match="--trials"):
        courier.compare(trials=0)


def test_compare_is_the_cli_compare(tmp_path):
    csv = tmp_path / "cli.csv"
    _, report, _ = cli("compare", "--trials", 3, "--seed", 5, "--schedulers", "none,pr1",
                       "--csv", csv, "--no-progress")
    result = courier.compare(trials=3, seed=5, schedulers=["none", "pr1"])
    assert result["csv"] == csv.read_text()  # byte for byte
    assert result["report"].split("\nwrote ")[0] == report.split("\nwrote ")[0]
    assert result["schedulers"] == ["none", "pr1"]
    pr1 = result["trials"]["pr1"]
    assert pr1["simulated"].shape == (3,) and pr1["predicted"].dtype == numpy.float64
    assert list(pr1["seed"]) == [5, 6, 7]


def half_of_useful(profile, legs):
    """Half of what the profile can use on every leg."""
    return [profile.max_useful_deliberation(d) / 2 for d in legs]


def test_a_python_scheduler_is_compared_against_pr1():
    if "py-half" not in [s["name"] for s in courier.schedulers()]:
        courier.register_scheduler("py-half", half_of_useful, help="half the useful deliberation")
    one = courier.compare(trials=4, schedulers="none,pr1,py-half", threads=1)
    two = courier.compare(trials=4, schedulers="none,pr1,py-half", threads=2)
    assert one["csv"] == two["csv"]  # the same bytes on any thread count
    table = one["report"]
    assert "\npy-half " in table and "\npr1 " in table
    assert "py-half vs none" in table
    assert one["schedulers"] == ["none", "pr1", "py-half"]
    # In run and plan too, and its decisions are what it returned.
    plan = courier.plan(SOURCE / "scenarios" / "examples" / "abstract.yaml", scheduler="py-half")
    assert plan["scheduler"] == "py-half"
    assert [leg["deliberation"] for leg in plan["legs"]] == [2.5, 1.0, 1.75]
    status, out, _ = courier.cli("plan", SOURCE / "scenarios" / "examples" / "abstract.yaml",
                                 "--json")
    assert status == 0 and json.loads(out)["scheduler"] == "pr1"


def test_python_scheduler_errors_are_input_errors():
    def broken(profile, legs):
        raise RuntimeError("no idea")

    def wrong_length(profile, legs):
        return [1.0]

    courier.register_scheduler("py-broken", broken)
    courier.register_scheduler("py-short", wrong_length)
    abstract = SOURCE / "scenarios" / "examples" / "abstract.yaml"
    with pytest.raises(courier.InputError, match="python scheduler py-broken: RuntimeError: no idea"):
        courier.plan(abstract, scheduler="py-broken")
    with pytest.raises(courier.InputError, match="1 allotments for 3 legs"):
        courier.plan(abstract, scheduler="py-short")
    with pytest.raises(ValueError, match="exists already"):
        courier.register_scheduler("pr1", broken)


def test_profiles_from_a_function_and_a_file(scenarios):
    abstract = scenarios / "examples" / "abstract.yaml"
    x = numpy.linspace(0, 2, 21)
    smooth = courier.Profile.from_function(lambda t: 1 + 2 * numpy.exp(-3 * t), x)
    assert smooth.breakpoints.shape == (21, 2)
    assert smooth.per_cell_travel(0) == pytest.approx(3.0)
    planned = courier.plan(abstract, profile=smooth)
    assert planned["predicted_completion"] != 26.0
    standard = courier.Profile.load(scenarios / "profiles" / "standard.yaml")
    assert courier.plan(abstract, profile=scenarios / "profiles" / "standard.yaml") == \
        courier.plan(abstract, profile=standard)
    with pytest.raises(courier.InputError, match="must fall"):
        courier.Profile([[0, 1.0], [1, 2.0]])


def test_calibrate_is_the_cli_calibrate(tmp_path):
    options = ["--legs", 24, "--tour-trials", 2, "--min-locations", 4, "--max-locations", 6]
    out = tmp_path / "cli.yaml"
    _, report, _ = cli("calibrate", *options, "--out", out, "--no-progress")
    result = courier.calibrate(legs=24, tour_trials=2, min_locations=4, max_locations=6)
    assert result["profile_yaml"] == out.read_text()
    assert result["report"].split("\nwrote ")[0] == report.split("\nwrote ")[0]
    assert numpy.array_equal(result["profile"].breakpoints,
                             courier.Profile.load(out).breakpoints)


def test_the_matplotlib_example_draws(tmp_path):
    import runpy
    import sys

    png = tmp_path / "predicted-vs-simulated.png"
    argv = sys.argv
    sys.argv = ["predicted_vs_simulated.py", "--trials", "3", "--out", str(png)]
    try:
        runpy.run_path(str(SOURCE / "tools" / "python" / "examples" / "predicted_vs_simulated.py"),
                       run_name="__main__")
    finally:
        sys.argv = argv
    assert png.stat().st_size > 1000


def test_a_dict_scenarios_errors_name_the_key_path_not_lines_of_generated_yaml():
    # The dict is read as YAML the user never wrote: no line or column of it.
    with pytest.raises(courier.InputError) as caught:
        courier.run({"world": {"width": 8, "height": "eight"}, "deliveries": 2})
    assert str(caught.value).startswith("<dict>: world.height: expected an integer")
    assert (caught.value.file, caught.value.line, caught.value.column) == ("<dict>", 0, 0)
    with pytest.raises(courier.InputError) as caught:
        courier.plan({"world": {"width": 8, "height": 8}, "deliveries": 2,
                      "planning": {"expansion_cost": -1}})
    assert str(caught.value).startswith("<dict>: planning.expansion_cost: ")
    with pytest.raises(courier.InputError) as caught:
        courier.run({"world": {"map": "no-such.map"}, "deliveries": 2})
    assert str(caught.value).startswith("<dict>: world.map: no-such.map: no such map file")
    assert caught.value.line == 0


def test_a_tour_model_that_does_not_cover_n_is_uncalibrated(tmp_path):
    # scheduling/ finds it ("no lambda for n"), and reports it with its code
    # (scheduling/scheduling_error.hpp): the same kind as the loader's own
    # "no calibrated tour model" (tools/io/scheduling_failure.hpp).
    scenario = tmp_path / "lambda.yaml"
    scenario.write_text(
        "scheduler: pr2\n"
        "profile: {speed: 1.0, a: 1.0, b: 3.0, tau_pt: 0.5}\n"
        "legs: [10, 4, 7]\n"
        "tour_profile: {optimal_length: 15.0, lambda: [[20, 0.3], [30, 0.29]], exchange_time: 0.2}\n")
    with pytest.raises(courier.InputError) as caught:
        courier.plan(scenario)
    assert caught.value.kind == "uncalibrated"
    assert "no lambda for n" in str(caught.value)
    assert str(caught.value) == cli_message("plan", scenario)
def test_python_opens_a_scenario_as_the_cli_does(scenarios):
    # The resolved scenario (the scheduler's row, the world, the profile,
    # classes, spread and tour model per leg order) is the CLI's, overrides
    # included: they are applied before the world is built and resolved.
    corridor = scenarios / "examples" / "corridor.yaml"
    default = scenarios / "default.yaml"
    for source, args in [(default, {}), (default, {"scheduler": "pr2", "seed": 7}),
                         (corridor, {"scheduler": "pr1-cl"})]:
        flags = [x for key, value in args.items() for x in (f"--{key}", value)]
        _, out, _ = cli("run", source, "--resolved", *flags)
        assert courier._resolved(source, **args) == out, (source, args)
    loaded = courier.load_scenario(default)
    loaded.seed = 9
    _, out, _ = cli("plan", default, "--resolved", "--seed", 9)
    assert courier._resolved(loaded) == out
    _, seven, _ = cli("run", default, "--resolved", "--seed", 7)
    assert seven != out  # the digest sees the world
