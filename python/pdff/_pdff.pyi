"""Type stubs of the extension module pdff._pdff (see pdff/__init__.py)."""

from os import PathLike
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

ArrayLike = npt.ArrayLike
Array = npt.NDArray[np.float64]

HAS_RERUN: bool
__version__: str

class Morphology:
    """A planar arm: joints, links and tip, from a URDF file or the paper."""

    @staticmethod
    def from_urdf(
        path: Union[str, "PathLike[str]"],
        joints: Optional[Sequence[str]] = None,
        lock: Optional[Dict[str, float]] = None,
        tip: Optional[str] = None,
    ) -> "Morphology":
        """Loads a URDF arm, or a planar sub-chain of a 3-D one."""
    @staticmethod
    def paper(name: str) -> "Morphology":
        """'human', 'equidistant' or 'inverted_human'."""
    @property
    def name(self) -> str: ...
    @property
    def dofs(self) -> int: ...
    @property
    def lengths(self) -> Array: ...
    @property
    def joint_names(self) -> List[str]: ...
    @property
    def reach(self) -> float: ...
    @property
    def notes(self) -> List[str]: ...

class Arm:
    """The kinematic arm of a morphology."""

    def __init__(self, morphology: Morphology) -> None: ...
    @property
    def dofs(self) -> int: ...
    def end_effector(self, q: ArrayLike) -> Array:
        """(2,) for q of shape (D,); (N, 2) for a batch (N, D)."""
    def joint_positions(self, q: ArrayLike) -> Array:
        """(D + 1, 2) for one posture; (N, D + 1, 2) for a batch."""

class PiBB:
    """PI^BB, ask/tell, one Gaussian per block of the parameter vector."""

    def __init__(
        self,
        mean: ArrayLike,
        sigma: Optional[float] = None,
        blocks: Optional[Sequence[int]] = None,
        samples: int = 20,
        covariance: str = "full",
        weighting: str = "pibb",
        h: float = 10.0,
        elites: Optional[int] = None,
        floor: float = 0.05,
        relative_floor: Optional[float] = None,
        ceiling: Optional[float] = None,
        mean_as_first_sample: bool = False,
        seed: int = 1,
    ) -> None: ...
    def ask(self) -> Array:
        """K samples, shape (K, n)."""
    def tell(self, costs: ArrayLike) -> None:
        """The costs (K,) of the samples last asked."""
    @property
    def mean(self) -> Array: ...
    @property
    def covariance(self) -> Array: ...
    @property
    def lambdas(self) -> Array: ...
    @property
    def updates(self) -> int: ...
    @property
    def dim(self) -> int: ...
    @property
    def samples(self) -> int: ...

class MinimizeResult:
    """What minimize found, with its history."""

    x: Array
    fun: float
    means: Array
    costs: Array
    lambdas: Array
    evaluations: int

def minimize(
    f: Callable[[Array], float],
    x0: ArrayLike,
    updates: int = 100,
    sigma: Optional[float] = None,
    blocks: Optional[Sequence[int]] = None,
    samples: int = 20,
    covariance: str = "full",
    weighting: str = "pibb",
    h: float = 10.0,
    elites: Optional[int] = None,
    floor: float = 0.05,
    relative_floor: Optional[float] = None,
    ceiling: Optional[float] = None,
    seed: int = 1,
) -> MinimizeResult:
    """Minimises f from x0 with PI^BB."""

class SessionResult:
    """What a session recorded (U updates, D joints, K samples)."""

    lambdas: Array
    relative: Array
    costs: Array
    reach_costs: Array
    comfort_costs: Array
    acceleration_costs: Array
    sample_costs: Array
    final_angles: Array
    tip: Array
    final_error: float
    final_cost: float
    non_finite: int
    updates: int
    target: Tuple[float, float]
    rerun: Optional[str]
    def movement(self, u: int) -> Dict[str, Array]:
        """Update u's mean movement: time (T,), angles (T, D), tip (T, 2)."""
    def lambda_of(self, joint: int) -> Array: ...

class Session:
    """One learning session."""

    def __init__(
        self,
        morphology: Morphology,
        target: Optional[Tuple[float, float]] = None,
        preset: str = "paper",
        mode: str = "kinematic",
        seed: int = 1,
        target_frame: Optional[str] = None,
        **options: Any,
    ) -> None: ...
    @property
    def seed(self) -> int: ...
    def run(
        self,
        callback: Optional[Callable[[Dict[str, Any]], Optional[bool]]] = None,
        rerun: Optional[str] = None,
        rerun_timeout: float = 5.0,
    ) -> SessionResult:
        """Runs every update; rerun="spawn"|"connect"|"save=FILE.rrd" streams it."""

