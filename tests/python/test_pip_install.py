"""`pip install .` into a fresh virtual environment, as a user would on
Debian (system site packages for numpy, setuptools and wheel; no network),
then the installed package used from elsewhere: its version and metadata,
its data folder, its type stub, and a plan. And an interpreter without numpy
gets an error that names numpy."""

import ast
import os
import re
import subprocess
import sys

import pytest

import footfall

SOURCE = os.path.dirname(os.path.abspath(os.environ["README"]))
BUILD = os.environ["FOOTFALL_BUILD_DIR"]
PYTHON = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable


def clean_env():
    """The environment without what points at the build or source tree."""
    return {k: v for k, v in os.environ.items()
            if k not in ("PYTHONPATH", "FOOTFALL_DATA_DIR", "FOOTFALL_CLI")}


@pytest.fixture(scope="module")
def venv(tmp_path_factory):
    root = tmp_path_factory.mktemp("venv") / "env"
    subprocess.run([PYTHON, "-m", "venv", "--system-site-packages", str(root)], check=True)
    pip = subprocess.run(
        [str(root / "bin" / "pip"), "install", "--no-build-isolation", "--no-index", "-q", SOURCE],
        env=dict(clean_env(), FOOTFALL_BUILD_DIR=BUILD), capture_output=True, text=True,
        timeout=900)
    assert pip.returncode == 0, pip.stdout + pip.stderr
    return root


def run_in(venv, code, tmp_path):
    r = subprocess.run([str(venv / "bin" / "python"), "-c", code], cwd=tmp_path, env=clean_env(),
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stdout + r.stderr
    return r.stdout


def test_the_installed_package_has_its_version_data_and_stub_and_plans(venv, tmp_path):
    out = run_in(venv, """
import importlib.metadata, os
import numpy as np
import footfall
print(importlib.metadata.version("footfall"))
print(importlib.metadata.requires("footfall"))
print(os.path.dirname(footfall.__file__))
print(footfall.data_path("suites/smoke.json"))
fmap = footfall.FootholdMap.from_heights(np.zeros((100, 150)), 0.02, origin=(0.0, -1.0))
result = footfall.FootstepPlanner().plan(footfall.PlanRequest(map=fmap, start=(0.5, 0.0, 0.0), goal=(1.8, 0.0)))
print(result.status.name)
""", tmp_path).splitlines()
    version, requires, package, smoke, status = out
    cmake = re.search(r"project\(footfall VERSION ([0-9.]+)",
                      open(os.path.join(SOURCE, "CMakeLists.txt")).read()).group(1)
    assert version == cmake == footfall.__version__
    assert requires == "['numpy']"
    assert package.startswith(str(venv)), package  # not the build tree's package
    assert smoke == os.path.join(package, "data", "suites", "smoke.json") and os.path.exists(smoke)
    assert os.path.exists(os.path.join(package, "py.typed"))
    assert os.path.exists(os.path.join(package, "_footfall.pyi"))
    assert status == "success"


def test_the_type_stub_parses_and_names_every_public_member():
    stub = os.path.join(os.path.dirname(footfall.__file__), "_footfall.pyi")
    tree = ast.parse(open(stub).read())
    named = {n.name for n in tree.body if isinstance(n, (ast.ClassDef, ast.FunctionDef))}
    named |= {n.target.id for n in tree.body if isinstance(n, ast.AnnAssign)}
    public = {n for n in dir(footfall._footfall) if not n.startswith("_")}
    assert public <= named, public - named
    plan = next(n for n in tree.body if isinstance(n, ast.ClassDef) and n.name == "FootstepPlanner")
    assert "plan" in {f.name for f in plan.body if isinstance(f, ast.FunctionDef)}


def test_an_interpreter_without_numpy_is_told_to_install_numpy(tmp_path):
    bare = tmp_path / "bare"
    subprocess.run([PYTHON, "-m", "venv", "--without-pip", str(bare)], check=True)
    code = "import sys; sys.path.insert(0, %r); import footfall" % os.path.join(BUILD, "python")
    r = subprocess.run([str(bare / "bin" / "python"), "-c", code], cwd=tmp_path, env=clean_env(),
                       capture_output=True, text=True, timeout=60)
    assert r.returncode != 0
    assert "footfall needs numpy" in r.stderr and "python3-numpy" in r.stderr, r.stderr
