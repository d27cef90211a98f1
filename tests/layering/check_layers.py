#!/usr/bin/env python3
"""Checks that every #include "..." in the tree respects the layers.

Dependencies run one way (README.md, "Architecture"):

    scheduling/, planners/        nothing of ours
    sim/ kernel                   nothing but itself (it knows no planner or scheduler)
    sim/                          planners/, scheduling/
    tools/io                      sim/ and below
    tools/scenario                tools/io and below
    tools/runs                    tools/scenario and below
    tools/experiments             tools/runs and below
    tools/cli                     tools/experiments and below
    tools/soak, tools/benchmarks  tools/experiments and below
    tools/examples, tools/python  tools/cli and below (examples: themselves too)
    fuzz/                         tools/scenario and below
    tests/                        anything

and that no file refers to ../shared (the repository stands alone).

Usage: check_layers.py ROOT         exit 1 and one line per violation
       check_layers.py --self-test  checks the checker on a tree it builds
"""
import os
import re
import sys
import tempfile

BASE = {"scheduling", "planners"}
SIM = BASE | {"sim"}
IO = SIM | {"tools/io"}
SCENARIO = IO | {"tools/scenario"}
RUNS = SCENARIO | {"tools/runs"}
EXPERIMENTS = RUNS | {"tools/experiments"}
CLI = EXPERIMENTS | {"tools/cli"}

# The kernel: the event queue and the simulation loop.
KERNEL = {"sim/event_queue.hpp", "sim/simulation.hpp", "sim/simulation.cpp",
          "sim/detail/small_handler.hpp"}

# Folder of a file -> the folders it may include from (longest prefix wins).
ALLOWED = {
    "scheduling": {"scheduling"},
    "planners": {"planners"},
    "sim": SIM,
    "tools/io": IO,
    "tools/scenario": SCENARIO,
    "tools/runs": RUNS,
    "tools/experiments": EXPERIMENTS,
    "tools/cli": CLI,
    "tools/soak": EXPERIMENTS,
    "tools/benchmarks": EXPERIMENTS,
    "tools/examples": CLI | {"tools/examples"},
    "tools/python": CLI,
    "fuzz": SCENARIO | {"fuzz"},
    "tests": None,  # anything
}

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
SOURCES = (".cpp", ".hpp", ".h", ".cc", ".in")


def layer_of(path, table):
    best = None
    for folder in table:
        if path == folder or path.startswith(folder + "/"):
            if best is None or len(folder) > len(best):
                best = folder
    return best


def check(root):
    violations = []
    for folder in ALLOWED:
        top = os.path.join(root, folder)
        for dirpath, _, files in os.walk(top):
            for name in sorted(files):
                if not name.endswith(SOURCES):
                    continue
                full = os.path.join(dirpath, name)
                rel = os.path.relpath(full, root).replace(os.sep, "/")
                layer = layer_of(rel, ALLOWED)
                allowed = ALLOWED[layer]
                with open(full, encoding="utf-8", errors="replace") as f:
                    for number, line in enumerate(f, 1):
                        m = INCLUDE.match(line)
                        if not m:
                            continue
                        target = m.group(1)
                        if "/" not in target:
                            continue  # a file beside it
                        if rel in KERNEL:
                            if target not in KERNEL:
                                violations.append(f"{rel}:{number}: the kernel includes "
                                                  f"{target}; it may include only the kernel")
                            continue
                        if allowed is None:
                            continue
                        target_layer = layer_of(target, ALLOWED)
                        if target_layer is None:
                            violations.append(f"{rel}:{number}: includes {target}, "
                                              "which is in no layer")
                        elif target_layer not in allowed:
                            violations.append(f"{rel}:{number}: {layer}/ must not include "
                                              f"{target} ({target_layer}/ is not below it)")
    return violations


def stands_alone(root):
    """Nothing in the repository may need the sibling folder ../shared."""
    found = []
    for dirpath, dirs, files in os.walk(root):
        dirs[:] = [d for d in dirs if d not in (".git", "build") and not d.startswith("build")]
        for name in files:
            full = os.path.join(dirpath, name)
            rel = os.path.relpath(full, root).replace(os.sep, "/")
            if rel == "tests/layering/check_layers.py":
                continue
            try:
                with open(full, encoding="utf-8") as f:
                    for number, line in enumerate(f, 1):
                        if "../shared" in line:
                            found.append(f"{rel}:{number}: refers to ../shared; the repository "
                                         "must stand alone")
            except (UnicodeDecodeError, OSError):
                continue
    return found


def self_test():
    cases = {
        "scheduling/a.hpp": ('#include "sim/grid.hpp"\n', 1),
        "planners/b.hpp": ('#include "scheduling/x.hpp"\n', 1),
        "sim/simulation.hpp": ('#include "planners/astar.hpp"\n', 1),
        "sim/execution.hpp": ('#include "planners/astar.hpp"\n#include "tools/io/json.hpp"\n', 1),
        "tools/io/text_file.cpp": ('#include "tools/scenario/scenario.hpp"\n', 1),
        "tools/runs/planning.cpp": ('#include "tools/scenario/scenario.hpp"\n'
                                    '#include "tools/cli/commands.hpp"\n', 1),
        "tools/experiments/batch.cpp": ('#include "tools/runs/planning.hpp"\n', 0),
        "tools/cli/app.cpp": ('#include "tools/experiments/batch.hpp"\n', 0),
        "fuzz/entries.cpp": ('#include "tools/runs/planning.hpp"\n', 1),
        "tests/x_test.cpp": ('#include "tools/cli/app.hpp"\n', 0),
    }
    with tempfile.TemporaryDirectory() as root:
        for rel, (text, _) in cases.items():
            os.makedirs(os.path.dirname(os.path.join(root, rel)), exist_ok=True)
            with open(os.path.join(root, rel), "w") as f:
                f.write(text)
        found = check(root)
        with open(os.path.join(root, "README.md"), "w") as f:
            f.write("see\n../shared/DESIGN.md\n")
        alone = stands_alone(root)
    ok = True
    for rel, (_, expected) in cases.items():
        got = sum(1 for v in found if v.startswith(rel + ":"))
        if got != expected:
            print(f"self-test: {rel}: {got} violations reported, expected {expected}")
            ok = False
    if alone != ["README.md:2: refers to ../shared; the repository must stand alone"]:
        print(f"self-test: stands_alone reported {alone}")
        ok = False
    return 0 if ok else 1


def main():
    if len(sys.argv) == 2 and sys.argv[1] == "--self-test":
        return self_test()
    if len(sys.argv) != 2:
        print(__doc__.strip().splitlines()[-2].strip(), file=sys.stderr)
        return 2
    violations = check(sys.argv[1]) + stands_alone(sys.argv[1])
    for v in violations:
        print(v)
    return 1 if violations else 0


if __name__ == "__main__":
    sys.exit(main())
