"""Documents built as a FreeCAD user builds them, shared by the suites."""

import FreeCAD


def link_array(doc, name, source, offsets):
    """A link array of `source`, one element at each offset (a FreeCAD.Vector), its
    placements in PlacementList (ShowElement off: with elements shown FreeCAD
    syncs PlacementList back from them, and setting ShowElement again, even to
    the value it has, resets it). Recomputed; returns the array."""
    arr = doc.addObject("App::Link", name)
    arr.LinkedObject = source
    arr.ElementCount = len(offsets)
    arr.ShowElement = False
    doc.recompute()
    arr.PlacementList = [FreeCAD.Placement(v, FreeCAD.Rotation()) for v in offsets]
    doc.recompute()
    return arr
