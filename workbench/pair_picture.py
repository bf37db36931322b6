"""A picture of one pair's closest points, rendered headless (matplotlib's Agg):
both parts' meshes cropped to a cube around the segment between the witnesses,
seen from two sides across the segment, with the segment and its length. For
reports a reviewer reads; the mesh is only a drawing, nothing is measured on it.

A mesh is (points, triangles): points as (x, y, z), triangles as index triples.
"""

import math

COLOURS = ((0.27, 0.51, 0.71), (0.85, 0.55, 0.20))  # part 1 blue, part 2 orange
SEGMENT = (0.80, 0.05, 0.05)
OVERLAP = (0.93, 0.10, 0.45)  # the common solid of interfering parts


def _sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _norm(a):
    return math.sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2])


def _unit(a):
    n = _norm(a)
    return (a[0] / n, a[1] / n, a[2] / n) if n > 0 else (0.0, 0.0, 1.0)


def view_radius(p1, p2, boxes):
    """Half the side of the cube shown: the segment with room around it, at
    least a tenth of the smaller part (a contact still shows its surroundings)."""
    d = _norm(_sub(p1, p2))
    sizes = [_norm(_sub(b[3:], b[:3])) for b in boxes if b]
    return max(1.5 * d, 0.1 * min(sizes) if sizes else 1.0, 1e-9)


def crop(mesh, centre, radius, max_triangles=40000):
    """Triangles of the mesh inside the cube around centre (large ones split
    first, so a coarse plane still fills the view): a list of corner triples."""
    points, triangles = mesh
    lo = [c - radius for c in centre]
    hi = [c + radius for c in centre]
    limit = radius / 4
    out, todo = [], [tuple(points[i] for i in t) for t in triangles]
    while todo and len(out) < max_triangles:
        tri = todo.pop()
        if any(min(p[k] for p in tri) > hi[k] or max(p[k] for p in tri) < lo[k] for k in range(3)):
            continue  # its box misses the cube
        a, b, c = tri
        longest = max(_norm(_sub(a, b)), _norm(_sub(b, c)), _norm(_sub(c, a)))
        if longest > limit:
            ab, bc, ca = (tuple((x + y) / 2 for x, y in zip(a, b)), tuple((x + y) / 2 for x, y in zip(b, c)),
                          tuple((x + y) / 2 for x, y in zip(c, a)))
            todo += [(a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca)]
            continue
        mid = [(a[k] + b[k] + c[k]) / 3 for k in range(3)]
        if all(lo[k] <= mid[k] <= hi[k] for k in range(3)):
            out.append(tri)
    return out


def _views(p1, p2, radius):
    """Two viewing directions, 90 degrees apart around the segment, each across
    it and tilted a little along it (faces square to the segment are then seen,
    not edge-on), as matplotlib's (elevation, azimuth) in degrees and the vector."""
    if _norm(_sub(p2, p1)) <= 1e-6 * radius:  # a contact: no direction to look across
        return [(30.0, -60.0, _unit((0.25, -0.43, 0.5))), (30.0, 30.0, _unit((0.43, 0.25, 0.5)))]
    s = _unit(_sub(p2, p1))
    first = _cross(s, (0.0, 0.0, 1.0))
    if _norm(first) < 0.3:
        first = _cross(s, (1.0, 0.0, 0.0))
    first = _unit(first)
    second = _unit(_cross(s, first))
    out = []
    for across in (first, second):
        v = _unit(tuple(a + 0.45 * b for a, b in zip(across, s)))
        if v[2] < -0.01:  # from above rather than below
            v = (-v[0], -v[1], -v[2])
        out.append((math.degrees(math.asin(max(-1.0, min(1.0, v[2])))), math.degrees(math.atan2(v[1], v[0])), v))
    return out


def _shade(tris, colour, light):
    shades = []
    for a, b, c in tris:
        n = _unit(_cross(_sub(b, a), _sub(c, a)))
        f = 0.35 + 0.65 * abs(n[0] * light[0] + n[1] * light[1] + n[2] * light[2])
        shades.append((colour[0] * f, colour[1] * f, colour[2] * f, 1.0))
    return shades


def render(path, mesh1, mesh2, point1, point2, title, labels=("part 1", "part 2"), boxes=(None, None), mark=None,
           overlap=None, overlap_label="overlap"):
    """Writes a PNG of both meshes around point1-point2 (world frame); mark is
    the text at the segment (default: its length); overlap, a mesh of the parts'
    common solid, is drawn in red over them."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Patch
    from mpl_toolkits.mplot3d.art3d import Line3DCollection, Poly3DCollection

    p1, p2 = tuple(point1), tuple(point2)
    centre = tuple((a + b) / 2 for a, b in zip(p1, p2))
    radius = view_radius(p1, p2, boxes)
    parts = [crop(m, centre, radius) for m in (mesh1, mesh2)]
    common = crop(overlap, centre, radius) if overlap and overlap[1] else None
    length = _norm(_sub(p1, p2))
    fig = plt.figure(figsize=(11, 5.6), dpi=100)
    for n, (elev, azim, v) in enumerate(_views(p1, p2, radius)):
        ax = fig.add_subplot(1, 2, n + 1, projection="3d")
        ax.view_init(elev=elev, azim=azim)
        ax.computed_zorder = False  # the segment and its length over the parts, never hidden by them
        light = _unit((v[0] + 0.3, v[1] + 0.2, v[2] + 0.5))
        for tris, colour in zip(parts, COLOURS):
            if tris:
                poly = Poly3DCollection(tris, facecolors=_shade(tris, colour, light), edgecolors="none", alpha=0.7, zorder=1)
                ax.add_collection3d(poly)
        if common:
            ax.add_collection3d(Poly3DCollection(common, facecolors=_shade(common, OVERLAP, light), edgecolors="none",
                                                 alpha=0.95, zorder=3))
        ax.add_collection3d(Line3DCollection([[p1, p2]], colors=[SEGMENT], linewidths=2.5, zorder=5))
        ax.scatter(*zip(p1, p2), color=[SEGMENT], s=18, depthshade=False, zorder=6)
        ax.text(*centre, "  " + (mark or f"{length:.6g}"), color=SEGMENT, fontsize=11, fontweight="bold", zorder=7,
                bbox={"facecolor": "white", "edgecolor": SEGMENT, "alpha": 0.85, "pad": 2})
        for k in range(3):
            getattr(ax, "set_" + "xyz"[k] + "lim")(centre[k] - radius, centre[k] + radius)
        ax.set_box_aspect((1, 1, 1), zoom=1.1)
        ax.set_xlabel("x")
        ax.set_ylabel("y")
        ax.set_zlabel("z")
        ax.tick_params(labelsize=7)
    fig.legend(handles=[Patch(color=c, label=l) for c, l in zip(COLOURS, labels)] +
               [Patch(color=SEGMENT, label=f"closest points, {length:.6g} apart")] +
               ([Patch(color=OVERLAP, label=overlap_label)] if common else []),
               loc="lower center", ncol=4 if common else 3, frameon=False)
    fig.suptitle(title, fontsize=12)
    fig.subplots_adjust(left=0.0, right=1.0, bottom=0.1, top=0.93, wspace=0.0)
    fig.savefig(path)
    plt.close(fig)
