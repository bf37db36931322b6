"""Clearance: certified minimum distance and clearance between trimmed NURBS
faces and solids, for FreeCAD.

    import clearance
    clearance.describe(shape)      # per-face NURBS summary of a shape or file
    clearance.devices()            # compute devices found
    body = clearance.prepare(shape)  # grids, bounds, hierarchy on a device; body.summary
    r = clearance.distance(a, b)   # certified [r.lower, r.upper], witnesses, status

Works in FreeCAD's GUI console, in freecadcmd scripts, and in /usr/bin/python3
(after sys.path.append('/usr/lib/freecad/lib') when passing Part shapes).
"""

from .api import DeviceError, InputError, Result, describe, devices, distance, prepare, version

__version__ = version()
__all__ = ["DeviceError", "InputError", "Result", "describe", "devices", "distance", "prepare", "version",
           "__version__"]
