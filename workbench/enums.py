"""The words of a result as enums, one source for each: the core's own enums
(clearance._core.Status, Decision, StopReason, BackendKind, bound from C++),
each mirrored here as a StrEnum of its words. Inside the workbench results are
compared as enums (`status is Status.contact`); a StrEnum is also its word, so
user scripts that compare with "contact" and the JSON, which prints "contact",
see what they always saw."""

import enum

from .core import _core


def _mirror(name, core_enum, extra=(), skip=()):
    # module=: results travel pickled (the Dask workers), and unpickling finds the class by it.
    words = [(n, str(v)) for n, v in core_enum.__members__.items() if n not in skip]
    return enum.StrEnum(name, words + list(extra), module=__name__)


# A pair's class. `error` is the analysis's own: a pair whose measurement failed
# (a shape that could not be prepared); the core never returns it.
Status = _mirror("Status", _core.Status, [("error", "error")])
# The answer to a minimum clearance: passes ("pass") or fails ("fail"); a result
# without one has decision None.
Decision = _mirror("Decision", _core.Decision, skip=("none",))
# Why a query stopped ("tolerance met", "time limit", ...).
StopReason = _mirror("StopReason", _core.StopReason)
