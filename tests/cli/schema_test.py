#!/usr/bin/env python3
"""The JSON Schemas in docs/schemas describe what courier prints.

Runs `courier run --json --trace` over every regression and example grid
scenario (every scheduler, tour improvement, carry-over, a Moving AI map)
and validates `run --json` against docs/schemas/run.schema.json and every
trace line against docs/schemas/trace.schema.json (the header, then
events), and the pinned golden traces too. A line cannot tell a closed-loop
decision event by itself (the header names the scheduler), so across lines:
in a closed-loop trace `predicted_completion` is on every end of a path
slice and every arrival's move but the last (after any tour improvement),
and in an open-loop one on none. Then checks that the schemas can fail:
records with a missing or mistyped field, an unknown kind and a header in
the wrong place must each be refused, and the decision check a closed-loop
trace with one prediction removed.

Usage: schema_test.py COURIER SOURCE_DIR
Needs Python's jsonschema (Debian: python3-jsonschema; tools/setup installs it).
"""
import copy
import glob
import json
import os
import subprocess
import sys
import tempfile

try:
    import jsonschema
except ImportError:
    # CMake may have found another Python than Debian's, which has the module.
    if sys.executable != "/usr/bin/python3" and os.path.exists("/usr/bin/python3"):
        os.execv("/usr/bin/python3", ["/usr/bin/python3"] + sys.argv)
    sys.exit("FAIL: Python's jsonschema module is missing: apt-get install python3-jsonschema")


def validator(path):
    with open(path) as f:
        schema = json.load(f)
    cls = jsonschema.validators.validator_for(schema)
    cls.check_schema(schema)
    return schema, cls


def errors(cls, schema, instance, ref=None):
    if ref is not None:
        schema = dict(schema, **{"$ref": "#/$defs/" + ref})
        schema.pop("oneOf", None)
    return [e.message for e in cls(schema).iter_errors(instance)]


def closed_loops(courier):
    """The closed-loop schedulers, from the scheduler table itself."""
    rows = json.loads(subprocess.run([courier, "schedulers", "--json"], capture_output=True,
                                     text=True, check=True).stdout)
    return {row["name"] for row in rows if row["closed_loop"]}


def decision_problems(records, closed_loop_names):
    """Where a trace's predicted_completion is missing or extra (docs/model.md,
    "Closed loop": a decision at every slice end and every arrival but the
    last; before a tour improvement ends only Pr-III's prefix decides, which
    this leaves unchecked)."""
    header, events = records[0], records[1:]
    closed = header["scheduler"] in closed_loop_names
    improving = any(e.get("slice") == "tour" for e in events)
    arrivals = sum(1 for e in events if e["kind"] == "arrival")
    seen, problems = 0, []
    for i, e in enumerate(events):
        if e.get("slice") == "tour":
            improving = False
        if e["kind"] == "arrival":
            seen += 1
            continue
        arrives = (e["kind"] == "move" and i + 1 < len(events)
                   and events[i + 1]["kind"] == "arrival")
        point = e["kind"] == "slice_end" or arrives
        last = arrives and seen + 1 == arrivals
        if improving and closed:
            continue
        want = closed and point and not last
        if ("predicted_completion" in e) != want:
            problems.append("event %d (%s, leg %d): predicted_completion %s" % (
                e["event"], e["kind"], e["leg"], "missing" if want else "not expected"))
    return problems


