"""Whether a pair meets its minimum clearance, and the colour class it is shown
in. The rule is the core's, written once in C++ (clearance/verdict.h:
meets_minimum, at_limit) and taken here by every caller: the Clearance object,
the analysis's rows, the CLI and the reports."""

import math

from .core import _core
from .enums import Status

# The colour class of a clear pair below its minimum clearance (Preferences >
# Clearance, "Color_under_minimum"): a verdict shown, not a status of the pair.
UNDER_MINIMUM = "under_minimum"


def passes(status, lower, minimum_clearance, upper=None, tolerance=0.0, fastener=False):
    """Whether a pair meets the minimum clearance (clearance/verdict.h,
    meets_minimum): never for interference, containment or an error; a
    fastener's pair whenever it does not interfere; otherwise when its certified
    lower bound reaches the minimum to within the tolerance and its upper bound
    does not fall below it. `upper` None: not known."""
    status = Status(status)
    if status == Status.error:
        return False
    return _core.meets_minimum(_core.Status.__members__[status.name], lower, -math.inf if upper is None else upper,
                               minimum_clearance, tolerance, fastener)


def at_limit(lower, upper, minimum_clearance, tolerance):
    """A fit at its specification (clearance/verdict.h): the interval met the
    tolerance and holds the minimum clearance; such a pair passes."""
    if upper is None or lower is None:
        return False
    return _core.at_limit(lower, upper, minimum_clearance, tolerance)


def color_class(status, meets):
    """The colour a result is painted in (settings.color): its status, or
    UNDER_MINIMUM for a clear pair that does not meet its minimum."""
    status = Status(status)
    return UNDER_MINIMUM if status == Status.clear and not meets else str(status)
