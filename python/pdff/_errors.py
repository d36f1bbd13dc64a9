"""The exceptions pdff raises, with the Rust library's messages.

Every one is a ``PdffError``; each is also the built-in exception it is a
kind of, so ``except ValueError`` catches a bad parameter and ``except
OSError`` a study folder that cannot be used.
"""


class PdffError(Exception):
    """Any error of pdff."""


class UrdfError(PdffError, ValueError):
    """A URDF file that is not a usable arm, or cannot be read: the message
    names the joint, link or element, and what to change."""


class ParameterError(PdffError, ValueError):
    """A parameter out of its range: the message names it and its range."""


class OptimizerError(PdffError, ValueError):
    """The optimizer refused an update, e.g. every cost given to ``tell`` is
    NaN or infinite."""


class SimulationError(PdffError, ValueError):
    """The arm cannot be simulated in dynamic mode (missing inertial data,
    an obstacle that is no shape, ...)."""


class StudyError(PdffError, OSError):
    """A study folder or an output file that cannot be read or written, or
    that holds another study."""


class RerunUnavailable(PdffError, RuntimeError):
    """Live viewing was asked of a build without the rerun viewer."""
