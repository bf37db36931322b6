"""User preferences of the workbench (Preferences > Clearance), with defaults.

Stored in FreeCAD's parameter group BaseApp/Preferences/Mod/Clearance; read
by the Clearance objects, the analysis and the preferences page alike."""

PARAM_PATH = "User parameter:BaseApp/Preferences/Mod/Clearance"

# Status colours (RGB, 0-1): what the view provider and the analysis paint.
DEFAULT_COLORS = {
    "interference": (0.90, 0.10, 0.10),
    "containment": (0.90, 0.10, 0.10),
    "contact": (0.95, 0.80, 0.05),
    "under_minimum": (1.00, 0.50, 0.00),
    "undetermined": (0.60, 0.40, 0.85),
    "clear": (0.10, 0.70, 0.20),
    "error": (0.50, 0.50, 0.50),
}


def _params():
    try:
        import FreeCAD
        return FreeCAD.ParamGet(PARAM_PATH)
    except ImportError:  # plain python3 without FreeCAD: defaults only
        return None


def device():
    """The compute device asked for ("" = default: $CLEARANCE_DEVICE, else PoCL, else CPU)."""
    p = _params()
    return (p.GetString("Device", "") if p else "") or None


def relative_tolerance():
    """Default certified tolerance, relative to the pair's size."""
    p = _params()
    return p.GetFloat("RelativeTolerance", 1e-6) if p else 1e-6


def time_limit():
    """Seconds one query may refine in the GUI before it reports its interval as it stands."""
    p = _params()
    return p.GetFloat("TimeLimit", 2.0) if p else 2.0


def memory_budget_mb():
    """Memory budget of a prepared body, and of one query's candidate pairs, in MiB; 0 = the library's default."""
    p = _params()
    return p.GetInt("MemoryBudgetMB", 0) if p else 0


def _pack(rgb):
    r, g, b = (max(0, min(255, int(round(255 * c)))) for c in rgb)
    return (r << 24) | (g << 16) | (b << 8) | 255


def _unpack(value):
    return ((value >> 24) & 255) / 255.0, ((value >> 16) & 255) / 255.0, ((value >> 8) & 255) / 255.0


def color(kind):
    """RGB of a status colour ("interference", "contact", "under_minimum", "clear", ...)."""
    p = _params()
    default = DEFAULT_COLORS.get(kind, DEFAULT_COLORS["error"])
    if not p:
        return default
    return _unpack(p.GetUnsigned("Color_" + kind, _pack(default)))


def set_color(kind, rgb):
    p = _params()
    if p:
        p.SetUnsigned("Color_" + kind, _pack(rgb))


def save(device=None, relative_tolerance=None, time_limit=None, memory_budget_mb=None):
    """Writes the given settings (None leaves one as it is)."""
    p = _params()
    if not p:
        return
    if device is not None:
        p.SetString("Device", device)
    if relative_tolerance is not None:
        p.SetFloat("RelativeTolerance", float(relative_tolerance))
    if time_limit is not None:
        p.SetFloat("TimeLimit", float(time_limit))
    if memory_budget_mb is not None:
        p.SetInt("MemoryBudgetMB", int(memory_budget_mb))


def at_limit(lower, upper, minimum_clearance, tolerance):
    """A fit at its specification: the certified interval met the tolerance and
    holds the minimum clearance X (lower < X <= upper), so the distance is X to
    within what was asked for. Such a pair passes: failing it would fail it on
    the last micrometre of the tolerance. A pair only decided (its interval
    wider than the tolerance) is never at the limit, whatever its lower bound."""
    if upper is None or lower is None:
        return False
    # The width with a rounding's slack (a decision stops at lower = X - tolerance, computed in floating
    # point); the lower bound without: at the limit is always a pass (passes()).
    return minimum_clearance - tolerance <= lower < minimum_clearance <= upper and upper - lower <= tolerance * (1 + 1e-9)


def verdict(status, lower, minimum_clearance, upper=None, tolerance=0.0, fastener=False):
    """The colour class of a result: its status, or "under_minimum" for a clear
    pair whose certified lower bound is below the minimum acceptable clearance
    (and that is not at the limit, see at_limit, nor a fastener's)."""
    if status == "clear" and not fastener and not passes(status, lower, minimum_clearance, upper, tolerance):
        return "under_minimum"
    return status


def passes(status, lower, minimum_clearance, upper=None, tolerance=0.0, fastener=False):
    """Whether a pair meets the minimum clearance: never for interference or
    containment (nor for an error); a fastener's pair (fastener=True) whenever
    it does not interfere; contact otherwise only a minimum of 0; otherwise
    when the certified lower bound reaches it to within the tolerance and the
    upper bound does not fall below it (a decision at the minimum, or a pair at
    the limit: at_limit)."""
    if status in ("interference", "containment", "error"):
        return False
    if fastener and status in ("clear", "contact"):
        return True
    if lower >= minimum_clearance:
        return True
    return status == "clear" and lower >= minimum_clearance - tolerance and upper is not None and upper >= minimum_clearance
