"""uavsim: a simulation testbed for UAV obstacle avoidance, from Python.

The same C++ as the command line (the module ``uavsim._core``): scenarios loaded and validated
by its loader, flights that are `uavsim run`'s bit for bit, plans, Monte Carlo batches, and
``Env``, a flight stepped one control period at a time. ``uavsim.gym`` (needs gymnasium) has
gymnasium environments for reinforcement learning. docs/python.md is the guide.
"""
from . import _core
from ._core import *  # noqa: F401,F403  every public binding of the C++ core
from ._core import __version__
from ._data import DATA_DIR

__all__ = [name for name in dir(_core) if not name.startswith("_")] + ["DATA_DIR", "__version__"]
