"""The minimum clearance over a motion (issue 27), side by side with discrete steps,
in one run:

    /usr/bin/python3 bench/motion_bench.py [--repeats 3]

CrankArm turns a full circle about its hub's axis beside a fixed copy of itself,
whose pin end faces its own at the closest approach, 23.456 degrees round (between
the steps a discrete check takes). The certified sweep (clearance.sweep at 1e-4 of
the pair's size, warm: the bodies prepared) runs beside the same circle sampled at
1-degree steps with clearance.distance and with OCCT's BRepExtrema; each step
method's miss is its minimum less the certified one. A second placement, pushed
0.5 mm closer than touching, has a first contact: the sweep brackets it to 0.01
degree, and bisection with OCCT checks the bracket. Writes docs/benchmark/motion.md
and .json (bench/report.py appends the former to REPORT.md). Needs ../shared/models."""

import argparse
import json
import math
import os
import statistics
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
CRANK = os.path.join(ROOT, "..", "shared", "models", "OCCT", "CrankArm.brep")
INSTALLED = os.path.expanduser("~/.local/share/FreeCAD/Mod/Clearance")
HUB = (44.9207350639584, 0.0)  # CrankArm's hub axis (Face5, along z); its box ends at x = 178.43
REACH = 178.43 - HUB[0]        # from the hub axis to the far end of the arm
CLOSEST = 23.456               # the angle of the closest approach, off the 1-degree grid


def placed_copy(shape, gap):
    """A copy turned half round about its own hub and set along CLOSEST degrees from the
    moving hub, so that the two pin ends would face each other `gap` apart (roughly:
    the bosses are round only in plan)."""
    import FreeCAD
    d = 2 * REACH + gap
    a = math.radians(CLOSEST)
    hub = FreeCAD.Vector(HUB[0] + d * math.cos(a), HUB[1] + d * math.sin(a), 0)
    turn = FreeCAD.Rotation(FreeCAD.Vector(0, 0, 1), 180 + CLOSEST)
    pivot = FreeCAD.Vector(HUB[0], HUB[1], 0)
    s = shape.copy()
    # about its own hub: x -> R (x - hub0) + hub
    s.Placement = FreeCAD.Placement(hub - turn.multVec(pivot), turn)
    return s


def turned(shape, degrees):
    import FreeCAD
    s = shape.copy()
    pivot = FreeCAD.Vector(HUB[0], HUB[1], 0)
    rot = FreeCAD.Rotation(FreeCAD.Vector(0, 0, 1), degrees)
    s.Placement = FreeCAD.Placement(pivot - rot.multVec(pivot), rot)
    return s


def run(repeats):
    sys.path.insert(0, "/usr/lib/freecad/lib")
    import FreeCAD  # noqa: F401 - FreeCAD's OCCT first
    import Part
    sys.path.insert(0, INSTALLED)
    import clearance
    from clearance import Motion
    crank = Part.Shape()
    crank.read(CRANK)
    motion = Motion.rotation((HUB[0], HUB[1], 0), (0, 0, 1), 0, 360)
    fixed = placed_copy(crank, 3.0)
    a, b = clearance.prepare(crank), clearance.prepare(fixed)
    out = {"machine": os.uname().nodename, "cpus": os.cpu_count()}

    sweeps = []
    for _ in range(repeats + 1):  # the first warms the caches
        s = clearance.sweep(a, b, motion, relative_tolerance=1e-4)
        sweeps.append(s)
    s = sweeps[-1]
    times = [x.time for x in sweeps[1:]]
    out["sweep"] = {"lower": s.lower, "upper": s.upper, "at": s.at, "tolerance": s.tolerance,
                    "queries": s.queries, "seconds_median": statistics.median(times), "seconds": times,
                    "status": s.status, "tolerance_reached": s.tolerance_reached}

    t0 = time.perf_counter()
    ours = [clearance.distance(a, b, placement1=motion.matrix(k), relative_tolerance=1e-4).upper for k in range(360)]
    steps_ours = time.perf_counter() - t0
    t0 = time.perf_counter()
    occt = [turned(crank, k).distToShape(fixed)[0] for k in range(360)]
    steps_occt = time.perf_counter() - t0
    # A step method's miss: its minimum above the true one, which lies in [s.lower, s.upper].
    out["steps"] = {name: {"seconds": seconds, "minimum": min(v), "at": v.index(min(v)),
                           "miss": [min(v) - s.upper, min(v) - s.lower]}
                    for name, seconds, v in (("distance", steps_ours, ours), ("brepextrema", steps_occt, occt))}

    # A first contact: the copy 0.5 mm closer than touching, bracketed to 0.01 degree.
    closer = placed_copy(crank, 3.0 - s.lower - 0.5)  # the minimum was s.lower at gap 3: now 0.5 into each other
    c = clearance.prepare(closer)
    t0 = time.perf_counter()
    f = clearance.sweep(a, c, motion, minimum_clearance=0, parameter_tolerance=0.01, relative_tolerance=1e-4)
    first_seconds = time.perf_counter() - t0
    lo, hi = f.first_below
    x, y = 0.0, hi  # OCCT's first contact, by bisection on [0, hi]
    for _ in range(30):
        m = 0.5 * (x + y)
        x, y = (m, y) if turned(crank, m).distToShape(closer)[0] > 1e-7 else (x, m)
    out["first_contact"] = {"bracket": [lo, hi], "width": hi - lo, "occt_bisection": [x, y], "seconds": first_seconds,
                            "queries": f.queries, "status": f.status,
                            "agrees": lo <= y + 1e-6 and hi >= x - 1e-6}
    return out


