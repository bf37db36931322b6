"""How a Clearance sweep looks: in the tree its icon; in the 3D view the closest
points at the minimum (where the moving part is at that parameter, not where it
stands) joined by a segment, with a label of the minimum and where it is, in the
colour of the sweep's status. Double-click opens its panel (the profile plotted)."""

import FreeCAD
import FreeCADGui
from pivy import coin

from .. import resources, settings
from ..objects.base import Stateless
from ..verdict import color_class
from .clearance import set_label


def label_of(fp):
    """The sweep's result in words: 'min 2.97 at 23.46 deg', 'first below 0.5 at 17.1 deg', ..."""
    if fp.Status in ("", "error"):
        return [fp.Status or "not swept", fp.StopReason][: 2 if fp.Status == "error" else 1]
    unit = "mm" if fp.MotionKind == "Translation" else "deg"
    fails = "" if fp.Passes else "  (fails)"
    lines = [f"{fp.Status}: min {fp.Upper.Value:.4g} at {fp.At:.4g} {unit}{fails}"]
    if len(fp.FirstBelow) == 2:
        lines.append(f"below {fp.MinimumClearance.Value:g} from {fp.FirstBelow[0]:.5g} {unit}")
    return lines


class ViewProviderSweep(Stateless):
    def __init__(self, vobj):
        vobj.Proxy = self

    def attach(self, vobj):
        self.Object = vobj.Object
        self.root = coin.SoSeparator()
        self.color = coin.SoBaseColor()
        self.root.addChild(self.color)
        over = coin.SoAnnotation()
        self.root.addChild(over)
        light = coin.SoLightModel()
        light.model = coin.SoLightModel.BASE_COLOR
        over.addChild(light)
        style = coin.SoDrawStyle()
        style.lineWidth, style.pointSize = 3, 9
        over.addChild(style)
        self.coords = coin.SoCoordinate3()
        over.addChild(self.coords)
        self.line = coin.SoLineSet()
        over.addChild(self.line)
        markers = coin.SoMarkerSet()
        markers.markerIndex = coin.SoMarkerSet.CIRCLE_FILLED_9_9
        over.addChild(markers)
        label = coin.SoType.fromName("SoSkipBoundingGroup").createInstance()
        label.getField("mode").setValue(1)  # EXCLUDE_BBOX
        self.label_at = coin.SoTranslation()
        self.text = coin.SoType.fromName("SoFrameLabel").createInstance()
        self.text.getField("size").setValue(14)
        self.text.getField("frame").setValue(True)
        label.addChild(self.label_at)
        label.addChild(self.text)
        over.addChild(label)
        vobj.addDisplayMode(self.root, "Sweep")
        self.redraw(vobj.Object)

    def getDisplayModes(self, vobj):
        return ["Sweep"]

    def getDefaultDisplayMode(self):
        return "Sweep"

    def setDisplayMode(self, mode):
        return mode

    def getIcon(self):
        return resources.icon("Clearance_Sweep")

    def updateData(self, fp, prop):
        if prop in ("Status", "Passes", "FirstBelow", "Upper"):  # FreeCAD signals changed values only
            self.redraw(fp)

    def doubleClicked(self, vobj):
        FreeCADGui.ActiveDocument.setEdit(vobj.Object, 0)
        return True

    def setEdit(self, vobj, mode=0):
        if mode != 0:
            return None
        from ..taskpanels.sweep import SweepPanel
        FreeCADGui.Control.showDialog(SweepPanel(vobj.Object))
        return True

    def unsetEdit(self, vobj, mode=0):
        if mode != 0:
            return None
        FreeCADGui.Control.closeDialog()
        return True

    def redraw(self, fp):
        if not hasattr(self, "coords"):
            return
        status = fp.Status if fp.Status in ("clear", "contact", "interference", "undetermined") else "undetermined"
        rgb = settings.color(color_class(status, fp.Passes))
        self.color.rgb.setValue(*rgb)
        if fp.Status in ("", "error"):
            self.coords.point.setNum(0)
            self.line.numVertices.setValue(0)
        else:
            p, q = fp.Point1, fp.Point2
            self.coords.point.setValues(0, 2, [[p.x, p.y, p.z], [q.x, q.y, q.z]])
            self.line.numVertices.setValue(2)
            m = (p + q) * 0.5
            self.label_at.translation.setValue(m.x, m.y, m.z)
        lines = label_of(fp)
        set_label(self.text, lines, rgb)
        FreeCAD.Console.PrintLog(f"Clearance: {fp.Label}: {' / '.join(lines)}\n")
