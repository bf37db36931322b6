"""The result of a distance query: a certified interval and its witnesses."""


def _vector(t):
    try:
        import FreeCAD
        return FreeCAD.Vector(*t)
    except ImportError:  # plain python3 without FreeCAD on sys.path
        return tuple(t)


def _element(d, k):
    """The most specific element holding a witness: VertexN, else EdgeN, else FaceN (None for a point)."""
    for kind in ("vertex", "edge", "face"):
        if d.get(kind + k):
            return f"{kind.capitalize()}{d[kind + k]}"
    return None


class Result:
    """lower <= true minimum distance <= upper; `distance` is `upper`, the
    distance between the witnesses `point1` and `point2` (global coordinates),
    which lie on `element1` / `element2` ("FaceN"; "EdgeN" when the witness is a point of
    that edge; "VertexN" when it is that vertex; None for a query point): `uv1` / `uv2` are the parameters on
    the original face `face1` / `face2` (Face.valueAt(u, v)), `t1` / `t2` the
    edge parameter (Edge.valueAt(t)) for an edge.

    `status`: "clear", "contact", "interference", "containment", or
    "undetermined" when the query stopped early (time limit, pair cap) with
    lower <= tolerance < upper: no contact shown, no gap proven.
    `tolerance_reached`, `stop_reason`: whether upper - lower met the tolerance.
    `theorem1_bound`, `theorem2_bound`: the paper's distance bound K and closest
    point radius sqrt(4 K d + K^2) at the prepared resolution.
    `stats`: time per stage, pairs per hierarchy level, candidate face pairs, device.
    `warnings`: what the result cannot vouch for (faces that could not be
    converted and were left out, faces approximated because they have no exact
    NURBS form, an input failing OCCT's validity check).
    `witness_offsets`: how far each witness of the NURBS model lay from its face
    of the original shape before it was moved onto it (an approximated face's
    allowance, or a trim polyline's deviation from a curved trim).
    """

    def __init__(self, d, swap=False):
        if swap:  # the query ran as (b, a)
            d = dict(d)
            for x, y in (("point1", "point2"), ("face1", "face2"), ("uv1", "uv2"), ("edge1", "edge2"), ("t1", "t2"),
                         ("vertex1", "vertex2")):
                d[x], d[y] = d[y], d[x]
        self.lower = d["lower"]
        self.upper = d["upper"]
        self.distance = d["upper"]
        self.tolerance = d["tolerance"]
        self.point1 = _vector(d["point1"])
        self.point2 = _vector(d["point2"])
        self.element1 = _element(d, "1")
        self.element2 = _element(d, "2")
        self.face1 = f"Face{d['face1']}" if d["face1"] else None   # the face the witness lies on
        self.face2 = f"Face{d['face2']}" if d["face2"] else None
        self.uv1 = tuple(d["uv1"]) if d["face1"] else None         # as face1's valueAt(u, v) takes them
        self.uv2 = tuple(d["uv2"]) if d["face2"] else None
        self.t1 = d["t1"] if d["edge1"] else None                  # as element1's valueAt(t) takes it, on an edge
        self.t2 = d["t2"] if d["edge2"] else None
        self.status = d["status"]
        self.overlap_volume = d["overlap_volume"]
        self.tolerance_reached = d["tolerance_reached"]
        self.stop_reason = d["stop_reason"]
        # With a minimum clearance asked for (a decision): "pass" (lower reached it),
        # "fail" (upper fell below it), or None (the interval holds it, or none was asked).
        self.decision = d.get("decision")
        self.theorem1_bound = d["theorem1_bound"]
        self.theorem2_bound = d["theorem2_bound"]
        self.stats = d["stats"]
        self.warnings = list(d.get("warnings", []))  # faces left out, approximated faces, an invalid input shape
        # How far each witness of the model lay from its element of the shape before it was
        # moved onto it: an approximated face's allowance, a trim polyline's deviation.
        offsets = tuple(d.get("witness_offsets", (0.0, 0.0)))
        self.witness_offsets = offsets[::-1] if swap else offsets

    def as_dict(self):
        """Plain data (for JSON)."""
        return {"distance": self.distance, "lower": self.lower, "upper": self.upper, "tolerance": self.tolerance,
                "tolerance_reached": self.tolerance_reached, "stop_reason": self.stop_reason, "status": self.status,
                "decision": self.decision,
                "point1": list(self.point1), "point2": list(self.point2),
                "element1": self.element1, "element2": self.element2, "face1": self.face1, "face2": self.face2,
                "t1": self.t1, "t2": self.t2,
                "uv1": list(self.uv1) if self.uv1 else None, "uv2": list(self.uv2) if self.uv2 else None,
                "overlap_volume": self.overlap_volume,
                "theorem1_bound": self.theorem1_bound, "theorem2_bound": self.theorem2_bound, "stats": self.stats,
                "witness_offsets": list(self.witness_offsets), "warnings": self.warnings}

    def __repr__(self):
        reach = "" if self.tolerance_reached else f", {self.stop_reason}"
        if self.warnings:
            reach += f", {len(self.warnings)} warning{'s' if len(self.warnings) > 1 else ''}"
        return (f"<clearance.Result {self.status}: {self.distance:.9g} in [{self.lower:.9g}, {self.upper:.9g}]"
                f"{reach}; {self.element1} - {self.element2}>")
