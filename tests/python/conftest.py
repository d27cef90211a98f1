"""What the tests share: the module under test, the CLI binary it must agree
with, and the repository's scenarios (paths from CTest's environment)."""
import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("COURIER_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
BINARY = os.environ.get("COURIER_BINARY", str(SOURCE / "build" / "release" / "courier"))


def cli(*args, check=True):
    """The courier binary: (status, stdout, stderr)."""
    done = subprocess.run([BINARY, *map(str, args)], capture_output=True, text=True)
    if check and done.returncode != 0:
        raise AssertionError(f"courier {' '.join(map(str, args))}: {done.stderr}")
    return done.returncode, done.stdout, done.stderr


@pytest.fixture
def scenarios():
    return SOURCE / "scenarios"