def write(out, folder):
    s, st, fc = out["sweep"], out["steps"], out["first_contact"]
    md = ["## Motion: the minimum over a whole range (clearance.sweep)", "",
          f"Measured on {out['machine']} ({out['cpus']} cores), CPU backend, one run (bench/motion_bench.py). "
          "CrankArm turns a full circle about its hub's axis beside a fixed copy of itself whose pin end faces its "
          f"own at {CLOSEST} degrees, off the 1-degree grid. Sweep: warm (bodies prepared), relative tolerance 1e-4, "
          f"median of {len(s['seconds'])}.", "",
          "| method | time | minimum (mm) | miss: how far above the true minimum (mm) |",
          "|---|---|---|---|",
          f"| clearance.sweep, certified | {s['seconds_median'] * 1e3:.0f} ms, {s['queries']} queries | "
          f"[{s['lower']:.6f}, {s['upper']:.6f}] at {s['at']:.3f} deg | none: the minimum lies in the interval "
          f"(tolerance {s['tolerance']:.2g}) |"]
    for name, label in (("distance", "clearance.distance"), ("brepextrema", "BRepExtrema")):
        x = st[name]
        md.append(f"| {label} at 1-degree steps | {x['seconds'] * 1e3:.0f} ms, 360 queries | {x['minimum']:.6f} at "
                  f"{x['at']} deg | {x['miss'][0]:.4f} to {x['miss'][1]:.4f} |")
    md += [
          "",
          f"First contact (the copy 0.5 mm closer than touching): the sweep brackets it in "
          f"[{fc['bracket'][0]:.5f}, {fc['bracket'][1]:.5f}] deg (width {fc['width']:.2g} deg, {fc['queries']} queries, "
          f"{fc['seconds'] * 1e3:.0f} ms); bisection with OCCT's distance puts it in [{fc['occt_bisection'][0]:.6f}, "
          f"{fc['occt_bisection'][1]:.6f}]: {'agrees' if fc['agrees'] else 'DISAGREES'}.", "",
          "Where the distance holds steady along the motion (faces sliding along each other), the speed bound "
          "is all a query tells its neighbours, so the work grows as 1/tolerance: a 1 mm cube moved 10 mm along x "
          "under another 2 mm above it (the gap steady over 2 mm of the motion) takes about 2,400 queries at 1e-4. "
          "Bounds of the "
          "swept boxes in the core (the motion's extent per box, not its speed in every direction) would "
          "settle such stretches in a few.", ""]
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, "motion.md"), "w") as f:
        f.write("\n".join(md))
    with open(os.path.join(folder, "motion.json"), "w") as f:
        json.dump(out, f, indent=1)
    print("\n".join(md))


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--out", default=os.path.join(ROOT, "docs", "benchmark"))
    args = ap.parse_args()
    write(run(args.repeats), args.out)