def main():
    courier, source = sys.argv[1], sys.argv[2]
    trace_schema, trace_cls = validator(os.path.join(source, "docs/schemas/trace.schema.json"))
    run_schema, run_cls = validator(os.path.join(source, "docs/schemas/run.schema.json"))
    scenarios = sorted(glob.glob(os.path.join(source, "scenarios/regression/*.yaml")))
    scenarios += [os.path.join(source, "scenarios/examples", f)
                  for f in ("corridor.yaml", "tour-improvement.yaml", "expensive-planning.yaml")]
    failures = []
    kinds = set()
    closed_names = closed_loops(courier)
    if "pr1-cl" not in closed_names or "pr1" in closed_names:
        failures.append("courier schedulers --json: closed loops %s" % sorted(closed_names))

    def check_trace(lines, name):
        for message in decision_problems([json.loads(l) for l in lines], closed_names):
            failures.append("%s: %s" % (name, message))
        header = json.loads(lines[0])
        for message in errors(trace_cls, trace_schema, header, "header"):
            failures.append("%s: header: %s" % (name, message))
        for number, line in enumerate(lines[1:], start=2):
            record = json.loads(line)
            kinds.add((record.get("kind"), record.get("slice")))
            for message in errors(trace_cls, trace_schema, record, "event"):
                failures.append("%s:%d: %s" % (name, number, message))
        # The whole schema takes each line as one or the other.
        for number, line in enumerate(lines[:3], start=1):
            for message in errors(trace_cls, trace_schema, json.loads(line)):
                failures.append("%s:%d (either): %s" % (name, number, message))

    with tempfile.TemporaryDirectory() as work:
        for scenario in scenarios:
            trace = os.path.join(work, "trace.jsonl")
            out = subprocess.run([courier, "run", scenario, "--json", "--trace", trace],
                                 capture_output=True, text=True, check=True).stdout
            run = json.loads(out)
            for message in errors(run_cls, run_schema, run):
                failures.append("%s: run --json: %s" % (scenario, message))
            with open(trace) as f:
                check_trace(f.read().splitlines(), scenario)
    for name in ("arena", "pr1-cl", "pr1-dp"):
        pinned = os.path.join(source, "scenarios/regression/%s.trace.jsonl" % name)
        with open(pinned) as f:
            check_trace(f.read().splitlines(), pinned)
    golden = os.path.join(source, "scenarios/regression/arena.trace.jsonl")
    for kind in [("slice_end", "path"), ("slice_end", "tour"), ("depart", None), ("move", None),
                 ("arrival", None)]:
        if kind not in kinds:
            failures.append("no trace had a record of kind %s" % (kind,))

    # The schemas must be able to fail.
    with open(golden) as f:
        lines = f.read().splitlines()
    header = json.loads(lines[0])
    move = next(json.loads(l) for l in lines if json.loads(l).get("kind") == "move")
    depart = next(json.loads(l) for l in lines if json.loads(l).get("kind") == "depart")
    bad = []
    h = copy.deepcopy(header); del h["width"]; bad.append(("header without width", h, "header"))
    h = copy.deepcopy(header); h["seed"] = "1"; bad.append(("header with a string seed", h, "header"))
    h = copy.deepcopy(header); h["grid"][0] = "..x"; bad.append(("header with a bad grid row", h, "header"))
    bad.append(("header as an event", header, "event"))
    m = copy.deepcopy(move); del m["along_plan"]; bad.append(("move without along_plan", m, "event"))
    m = copy.deepcopy(move); m["kind"] = "teleport"; bad.append(("unknown kind", m, "event"))
    m = copy.deepcopy(move); m["robot"] = [1]; bad.append(("robot not a cell", m, "event"))
    m = copy.deepcopy(move); m["extra"] = 1; bad.append(("move with an unknown field", m, "event"))
    d = copy.deepcopy(depart); d["path"] = []; bad.append(("depart with an empty path", d, "event"))
    for name, instance, ref in bad:
        if not errors(trace_cls, trace_schema, instance, ref):
            failures.append("the trace schema accepted a %s" % name)
    with open(os.path.join(source, "scenarios/regression/pr1-cl.trace.jsonl")) as f:
        closed = [json.loads(l) for l in f.read().splitlines()]
    decided = [r for r in closed if "predicted_completion" in r]
    if not decided:
        failures.append("the pinned pr1-cl trace has no decision")
    else:
        del decided[len(decided) // 2]["predicted_completion"]
        if not decision_problems(closed, closed_names):
            failures.append("the decision check accepted a decision without its prediction")
    run = json.loads(subprocess.run([courier, "run", scenarios[0], "--json"], capture_output=True,
                                    text=True, check=True).stdout)
    r = copy.deepcopy(run); del r["simulation"]["legs"][0]["expansions"]
    r2 = copy.deepcopy(run); r2["prediction_error"] = "small"
    for name, instance in [("leg without expansions", r), ("string prediction_error", r2)]:
        if not errors(run_cls, run_schema, instance):
            failures.append("the run schema accepted a %s" % name)

    for f in failures[:40]:
        print("FAIL:", f)
    if failures:
        print("%d schema failures" % len(failures))
        return 1
    print("ok: %d scenarios' run --json and traces, the golden traces, and %d bad records refused"
          % (len(scenarios), len(bad) + 3))
    return 0


if __name__ == "__main__":
    sys.exit(main())