Path = Union[str, "PathLike[str]"]

def reproduce(
    out: Optional[Path] = None,
    seed: int = 1,
    seeds: Optional[Sequence[int]] = None,
    targets: int = 20,
    sessions: int = 10,
    threads: int = 0,
    shard: Optional[str] = None,
    resume: bool = False,
    force: bool = False,
    arms: Optional[Sequence[Morphology]] = None,
    urdf: Optional[Sequence[Path]] = None,
    joints: Optional[Sequence[str]] = None,
    lock: Optional[Dict[str, float]] = None,
    tip: Optional[str] = None,
    timings: bool = True,
    rerun: Optional[str] = None,
    rerun_session: Tuple[int, int] = (1, 1),
    rerun_timeout: float = 5.0,
    **options: Any,
) -> Dict[str, Any]:
    """The optimisation study (E1), pdff reproduce's plan; see its docstring."""

def paper(
    out: Optional[Path] = None,
    seed: int = 1,
    seeds: Optional[Sequence[int]] = None,
    targets: int = 20,
    sessions: int = 10,
    threads: int = 0,
    shard: Optional[str] = None,
    resume: bool = False,
    force: bool = False,
    arms: Optional[Sequence[Morphology]] = None,
    urdf: Optional[Sequence[Path]] = None,
    joints: Optional[Sequence[str]] = None,
    lock: Optional[Dict[str, float]] = None,
    tip: Optional[str] = None,
    timings: bool = True,
    draws: int = 100,
    dtw_band: Optional[int] = None,
    ablation: bool = True,
    sweep: bool = True,
    map: bool = True,
    rerun: Optional[str] = None,
    rerun_session: Tuple[int, int] = (1, 1),
    rerun_timeout: float = 5.0,
    **options: Any,
) -> Dict[str, Any]:
    """Everything pdff paper runs; see its docstring."""

def ablate(
    out: Optional[Path] = None,
    urdf: Optional[Sequence[Path]] = None,
    targets: int = 20,
    sessions: int = 10,
    seed: int = 1,
    shown: int = 10,
    threads: int = 0,
    shard: Optional[str] = None,
    resume: bool = False,
    force: bool = False,
    **options: Any,
) -> Dict[str, Any]:
    """The factorial ablation, pdff ablate's plan."""

def sweep(
    out: Optional[Path] = None,
    ratios: Tuple[float, float, int] = (0.5, 2.0, 9),
    marks: Optional[Sequence[Path]] = None,
    targets: int = 20,
    sessions: int = 10,
    seed: int = 1,
    threads: int = 0,
    shard: Optional[str] = None,
    resume: bool = False,
    force: bool = False,
    **options: Any,
) -> Dict[str, Any]:
    """The morphology sweep, pdff sweep's plan."""

def map(
    out: Optional[Path] = None,
    ratios: Tuple[float, float, int] = (0.5, 2.0, 9),
    joints: Tuple[int, int] = (3, 10),
    targets: int = 20,
    sessions: int = 10,
    margin: float = 1.5,
    hold: int = 5,
    seed: int = 1,
    threads: int = 0,
    shard: Optional[str] = None,
    resume: bool = False,
    force: bool = False,
    **options: Any,
) -> Dict[str, Any]:
    """The morphology map, pdff map's plan."""

def mechanism(
    out: Optional[Path] = None,
    urdf: Optional[Sequence[Path]] = None,
    targets: int = 20,
    sessions: int = 10,
    seed: int = 1,
    threads: int = 0,
    shard: Optional[str] = None,
    resume: bool = False,
    force: bool = False,
    **options: Any,
) -> Dict[str, Any]:
    """Why PDFF emerges: the covariance update's centre x learning rate, pdff mechanism's plan."""

def robots(
    out: Optional[Path] = None,
    urdf: Optional[Sequence[Path]] = None,
    targets: int = 20,
    sessions: int = 5,
    seed: int = 1,
    gravity_compensation: bool = False,
    threads: int = 0,
    shard: Optional[str] = None,
    resume: bool = False,
    force: bool = False,
    **options: Any,
) -> Dict[str, Any]:
    """Each example robot and the paper's arms, kinematic and dynamic under gravity, pdff robots' plan."""
