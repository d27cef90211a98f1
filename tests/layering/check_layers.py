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

and that no file refers to ../shared (the repository stands alone), and that
every repository path a comment or docstring cites (from the root:
scheduling/..., tools/..., tests/..., docs/..., scenarios/..., ...) exists.
Not checked: paths in code and string literals (user paths in examples),
patterns (docs/results/*/...), relative paths (../x, maps/y), URLs, files
the build writes (*_text.cpp, NAME from NAME.in), and the folders of
recorded outputs and third-party data (NOT_SCANNED).

Usage: check_layers.py ROOT         exit 1 and one line per violation
       check_layers.py --self-test  checks the checker on a tree it builds
"""
import ast
import io
import os
import re
import sys
import tempfile
import tokenize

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


# Repository paths cited in comments and docstrings must exist. A path is
# cited from the repository's root: it starts with one of these folders.
TOP = ("scheduling", "planners", "sim", "tools", "tests", "docs", "scenarios", "fuzz")
CITED = re.compile(r"(?<![\w./$~-])((?:%s)/[\w./-]*[\w/])" % "|".join(TOP))
# Not scanned: build trees, recorded outputs and third-party data.
NOT_SCANNED = ("build", "docs/results", "tests/data", "scenarios/regression", "fuzz/regressions")
HASH_COMMENTED = (".sh", ".cmake", ".yaml", ".yml", ".dict", ".gdb", "CMakeLists.txt")
C_STRING = re.compile(r'R"(?P<d>[^(\s]*)\(.*?\)(?P=d)"|"(?:\\.|[^"\\\n])*"|\'(?:\\.|[^\'\\\n])\'',
                      re.S)
C_COMMENT = re.compile(r"//[^\n]*|/\*.*?\*/", re.S)


def comments_of(path, text):
    """(line, text) of each comment and docstring in a file, or None if not scanned."""
    name = os.path.basename(path)
    first = text.split("\n", 1)[0]
    if name.endswith(SOURCES):
        found = []
        # Blank out string literals (keeping their newlines) so that "//" or a
        # path inside a string is not taken for a comment.
        code = C_STRING.sub(lambda m: re.sub(r"[^\n]", " ", m[0]), text)
        for m in C_COMMENT.finditer(code):
            found.append((code.count("\n", 0, m.start()) + 1, text[m.start():m.end()]))
        return found
    if name.endswith(".py") or (not os.path.splitext(name)[1] and "python" in first):
        return python_comments(text)
    if name.endswith(HASH_COMMENTED) or (not os.path.splitext(name)[1] and first.startswith("#!")):
        found = []
        for number, line in enumerate(text.split("\n"), 1):
            m = re.search(r"(?:^|\s)#(.*)$", line)
            if m:
                found.append((number, m[1]))
        return found
    return None


def python_comments(text):
    found = []
    try:
        for tok in tokenize.generate_tokens(io.StringIO(text).readline):
            if tok.type == tokenize.COMMENT:
                found.append((tok.start[0], tok.string))
        tree = ast.parse(text)
    except (SyntaxError, tokenize.TokenError):
        return found
    for node in ast.walk(tree):
        if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)):
            body = node.body
            if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant) \
                    and isinstance(body[0].value.value, str):
                found.append((body[0].lineno, body[0].value.value))
    return found


def cited_exists(root, path):
    path = path.rstrip(".")
    if os.path.exists(os.path.join(root, path)):
        return True
    # Generated at build time from a template beside it (NAME.in), or a
    # module named without its extension (sim/closed_loop: .hpp and .cpp).
    if os.path.exists(os.path.join(root, path + ".in")):
        return True
    folder, stem = os.path.split(os.path.join(root, path))
    return os.path.isdir(folder) and any(f.startswith(stem + ".") for f in os.listdir(folder))


