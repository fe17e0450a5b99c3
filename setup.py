"""`pip install .`: builds the Python module with the project's CMake and
packs it with what it needs at run time.

The wheel's `footfall/` holds the package's Python files, the compiled
module `_footfall` and its type stub, footfall's shared libraries beside it
(the module's RUNPATH includes `$ORIGIN`) and the data folder (`data_path()`
finds it there). The CMake build folder is `$FOOTFALL_BUILD_DIR` if set (an
existing build is reused: only what changed is rebuilt), else `build/pip`,
configured as a Release build of the library and the module."""

import os
import re
import shutil
import subprocess
import tempfile
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py
from setuptools.dist import Distribution

ROOT = Path(__file__).resolve().parent


def cmake_version():
    """The version, from CMakeLists.txt's project() (the one place it is written)."""
    match = re.search(r"project\(footfall VERSION ([0-9.]+)", (ROOT / "CMakeLists.txt").read_text())
    return match.group(1)


class Binary(Distribution):
    """The wheel carries compiled code: tagged for this platform and Python."""

    def has_ext_modules(self):
        return True


class BuildWithCMake(build_py):
    def run(self):
        super().run()
        build = Path(os.environ.get("FOOTFALL_BUILD_DIR") or ROOT / "build" / "pip")
        if not (build / "CMakeCache.txt").exists():
            subprocess.check_call(
                ["cmake", "-S", str(ROOT), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
                 "-DFOOTFALL_BUILD_TESTS=OFF", "-DFOOTFALL_BUILD_BENCHMARKS=OFF",
                 "-DFOOTFALL_BUILD_CLI=OFF", "-DFOOTFALL_BUILD_PYTHON=ON"])
        subprocess.check_call(["cmake", "--build", str(build), "--target", "footfall_python",
                               "-j", os.environ.get("FOOTFALL_JOBS", "2")])
        package = Path(self.build_lib) / "footfall"
        with tempfile.TemporaryDirectory() as stage:
            subprocess.check_call(["cmake", "--install", str(build), "--prefix", stage],
                                  stdout=subprocess.DEVNULL)
            installed = next(Path(stage).glob("**/dist-packages/footfall"))
            for f in installed.iterdir():
                shutil.copy2(f, package / f.name)
            # The shared libraries under the names the module asks for (their SONAMEs).
            for lib in Path(stage).glob("**/libfootfall_*.so.*"):
                if not lib.is_symlink() and lib.parent != installed:
                    soname = re.sub(r"(\.so\.\d+\.\d+)\.\d+$", r"\1", lib.name)
                    shutil.copy2(lib, package / soname)
        shutil.rmtree(package / "data", ignore_errors=True)
        shutil.copytree(ROOT / "data", package / "data")


setup(
    version=cmake_version(),
    packages=["footfall"],
    package_dir={"footfall": "bindings/python/footfall"},
    distclass=Binary,
    cmdclass={"build_py": BuildWithCMake},
    zip_safe=False,
)
