"""What the Python tests share: where the command line tool and the data are
(ctest sets FOOTFALL_CLI and FOOTFALL_DATA_DIR; by hand, from the source
folder, the defaults serve)."""

import os

import pytest


@pytest.fixture(scope="session")
def footfall_cli():
    """The footfall command line tool."""
    return os.environ.get("FOOTFALL_CLI", "footfall")


@pytest.fixture(scope="session")
def data_file():
    """The path of a file under the data folder: data_file("suites", "smoke.json")."""
    root = os.environ.get("FOOTFALL_DATA_DIR", "data")
    return lambda *parts: os.path.join(root, *parts)
