"""Instances share their preparation: a generated document of SHAPES unique
shapes, each shown by a link array of COUNT elements in a grid (SHAPES x COUNT
instances), analysed with clearance.analyze; prints the parts, the pairs
measured, the preparations made, their time and memory, and the same analysis
with sharing switched off (every part prepared for itself, as before
clearance.document.instances) side by side in one run.

    freecadcmd bench/instances_bench.py            # 10 shapes x 100 elements
    CLEARANCE_BENCH_ARGS="10 20" freecadcmd bench/instances_bench.py
"""

import os
import time

import FreeCAD
import Part

import clearance
from clearance import pairs

V = FreeCAD.Vector


def _at(s, k):
    """Instance k of shape s: a grid 7.5 mm apart, turned: neighbours' boxes come
    within the minimum clearance of 1, so most neighbours are queried."""
    return FreeCAD.Placement(V(7.5 * k, 7.5 * s, 0.5 * (k % 3)), FreeCAD.Rotation(V(0, 0, 1), 7 * k))


def build(shapes, count, copies):
    doc = FreeCAD.newDocument("Instances")
    for s in range(shapes):
        src = doc.addObject("Part::Feature", f"Shape{s}")
        src.Shape = Part.makeCylinder(2 + 0.1 * s, 5 + s).fuse(Part.makeBox(3, 3, 3)).removeSplitter()
        src.Visibility = False
        doc.recompute()
        for k in range(count):
            at = _at(s, k)
            if copies:  # every instance its own shape (a copy): no sharing possible
                obj = doc.addObject("Part::Feature", f"Copy{s}_{k}")
                obj.Shape = src.Shape.copy()
                obj.Placement = at
        if not copies:
            arr = doc.addObject("App::Link", f"Array{s}")
            arr.LinkedObject = src
            arr.ElementCount = count
            arr.ShowElement = False  # the placements in PlacementList (with elements shown FreeCAD syncs them back)
            doc.recompute()
            arr.PlacementList = [_at(s, k) for k in range(count)]
    doc.recompute()
    return doc


def measure(shapes, count, shared):
    doc = build(shapes, count, False)
    from clearance import document
    instances = document.instances
    if not shared:
        document.instances = lambda parts: list(range(len(parts)))
    made = []
    original = pairs.Preparation.body

    def counted(self):
        had = self.body_ is not None
        body = original(self)
        if body is not None and not had:
            made.append((self.prepare_seconds, self.memory_bytes))
        return body

    pairs.Preparation.body = counted
    try:
        t0 = time.perf_counter()
        results = clearance.analyze(doc, minimum_clearance=1.0, all_distances=False, time_limit=5)
        seconds = time.perf_counter() - t0
    finally:
        pairs.Preparation.body = original
        document.instances = instances
    n_parts = len(clearance.document.parts(doc))
    FreeCAD.closeDocument(doc.Name)
    return {"parts": n_parts, "pairs": len(results), "measured": sum(p.measured for p in results),
            "preparations": len(made), "prepare_s": sum(t for t, _ in made),
            "memory_mib": sum(m for _, m in made) / 2 ** 20, "analyze_s": seconds}


def main():
    shapes, count = (int(x) for x in os.environ.get("CLEARANCE_BENCH_ARGS", "10 100").split())
    print(f"{shapes} shapes x {count} instances")
    print(f"{'':<22} {'parts':>6} {'measured':>9} {'preparations':>13} {'prepare s':>10} {'MiB':>8} {'analyze s':>10}")
    for shared in (True, False):
        m = measure(shapes, count, shared)
        name = "shared" if shared else "each part its own"
        print(f"{name:<22} {m['parts']:>6} {m['measured']:>9} {m['preparations']:>13} {m['prepare_s']:>10.2f} "
              f"{m['memory_mib']:>8.1f} {m['analyze_s']:>10.2f}")


main()
os._exit(0)
