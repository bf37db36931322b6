"""A Clearance object in a document, recomputed after each placement change:
the median milliseconds of doc.recompute() for a CrankArm pair (needs
../shared/models), side by side in one run with the prepared-body cache
finding the moved input again (clearance.api._cached) and with the cache
missing it (as with OCCT's isEqual, which it used before: FreeCAD makes a new
location each time a placement is set, so isEqual never matched and every
recompute prepared again).

    freecadcmd bench/recompute_bench.py
"""

import os
import statistics
import time

import FreeCAD
import Part

import clearance
from clearance import api

HERE = os.path.dirname(os.path.abspath(__file__))
MODEL = os.path.join(HERE, "..", "..", "shared", "models", "OCCT", "CrankArm.brep")


def recomputes(doc, moving, fp, n=30):
    times = []
    for k in range(n):
        moving.Placement = FreeCAD.Placement(FreeCAD.Vector(0, 0, 0.01 * (k % 7)), FreeCAD.Rotation())
        t0 = time.perf_counter()
        doc.recompute()
        times.append(time.perf_counter() - t0)
    return 1000 * statistics.median(times), fp.Distance.Value


def main():
    solids = Part.read(MODEL).Solids
    doc = FreeCAD.newDocument("Recompute")
    a, b = doc.addObject("Part::Feature", "A"), doc.addObject("Part::Feature", "B")
    a.Shape, b.Shape = solids[0], solids[1]
    doc.recompute()
    fp = clearance.make_clearance(a, b)
    found = recomputes(doc, b, fp)
    original = api._cached
    api._cached = lambda kind, value, key: None
    try:
        missed = recomputes(doc, b, fp)
    finally:
        api._cached = original
    again = recomputes(doc, b, fp)
    print(f"doc.recompute() median over 30, CrankArm pair: cache found {found[0]:.1f} ms, "
          f"cache missed {missed[0]:.1f} ms, found again {again[0]:.1f} ms; "
          f"distances {found[1]:.9g} {missed[1]:.9g} {again[1]:.9g}", flush=True)


main()
os._exit(0)
