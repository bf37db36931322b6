"""Document observers: Clearance objects and sweeps follow placements set outside a
recompute (follow.py, headless too), and live updates while parts move (live.py, GUI only)."""

_installed = {}


def install_once(kind):
    """One observer of class `kind` per session, registered with FreeCAD; returns it."""
    if kind not in _installed:
        import FreeCAD
        _installed[kind] = kind()
        FreeCAD.addDocumentObserver(_installed[kind])
    return _installed[kind]
