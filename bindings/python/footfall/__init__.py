"""footfall: quadruped footstep planning on uneven terrain with a TD(0)-learned value.

The C++ library, bound with pybind11. Frames and units follow REP-103: x
forward, y left, z up, metres and radians, world frame ``map``. Grid arrays
are (ny, nx) with row 0 at minimum y and column 0 at minimum x, in and out.

    import footfall
    terrain = footfall.Terrain.generate("stairs_up", difficulty=0.3, seed=1)
    fmap = terrain.sample()   # or footfall.FootholdMap.from_heights(array, cell, origin=(x, y))
    request = footfall.PlanRequest(map=fmap, start=(0.5, 0.0, 0.0), goal=(5.5, 0.0))
    result = footfall.FootstepPlanner().plan(request)
"""

try:
    import numpy  # noqa: F401  (the module's arrays are numpy arrays)
except ImportError as e:
    import sys

    raise ImportError(
        "footfall needs numpy, which this interpreter (%s) cannot import: install it "
        "(Debian: apt-get install python3-numpy; or pip install numpy), or use the "
        "interpreter footfall was built for, Debian's /usr/bin/python3" % sys.executable) from e

from ._footfall import *  # noqa: F401,F403,E402
from ._footfall import __version__  # noqa: F401,E402


def data_path(relative=""):
    """A path under footfall's data folder (suites, terrains, weights):
    ``$FOOTFALL_DATA_DIR``, else the ``data`` folder inside the package (as
    ``pip install .`` installs it), else the installed ``<prefix>/share/footfall``,
    else the source tree's ``data/`` the module was built from."""
    import os
    from importlib import resources
    from pathlib import Path

    from ._footfall import _source_data_dir

    if os.environ.get("FOOTFALL_DATA_DIR"):
        root = Path(os.environ["FOOTFALL_DATA_DIR"])
    else:
        packaged = Path(str(resources.files(__name__) / "data"))
        here = Path(__file__).resolve().parents  # <prefix>/lib/python3/dist-packages/footfall
        installed = here[4] / "share" / "footfall" if len(here) > 4 else None
        if packaged.is_dir():
            root = packaged
        elif installed and installed.is_dir():
            root = installed
        else:
            root = Path(_source_data_dir)
    return str(root / relative)
