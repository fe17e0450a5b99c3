"""footfall: quadruped footstep planning on uneven terrain with a TD(0)-learned value.

The C++ library, bound with pybind11. Frames and units follow REP-103: x
forward, y left, z up, metres and radians, world frame ``map``.

    import footfall
    terrain = footfall.Terrain.generate("stairs_up", difficulty=0.3, seed=1)
    fmap = terrain.sample()
    request = footfall.PlanRequest()
    request.map, request.start, request.goal = fmap, (0.5, 0.0, 0.0), (5.5, 0.0)
    result = footfall.FootstepPlanner().plan(request)
"""

from ._footfall import *  # noqa: F401,F403
from ._footfall import __version__  # noqa: F401
