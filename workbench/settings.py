"""User preferences of the workbench (Preferences > Clearance), with defaults.

Stored in FreeCAD's parameter group BaseApp/Preferences/Mod/Clearance; read
by the Clearance objects, the analysis and the preferences page alike."""

PARAM_PATH = "User parameter:BaseApp/Preferences/Mod/Clearance"

# Colours (RGB, 0-1) of the colour classes (verdict.color_class: a status, or
# under_minimum): what the view provider and the analysis paint. The keys name the
# preferences (Color_<key>), which users have saved: they stay words.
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
    """RGB of a colour class (verdict.color_class: "interference", "contact", "under_minimum", "clear", ...)."""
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