def dead_paths(root):
    """file:line: cites PATH, which does not exist."""
    found = []
    for dirpath, dirs, files in os.walk(root):
        rel_dir = os.path.relpath(dirpath, root).replace(os.sep, "/")
        dirs[:] = sorted(d for d in dirs if not d.startswith((".", "build"))
                         and (f"{rel_dir}/{d}" if rel_dir != "." else d) not in NOT_SCANNED)
        for name in sorted(files):
            full = os.path.join(dirpath, name)
            rel = os.path.relpath(full, root).replace(os.sep, "/")
            try:
                with open(full, encoding="utf-8") as f:
                    text = f.read()
            except (UnicodeDecodeError, OSError):
                continue
            comments = comments_of(rel, text)
            for number, comment in comments or []:
                for m in CITED.finditer(comment):
                    after = comment[m.end():m.end() + 1]
                    if after in ("*", "{", "<", "$", "[") or "_text.cpp" in m[1]:
                        continue  # a pattern, or a file the build writes
                    if not cited_exists(root, m[1]):
                        line = number + comment.count("\n", 0, m.start())
                        found.append((rel, line,
                                      f"{rel}:{line}: cites {m[1]}, which does not exist"))
    return [text for _, _, text in sorted(found)]


# Files that cite paths, for the self-test: what dead_paths must report.
CITING = {
    "tools/io/cites.hpp": (
        "// See tools/io/text_file.cpp and sim/execution (both exist), tools/batch.hpp\n"
        "/* and, in a block,\n   tests/layering_test.py. */\n"
        'const char* kUser = "scenarios/mine.yaml";  // a string: not a citation\n'
        "// https://example.org/tools/gone.hpp, docs/results/*/summary.txt, ../tools/x.hpp,\n"
        "// tools/runs/page_text.cpp (the build writes it), tools/io/version.hpp (from .in)\n"),
    "tools/io/version.hpp.in": "// a template\n",
    "tools/script": "#!/usr/bin/env python3\n\"\"\"Reads docs/gone.md.\"\"\"\n"
                    "x = 'tools/not/a/comment.py'  # but tools/python/README.md is\n",
    "tools/run.sh": "echo tools/io/nothing.hpp  # cites scenarios/examples/gone.yaml\n",
    "tools/CMakeLists.txt": "# tests/layering/check_layers.py exists\n",
    "tests/layering/check_layers.py": "",
    "docs/results/old.txt": "# recorded output: tools/gone.hpp not checked\n",
}
DEAD = ["tools/io/cites.hpp:1: cites tools/batch.hpp, which does not exist",
        "tools/io/cites.hpp:3: cites tests/layering_test.py, which does not exist",
        "tools/run.sh:1: cites scenarios/examples/gone.yaml, which does not exist",
        "tools/script:2: cites docs/gone.md, which does not exist",
        "tools/script:3: cites tools/python/README.md, which does not exist"]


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
        for rel, text in CITING.items():
            os.makedirs(os.path.dirname(os.path.join(root, rel)) or root, exist_ok=True)
            with open(os.path.join(root, rel), "w") as f:
                f.write(text)
        dead = dead_paths(root)
    ok = True
    for rel, (_, expected) in cases.items():
        got = sum(1 for v in found if v.startswith(rel + ":"))
        if got != expected:
            print(f"self-test: {rel}: {got} violations reported, expected {expected}")
            ok = False
    if alone != ["README.md:2: refers to ../shared; the repository must stand alone"]:
        print(f"self-test: stands_alone reported {alone}")
        ok = False
    if dead != DEAD:
        print("self-test: dead_paths reported\n  " + "\n  ".join(dead) + "\nexpected\n  " +
              "\n  ".join(DEAD))
        ok = False
    return 0 if ok else 1


def main():
    if len(sys.argv) == 2 and sys.argv[1] == "--self-test":
        return self_test()
    if len(sys.argv) != 2:
        print(__doc__.strip().splitlines()[-2].strip(), file=sys.stderr)
        return 2
    violations = check(sys.argv[1]) + stands_alone(sys.argv[1]) + dead_paths(sys.argv[1])
    for v in violations:
        print(v)
    return 1 if violations else 0


if __name__ == "__main__":
    sys.exit(main())
