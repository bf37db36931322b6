"""The result of a distance query: a certified interval and its witnesses."""

from .enums import Decision, Status, StopReason


def _vector(t):
    try:
        import FreeCAD
        return FreeCAD.Vector(*t)
    except ImportError:  # plain python3 without FreeCAD on sys.path
        return tuple(t)


def _element(w):
    """The most specific element holding a witness: VertexN, else EdgeN, else FaceN (None for a point)."""
    for kind, n in (("Vertex", w.vertex_id), ("Edge", w.edge_id), ("Face", w.face_id)):
        if n:
            return f"{kind}{n}"
    return None


def distance_text(status, distance, lower, tolerance_reached, digits=6):
    """The distance as a reader takes it, the same in the table, the 3D label, the
    status bar and the console: "inside" for a part inside the other (its surfaces'
    gap is no clearance); surfaces that touch or cross at 0 (their witnesses'
    certified distance is then a rounding's 1e-15, which the interval shows); a
    pair only decided, or passed on its boxes, at ">= lower", never its upper
    bound; "-" with nothing known."""
    if status == Status.containment:
        return "inside"
    if tolerance_reached and distance is not None:
        return "0" if status in (Status.contact, Status.interference) else f"{distance:.{digits}g}"
    return "-" if lower is None else f">= {lower:.{digits}g}"


def depth_text(depth, digits=4):
    """How deep an interference goes ("5 mm deep"), from its certified (lower, upper):
    the upper bound, which it does not go beyond; "" without one."""
    return f"{depth[1]:.{digits}g} mm deep" if depth else ""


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
    `model_tolerance`: the shapes' own tolerance (OCCT's, of the vertex, edge or
    face each witness lies on; the larger of the two): the model's edges may lie
    that far from its faces there. A tolerance asked for below it gets a warning.
    `witness_offsets`: how far each witness of the NURBS model lay from its face
    of the original shape before it was moved onto it (an approximated face's
    allowance, or a trim polyline's deviation from a curved trim).
    """

    def __init__(self, m, swap=False):
        """m: the core's Measurement (clearance._core); swap: the query ran as (b, a)."""
        w1, w2 = (m.witness2, m.witness1) if swap else (m.witness1, m.witness2)
        self.lower = m.lower
        self.upper = m.upper
        self.distance = m.upper
        self.tolerance = m.tolerance
        self.point1 = _vector(w1.point)
        self.point2 = _vector(w2.point)
        self.element1 = _element(w1)
        self.element2 = _element(w2)
        self.face1 = f"Face{w1.face_id}" if w1.face_id else None   # the face the witness lies on
        self.face2 = f"Face{w2.face_id}" if w2.face_id else None
        self.uv1 = tuple(w1.uv) if w1.face_id else None            # as face1's valueAt(u, v) takes them
        self.uv2 = tuple(w2.uv) if w2.face_id else None
        self.t1 = w1.t if w1.edge_id else None                     # as element1's valueAt(t) takes it, on an edge
        self.t2 = w2.t if w2.edge_id else None
        self.status = Status(str(m.status))
        self.overlap_volume = m.overlap_volume
        self.overlap_problem = m.overlap_problem or None  # why an overlap asked for is missing (the Boolean failed or timed out)
        # "core": the status was proven from the certified model (clearance/membership.h);
        # "occt": by OCCT's classifier and Booleans, where the core had no proof.
        self.classified_by = m.classified_by
        # Interference proven by the core: a point inside both parts, at least inner_depth
        # from both surfaces (certified); None otherwise.
        self.inner_point = _vector(m.inner_point) if m.inner_point is not None else None
        self.inner_depth = m.inner_depth
        # Asked for (distance(depth=True)) and interfering: (lower, upper) of how far the
        # first part must move along depth_direction to come free (certified); else None.
        self.depth = tuple(m.depth) if m.depth is not None else None
        self.depth_direction = _vector(m.depth_direction) if m.depth is not None else None
        self.depth_reached = m.depth_reached if m.depth is not None else None
        self.tolerance_reached = m.tolerance_reached
        self.stop_reason = StopReason(m.stop_reason)
        # With a minimum clearance asked for (a decision): "pass" (lower reached it),
        # "fail" (upper fell below it), or None (the interval holds it, or none was asked).
        self.decision = None if m.decision == m.decision.none else Decision(str(m.decision))
        self.theorem1_bound = m.theorem1_bound
        self.theorem2_bound = m.theorem2_bound
        self.stats = m.stats.as_dict()  # plain data: results travel pickled and as JSON
        self.warnings = list(m.warnings)  # faces left out, approximated faces, an invalid input shape
        self.model_tolerance = m.model_tolerance
        # How far each witness of the model lay from its element of the shape before it was
        # moved onto it: an approximated face's allowance, a trim polyline's deviation.
        offsets = tuple(m.witness_offsets)
        self.witness_offsets = offsets[::-1] if swap else offsets
        # Where a later query of the same bodies may start (distance(start=this result)):
        # each witness's model face and parameters, in the query's order.
        self.seed = tuple(m.witness1.seed) + tuple(m.witness2.seed)

    def as_dict(self):
        """Plain data (for JSON)."""
        return {"distance": self.distance, "lower": self.lower, "upper": self.upper, "tolerance": self.tolerance,
                "tolerance_reached": self.tolerance_reached, "stop_reason": self.stop_reason, "status": self.status,
                "decision": self.decision,
                "point1": list(self.point1), "point2": list(self.point2),
                "element1": self.element1, "element2": self.element2, "face1": self.face1, "face2": self.face2,
                "t1": self.t1, "t2": self.t2,
                "uv1": list(self.uv1) if self.uv1 else None, "uv2": list(self.uv2) if self.uv2 else None,
                "overlap_volume": self.overlap_volume, "overlap_problem": self.overlap_problem,
                "classified_by": self.classified_by,
                "inner_point": list(self.inner_point) if self.inner_point else None, "inner_depth": self.inner_depth,
                "depth": list(self.depth) if self.depth else None,
                "depth_direction": list(self.depth_direction) if self.depth else None,
                "theorem1_bound": self.theorem1_bound, "theorem2_bound": self.theorem2_bound, "stats": self.stats,
                "witness_offsets": list(self.witness_offsets), "model_tolerance": self.model_tolerance,
                "warnings": self.warnings}

    def __repr__(self):
        reach = "" if self.tolerance_reached else f", {self.stop_reason}"
        if self.depth:
            reach += f", {depth_text(self.depth)}"
        if self.warnings:
            reach += f", {len(self.warnings)} warning{'s' if len(self.warnings) > 1 else ''}"
        return (f"<clearance.Result {self.status}: {self.distance:.9g} in [{self.lower:.9g}, {self.upper:.9g}]"
                f"{reach}; {self.element1} - {self.element2}>")
