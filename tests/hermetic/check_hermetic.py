#!/usr/bin/env python3
"""Checks that every CTest test of a build tree is hermetic.

Every test but the fixture fresh_test_caches must require that fixture and
set COURIER_CACHE_DIR to a folder of its own, CACHES/NAME; the fixture must
be a setup fixture that removes CACHES. So a test never reads a
calibration cached by an earlier run, another test or the user
(tests/CMakeLists.txt, courier_hermetic).

It first checks itself on made-up test lists (each flaw must be reported),
then the build tree's list as `ctest --show-only=json-v1` prints it.

Usage: check_hermetic.py CTEST BUILD_DIR CACHES   exit 1 and one line per flaw
"""
import json
import os
import subprocess
import sys

FIXTURE = "courier_test_caches"
SETUP = "fresh_test_caches"


def properties(test):
    return {p["name"]: p["value"] for p in test.get("properties", [])}


def flaws(tests, caches):
    found = []
    names = [t["name"] for t in tests]
    if SETUP not in names:
        found.append("no %s test" % SETUP)
    seen = {}
    for t in tests:
        name, props = t["name"], properties(t)
        if name == SETUP:
            if FIXTURE not in props.get("FIXTURES_SETUP", []):
                found.append("%s: not the setup of the fixture %s" % (name, FIXTURE))
            command = t.get("command", [])
            if command[-3:-1] != ["rm", "-rf"] or os.path.normpath(command[-1]) != caches:
                found.append("%s: does not remove %s: %s" % (name, caches, " ".join(command)))
            continue
        if FIXTURE not in props.get("FIXTURES_REQUIRED", []):
            found.append("%s: does not require the fixture %s (courier_hermetic)" % (name, FIXTURE))
        dirs = [m[len("COURIER_CACHE_DIR=set:"):]
                for m in props.get("ENVIRONMENT_MODIFICATION", [])
                if m.startswith("COURIER_CACHE_DIR=set:")]
        own = os.path.join(caches, name)
        if [os.path.normpath(d) for d in dirs] != [own]:
            found.append("%s: COURIER_CACHE_DIR is not set to its own %s (courier_hermetic)"
                         % (name, own))
        if any(e.startswith("COURIER_CACHE_DIR=") for e in props.get("ENVIRONMENT", [])):
            found.append("%s: ENVIRONMENT sets COURIER_CACHE_DIR" % name)
        for d in dirs:
            if d in seen:
                found.append("%s: shares its cache folder with %s" % (name, seen[d]))
            seen[d] = name
    return found


def test(name, env=None, fixtures=None, command=None, setup=None):
    props = []
    if env is not None:
        props.append({"name": "ENVIRONMENT_MODIFICATION", "value": env})
    if fixtures is not None:
        props.append({"name": "FIXTURES_REQUIRED", "value": fixtures})
    if setup is not None:
        props.append({"name": "FIXTURES_SETUP", "value": setup})
    return {"name": name, "command": command or [name], "properties": props}


def self_test():
    caches = "/b/test-caches"
    fixture = test(SETUP, command=["cmake", "-E", "rm", "-rf", caches], setup=[FIXTURE])

    def good(name):
        return test(name, env=["COURIER_CACHE_DIR=set:%s/%s" % (caches, name)], fixtures=[FIXTURE])

    assert flaws([fixture, good("a"), good("b")], caches) == []
    bad = {
        "no fixture test": [good("a")],
        "fixture removes nothing": [test(SETUP, command=["true"], setup=[FIXTURE]), good("a")],
        "fixture not a setup": [test(SETUP, command=fixture["command"]), good("a")],
        "no environment": [fixture, test("a", fixtures=[FIXTURE])],
        "no fixture required": [fixture, test("a", env=good("a")["properties"][0]["value"])],
        "another test's folder": [fixture, good("a"), test("b", env=good("a")["properties"][0]
                                                           ["value"], fixtures=[FIXTURE])],
        "a folder outside": [fixture, test("a", env=["COURIER_CACHE_DIR=set:/tmp/c"],
                                           fixtures=[FIXTURE])],
    }
    for what, tests in bad.items():
        if not flaws(tests, caches):
            sys.exit("check_hermetic self-test: no flaw found in a list with %s" % what)


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    ctest, build, caches = sys.argv[1], sys.argv[2], os.path.normpath(sys.argv[3])
    self_test()
    listed = subprocess.run([ctest, "--show-only=json-v1"], cwd=build, check=True,
                            capture_output=True, text=True).stdout
    tests = json.loads(listed)["tests"]
    found = flaws(tests, caches)
    for f in found:
        print("hermetic_test: " + f)
    if found:
        return 1
    print("hermetic_test: %d tests, each with its own fresh cache folder under %s"
          % (len(tests), caches))
    return 0


if __name__ == "__main__":
    sys.exit(main())
