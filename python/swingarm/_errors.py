"""The exceptions of swingarm: one class per kind of error, each carrying the message the
command line prints for it."""


class Error(Exception):
    """Base of every error swingarm raises."""


class DescriptionError(Error):
    """A description that does not load: each line ``FILE:LINE:COLUMN: error: …``."""


class DeriveError(Error):
    """An arm the compiler cannot derive closed forms for."""


class ArgumentError(Error, ValueError):
    """An argument that does not fit the arm or the other arguments (a joint that does
    not exist, a wrong count of values, a value out of bounds, an array of the wrong
    shape or dtype)."""


class FileError(Error, OSError):
    """A file that may not or cannot be read."""


class RangesError(Error):
    """The range finder refused the arm."""


class TableError(Error):
    """A table that cannot be built or read, or a value it has no configuration for."""


class PlanError(Error):
    """The switching planner could not carry the plan out."""


class TraceError(Error):
    """The tracer could not be set up, or could not follow the line."""


class DynamicsError(Error):
    """The dynamics (settling figures, release, simulation) could not be computed."""


class WorkspaceError(Error):
    """The workspaces could not be computed."""


class InertialError(Error):
    """An analysis over inertial parameters (a sweep, a design query, an identification)
    refused its input or could not answer."""


class DataError(Error, ValueError):
    """A data file (measured poses) with a problem: ``FILE:LINE:COLUMN: …``."""


class ScenarioError(Error):
    """A bundled scenario failed."""


class InternalError(Error):
    """What swingarm assumed did not hold: please report it."""


class DescriptionWarning(UserWarning):
    """A warning about a description (a float near a quarter turn, say), or what
    snapping changed."""


__all__ = [
    "Error",
    "DescriptionError",
    "DeriveError",
    "ArgumentError",
    "FileError",
    "RangesError",
    "TableError",
    "PlanError",
    "TraceError",
    "DynamicsError",
    "WorkspaceError",
    "InertialError",
    "DataError",
    "ScenarioError",
    "InternalError",
    "DescriptionWarning",
]
