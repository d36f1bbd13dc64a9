"""pdff from Python: proximodistal freezing and freeing of degrees of freedom.

A reference implementation of Stulp & Oudeyer's result that proximodistal
freezing and freeing of degrees of freedom emerges from stochastic
optimisation, in Rust, with numpy in and out:

- ``Morphology.from_urdf(path, joints=None, lock=None, tip=None)`` and
  ``Morphology.paper(name)``: planar arms;
- ``Arm(morphology)``: where the joints and the hand are, for one posture or
  a batch;
- ``PiBB(mean, ...)``: the optimizer, ask/tell, on any cost of your own;
  ``minimize(f, x0, ...)``: the one-call form;
- ``Session(morphology, target, ...)``: one learning session, ``.run()``
  gives its curves as arrays;
- ``reproduce(...)``, ``paper(...)``, ``ablate(...)``, ``sweep(...)``,
  ``map(...)``, ``mechanism(...)``, ``robots(...)``: the studies of the commands of the same names, through the
  same plans of the library (the same request writes the same files).

The GIL is released while Rust works, and Ctrl-C stops a long run within
one update. Errors are the exceptions of this module (``UrdfError``,
``ParameterError``, ...), with the library's messages.
"""

from pdff._errors import (
    OptimizerError,
    ParameterError,
    PdffError,
    RerunUnavailable,
    SimulationError,
    StudyError,
    UrdfError,
)
from pdff._pdff import (
    HAS_RERUN,
    Arm,
    MinimizeResult,
    Morphology,
    PiBB,
    Session,
    SessionResult,
    __version__,
    ablate,
    map,
    mechanism,
    minimize,
    paper,
    reproduce,
    robots,
    sweep,
)

__all__ = [
    "HAS_RERUN",
    "Arm",
    "MinimizeResult",
    "Morphology",
    "OptimizerError",
    "ParameterError",
    "PdffError",
    "PiBB",
    "RerunUnavailable",
    "Session",
    "SessionResult",
    "SimulationError",
    "StudyError",
    "UrdfError",
    "__version__",
    "ablate",
    "map",
    "mechanism",
    "minimize",
    "paper",
    "reproduce",
    "robots",
    "sweep",
]
