"""The PEP 517 build backend behind `pip install .` (pyproject.toml).

    pip install --no-build-isolation .

builds the CMake target courier_python -- the extension with the same
sources and flags as the CMake build, Release -- and installs the package
tools/python/courier/ with it. It needs no Python package at all (not
setuptools, not wheel): only CMake, a C++ compiler and the Debian packages
tools/setup installs (pybind11-dev, python3-dev, ...), so it works in any
venv, with or without system site packages, and with no network.

The build tree is build/pip-<interpreter> under the source tree (kept, so a
second install rebuilds only what changed), configured for the interpreter
running pip, with ccache as the compiler launcher when ccache is installed,
and warnings left warnings (another compiler's new warning must not stop an
install; CI builds with -Werror).
COURIER_BUILD_DIR=DIR builds the target in DIR instead, an existing tree left
configured as it is (tools/test points it at build/release, whose objects
are then reused); its extension must be the running interpreter's.
"""
import base64
import hashlib
import os
import pathlib
import re
import shutil
import subprocess
import sys
import sysconfig
import zipfile

ROOT = pathlib.Path(__file__).resolve().parents[2]
PACKAGE = ROOT / "tools" / "python" / "courier"
PACKAGE_FILES = ("__init__.py", "__init__.pyi", "py.typed")


def _version():
    text = (ROOT / "CMakeLists.txt").read_text()
    return re.search(r"project\(courier VERSION ([0-9.]+)", text).group(1)


def _tag():
    """The wheel's tag for the running interpreter: cp311-cp311-linux_x86_64."""
    python = f"cp{sys.version_info.major}{sys.version_info.minor}"
    platform = sysconfig.get_platform().replace("-", "_").replace(".", "_")
    return f"{python}-{python}-{platform}"


def _run(args):
    print("courier build:", " ".join(map(str, args)), file=sys.stderr, flush=True)
    subprocess.run(list(map(str, args)), check=True, stdout=sys.stderr)


def _build_extension():
    """Builds courier_python; the path of the extension built."""
    given = os.environ.get("COURIER_BUILD_DIR")
    build = pathlib.Path(given) if given else ROOT / "build" / f"pip-{sys.implementation.cache_tag}"
    if not build.is_absolute():
        build = ROOT / build
    if not (given and (build / "CMakeCache.txt").exists()):
        args = ["cmake", "-S", ROOT, "-B", build, "-DCMAKE_BUILD_TYPE=Release",
                "-DBUILD_TESTING=OFF", "-DCOURIER_PYTHON=ON", "-DCOURIER_WERROR=OFF",
                f"-DPython3_EXECUTABLE={sys.executable}"]
        if shutil.which("ninja") and not (build / "CMakeCache.txt").exists():
            args += ["-G", "Ninja"]
        if shutil.which("ccache"):
            args.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
        _run(args)
    _run(["cmake", "--build", build, "--target", "courier_python", "-j", str(os.cpu_count() or 1)])
    suffix = sysconfig.get_config_var("EXT_SUFFIX")
    built = build / "python" / "courier" / f"_courier{suffix}"
    if not built.exists():
        found = sorted(p.name for p in (build / "python" / "courier").glob("_courier*"))
        raise RuntimeError(f"courier build: {build} has no {built.name} for {sys.executable}"
                           f" (it has: {', '.join(found) or 'none'}; pybind11-dev and python3-dev"
                           " installed? COURIER_BUILD_DIR configured for another Python?)")
    return built


def _metadata(version):
    return (f"Metadata-Version: 2.1\nName: courier\nVersion: {version}\n"
            "Summary: Boddy & Dean's robot courier: time-dependent planning, simulated\n"
            "Requires-Python: >=3.9\nProvides-Extra: numpy\nRequires-Dist: numpy; extra == \"numpy\"\n")


def _record_line(name, data):
    digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
    return f"{name},sha256={digest},{len(data)}"


def build_wheel(wheel_directory, config_settings=None, metadata_directory=None):
    version, tag = _version(), _tag()
    extension = _build_extension()
    dist_info = f"courier-{version}.dist-info"
    files = [(f"courier/{name}", (PACKAGE / name).read_bytes()) for name in PACKAGE_FILES]
    files.append((f"courier/{extension.name}", extension.read_bytes()))
    files.append((f"{dist_info}/METADATA", _metadata(version).encode()))
    files.append((f"{dist_info}/WHEEL", (
        f"Wheel-Version: 1.0\nGenerator: courier build_backend\nRoot-Is-Purelib: false\n"
        f"Tag: {tag}\n").encode()))
    record = [_record_line(name, data) for name, data in files] + [f"{dist_info}/RECORD,,"]
    files.append((f"{dist_info}/RECORD", ("\n".join(record) + "\n").encode()))
    wheel = f"courier-{version}-{tag}.whl"
    partial = pathlib.Path(wheel_directory) / (wheel + ".part")
    with zipfile.ZipFile(partial, "w", zipfile.ZIP_DEFLATED) as z:
        for name, data in files:
            info = zipfile.ZipInfo(name, date_time=(1980, 1, 1, 0, 0, 0))
            info.external_attr = (0o755 if name.endswith(".so") else 0o644) << 16
            info.compress_type = zipfile.ZIP_DEFLATED
            z.writestr(info, data)
    partial.replace(pathlib.Path(wheel_directory) / wheel)  # whole or not at all
    return wheel


def get_requires_for_build_wheel(config_settings=None):
    return []
