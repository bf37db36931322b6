"""Writes the demo assembly the main job checks: a plate with a pin in a hole
(0.5 clearance), a block resting on the plate (contact), a rod through the
block (interference) and a cap above (clear). Usage: make_demo_assembly.py OUT.FCStd
The GUI and headless tests build the same parts with build(doc)."""

import os
import sys

sys.path.append("/usr/lib/freecad/lib")
import FreeCAD  # noqa: E402  (before Part)
import Part  # noqa: E402

V = FreeCAD.Vector


def build(doc):
    """Adds the demo's parts to doc, recomputed; returns them: plate, pin, block, rod, cap."""
    plate = doc.addObject("Part::Feature", "Plate")
    plate.Shape = Part.makeBox(60, 40, 5).cut(Part.makeCylinder(5, 20, V(15, 20, -5)))
    pin = doc.addObject("Part::Cylinder", "Pin")
    pin.Radius, pin.Height = 4.5, 15
    pin.Placement.Base = V(15, 20, -5)
    block = doc.addObject("Part::Box", "Block")
    block.Placement.Base = V(35, 5, 5)
    rod = doc.addObject("Part::Cylinder", "Rod")
    rod.Radius, rod.Height = 1.5, 20
    rod.Placement = FreeCAD.Placement(V(30, 10, 10), FreeCAD.Rotation(V(0, 1, 0), 90))
    cap = doc.addObject("Part::Sphere", "Cap")
    cap.Radius = 3
    cap.Placement.Base = V(50, 30, 12)
    doc.recompute()
    return plate, pin, block, rod, cap


def main(out):
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    doc = FreeCAD.newDocument("ClearanceDemo")
    build(doc)
    doc.saveAs(out)
    print(f"wrote {out}: {', '.join(o.Label for o in doc.Objects)}")


if __name__ == "__main__":
    main(sys.argv[1])
