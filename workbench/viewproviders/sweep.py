"""How a Clearance sweep looks: in the tree its icon; in the 3D view the closest
points at the minimum (where the moving part is at that parameter, not where it
stands) joined by a segment, with a label of the minimum and where it is, in the
colour of the sweep's status. Double-click opens its panel (the profile plotted)."""

from pivy import coin

from .. import settings
from ..verdict import color_class
from .annotation import Witnesses
from .base import PanelViewProvider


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


class ViewProviderSweep(PanelViewProvider):
    mode, icon_name = "Sweep", "Clearance_Sweep"

    def __init__(self, vobj):
        vobj.Proxy = self

    def panel(self, fp):
        from ..taskpanels.sweep import SweepPanel
        return SweepPanel(fp)

    def attach(self, vobj):
        self.Object = vobj.Object
        self.root = coin.SoSeparator()
        self.color = coin.SoBaseColor()
        self.root.addChild(self.color)
        self.witnesses = Witnesses(self.root)
        vobj.addDisplayMode(self.root, "Sweep")
        self.redraw(vobj.Object)

    def updateData(self, fp, prop):
        if prop in ("Status", "Passes", "FirstBelow", "Upper"):  # FreeCAD signals changed values only
            self.redraw(fp)

    def redraw(self, fp):
        if not hasattr(self, "witnesses"):
            return
        status = fp.Status if fp.Status in ("clear", "contact", "interference", "undetermined") else "undetermined"
        rgb = settings.color(color_class(status, fp.Passes))
        self.color.rgb.setValue(*rgb)
        if fp.Status in ("", "error"):
            self.witnesses.hide_segment(label_of(fp), rgb)
        else:
            self.witnesses.show(fp.Point1, fp.Point2, label_of(fp), rgb)
