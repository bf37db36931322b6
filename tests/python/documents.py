"""Documents built as a FreeCAD user builds them, shared by the suites, and the
model of ../shared they read (tests that need it skip without it)."""

import os

import FreeCAD

# AS1, an assembly of 18 solids as gmsh's STEP writes them (../shared/models).
AS1 = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "shared", "models", "gmsh",
                   "as1-tu-203.stp")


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


class HingeAssembly:
    """FreeCAD 1.0's Assembly workbench, as a user builds it: an Assembly (placed off
    the origin, which carries down) holding a grounded 20 x 20 x 10 base, a grounded
    post and a 40 x 4 x 4 lever on a revolute joint whose axis stands at the base's
    top corner, the lever 2 mm above the base (the joint's first connector lifted); the
    post stands 42 from the axis, the lever reaching 40.2: closest at one angle.
    Built with JointObject and solved by the assembly's own solver."""

    def __init__(self, doc):
        import JointObject
        V = FreeCAD.Vector
        self.doc, self.joints = doc, JointObject
        self.asm = doc.addObject("Assembly::AssemblyObject", "Assembly")
        self.asm.Placement.Base = V(5, -3, 1)
        self.group = self.asm.newObject("Assembly::JointGroup", "Joints")
        self.base = self.box("Base", (20, 20, 10), V(0, 0, 0))
        self.post = self.box("Post", (4, 4, 30), V(62, 18, 0))  # just beyond the lever's reach
        self.lever = self.box("Lever", (40, 4, 4), V(0, 0, 40))
        doc.recompute()
        for name, part in (("GroundedBase", self.base), ("GroundedPost", self.post)):
            JointObject.GroundedJoint(self.group.newObject("App::FeaturePython", name), part)
        self.hinge = self.joint("Revolute", "Hinge", (self.base, "Face6", (20, 20, 10)),
                                (self.lever, "Face5", (0, 0, 0)), lift=2)
        doc.recompute()

    def box(self, name, size, at):
        b = self.asm.newObject("Part::Box", name)
        b.Length, b.Width, b.Height = size
        b.Placement.Base = at
        return b

    def joint(self, kind, name, ref1, ref2, lift=0.0):
        """A joint of `kind` between two connectors (part, face, corner: the corner in the
        part's own coordinates, as a user picks a face and one of its vertices), its
        first connector lifted by `lift` along its Z axis; solved."""
        j = self.group.newObject("App::FeaturePython", name)
        self.joints.Joint(j, self.joints.JointTypes.index(kind))
        j.Offset1 = FreeCAD.Placement(FreeCAD.Vector(0, 0, lift), FreeCAD.Rotation())
        j.Proxy.setJointConnectors(j, [[self.asm, self.connector(*ref1)], [self.asm, self.connector(*ref2)]])
        return j

    @staticmethod
    def connector(part, face, corner):
        """[part.face, part.vertex] with the vertex at `corner` (part coordinates): vertex
        numbers differ between FreeCAD versions, positions do not."""
        at = part.Placement.multVec(FreeCAD.Vector(*corner))
        k = min(range(len(part.Shape.Vertexes)), key=lambda i: (part.Shape.Vertexes[i].Point - at).Length)
        return [f"{part.Name}.{face}", f"{part.Name}.Vertex{k + 1}"]
