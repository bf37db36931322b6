"""How a Clearance object looks in the 3D view: a segment between the two
closest points, a marker on each, a label with the distance and its certified
interval, and the faces that carry the closest points highlighted, all in the
colour of the pair's status (preferences: interference red, contact yellow,
under the minimum orange, undetermined violet, clear green)."""

import FreeCAD
from FreeCAD import Qt
from pivy import coin

from .. import settings
from ..document import placed
from ..enums import Status
from ..result import depth_text, distance_text
from ..verdict import color_class
from ..taskpanels.edit_clearance import EditPanel
from .annotation import Witnesses
from .base import PanelViewProvider


def _element(link, element):
    """The face or edge of `link`'s object that carries a witness, in global
    coordinates (placed through the object's containers and links); None if gone."""
    obj = link[0] if link else None
    if obj is None or not element or not element.split(".")[-1].startswith(("Face", "Edge")):
        return None
    try:
        return placed(obj, [element])
    except Exception:  # noqa: BLE001 - a stale element name after a change: nothing to highlight
        return None


class ViewProviderClearance(PanelViewProvider):
    mode, icon_name = "Clearance", "Clearance_Object"

    def __init__(self, vobj):
        vobj.Proxy = self  # FreeCAD calls attach() from here

    def panel(self, fp):
        return EditPanel(fp)

    def attach(self, vobj):
        self.Object = vobj.Object
        self.root = coin.SoSeparator()
        self.pick = coin.SoPickStyle()
        self.pick.style = coin.SoPickStyle.UNPICKABLE
        self.root.addChild(self.pick)
        self.color = coin.SoBaseColor()
        self.root.addChild(self.color)
        # Faces first, pulled towards the viewer so that they show over the part's own faces.
        self.faces = coin.SoSeparator()
        self.root.addChild(self.faces)
        self.witnesses = Witnesses(self.root)
        self.text = self.witnesses.text  # the label, for scripts and tests
        vobj.addDisplayMode(self.root, "Clearance")
        self.redraw(vobj.Object)

    def updateData(self, fp, prop):
        # An update writes Distance last (ClearancePair.apply), a failure only Status:
        # one redraw (and one tessellation of the witness faces) per update.
        if prop in ("Distance", "MinimumClearance") or (prop == "Status" and fp.Status == Status.error):
            self.redraw(fp)

    def onChanged(self, vobj, prop):
        pass

    def claimChildren(self):
        return []

    def setupContextMenu(self, vobj, menu):
        action = menu.addAction(Qt.translate("Clearance", "Edit clearance"))
        action.triggered.connect(lambda: self.doubleClicked(vobj))

    def redraw(self, fp):
        if not hasattr(self, "root") or "Status" not in fp.PropertiesList:
            return
        status = Status(fp.Status or Status.error)
        # The object's own verdict (Passes: the rule with the tolerance it used).
        rgb = settings.color(color_class(status, getattr(fp, "Passes", True)))
        self.color.rgb.setValue(*rgb)
        p1, p2 = fp.Point1, fp.Point2
        self.faces.removeAllChildren()
        if status == Status.error:
            self.witnesses.hide_segment(["Clearance: error", fp.StopReason[:80]], rgb)
            return
        shown = distance_text(status, fp.Distance.Value, fp.Lower.Value, fp.ToleranceReached)
        deep = getattr(fp, "DepthUpper", None)
        if status == Status.interference and deep is not None and deep.Value > 0:
            head = f"{status}, {depth_text((fp.DepthLower.Value, deep.Value))}" + ("" if fp.Passes else "  (fails)")
        else:
            head = f"{shown} mm  {status}" + ("" if fp.Passes else "  (fails)")
        interval = f"[{fp.Lower.Value:.6g}, {fp.Upper.Value:.6g}]"
        self.witnesses.show(p1, p2, [head, interval], rgb)
        self._highlight(fp, rgb)

    def _highlight(self, fp, rgb):
        found = [e for e in (_element(fp.Object1, fp.Element1), _element(fp.Object2, fp.Element2)) if e is not None]
        faces = [e for e in found if e.ShapeType == "Face"]
        for edge in (e for e in found if e.ShapeType == "Edge"):  # an edge witness: the edge, drawn thick
            try:
                points = edge.discretize(64)
            except Exception:  # noqa: BLE001 - a degenerated edge (a sphere's pole) OCCT cannot sample: not drawn
                continue
            if len(points) < 2:
                continue
            sep = coin.SoSeparator()
            style = coin.SoDrawStyle()
            style.lineWidth = 6
            coords = coin.SoCoordinate3()
            coords.point.setValues(0, len(points), [[p.x, p.y, p.z] for p in points])
            line = coin.SoLineSet()
            line.numVertices.setValue(len(points))
            flat = coin.SoLightModel()
            flat.model = coin.SoLightModel.BASE_COLOR
            for node in (flat, style, coords, line):
                sep.addChild(node)
            self.faces.addChild(sep)
        if not faces:
            return
        material = coin.SoMaterial()
        material.diffuseColor.setValue(*rgb)
        material.transparency.setValue(0.45)
        offset = coin.SoPolygonOffset()
        offset.factor = -2.0
        offset.units = -2.0
        self.faces.addChild(material)
        self.faces.addChild(offset)
        for face in faces:
            try:
                size = max(face.BoundBox.DiagonalLength, 1e-9)
                points, triangles = face.tessellate(size * 0.01)
            except Exception:  # noqa: BLE001 - a face OCCT cannot mesh: no highlight for it
                continue
            coords = coin.SoCoordinate3()
            coords.point.setValues(0, len(points), [[p.x, p.y, p.z] for p in points])
            mesh = coin.SoIndexedFaceSet()
            index = []
            for t in triangles:
                index.extend([t[0], t[1], t[2], -1])
            mesh.coordIndex.setValues(0, len(index), index)
            sep = coin.SoSeparator()
            sep.addChild(coords)
            sep.addChild(mesh)
            self.faces.addChild(sep)
        FreeCAD.Console.PrintLog(f"Clearance: highlighted {len(faces)} faces of {fp.Label}\n")
