"""The closest points drawn over the parts: a segment between them, a marker on each,
and a label of what they mean, in one colour. An annotation (drawn after the scene,
over it): closest points often sit in a hole or behind a part, and the label must
stay readable. The Clearance object and the sweep both draw theirs with it."""

from pivy import coin


class Witnesses:
    def __init__(self, parent):
        """Adds its nodes to parent (a separator whose colour node it follows)."""
        over = coin.SoAnnotation()
        parent.addChild(over)
        light = coin.SoLightModel()  # flat colour
        light.model = coin.SoLightModel.BASE_COLOR
        over.addChild(light)
        style = coin.SoDrawStyle()
        style.lineWidth = 3
        style.pointSize = 9
        over.addChild(style)
        self.coords = coin.SoCoordinate3()
        over.addChild(self.coords)
        self.line = coin.SoLineSet()
        over.addChild(self.line)
        markers = coin.SoMarkerSet()
        markers.markerIndex = coin.SoMarkerSet.CIRCLE_FILLED_9_9
        over.addChild(markers)
        # The label: text on a filled, framed background in the status colour (FreeCAD's
        # SoFrameLabel), readable over any part's colour; left out of the view's bounding
        # box (a screen-space label would otherwise shrink Fit all).
        label = coin.SoType.fromName("SoSkipBoundingGroup").createInstance()
        label.getField("mode").setValue(1)  # EXCLUDE_BBOX
        self.label_at = coin.SoTranslation()
        self.text = coin.SoType.fromName("SoFrameLabel").createInstance()
        self.text.getField("size").setValue(14)
        self.text.getField("frame").setValue(True)
        label.addChild(self.label_at)
        label.addChild(self.text)
        over.addChild(label)

    def show(self, p, q, lines, rgb):
        """The segment p-q (FreeCAD.Vectors) with the label's lines at its middle."""
        self.coords.point.setValues(0, 2, [[p.x, p.y, p.z], [q.x, q.y, q.z]])
        self.line.numVertices.setValue(2)
        mid = (p + q) * 0.5
        self.label_at.translation.setValue(mid.x, mid.y, mid.z)
        self.set_label(lines, rgb)

    def hide_segment(self, lines, rgb):
        """No segment (nothing measured): the label alone."""
        self.coords.point.setNum(0)
        self.line.numVertices.setValue(0)
        self.set_label(lines, rgb)

    def set_label(self, lines, rgb):
        """The label's lines on the colour, in black or white, whichever reads."""
        luminance = 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2]
        self.text.getField("string").setValues(0, len(lines), lines)
        self.text.getField("string").setNum(len(lines))
        self.text.getField("backgroundColor").setValue(*rgb)
        self.text.getField("textColor").setValue(*((0.0, 0.0, 0.0) if luminance > 0.45 else (1.0, 1.0, 1.0)))
