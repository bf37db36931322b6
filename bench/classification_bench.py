"""The classification in the core (issue 30), side by side with a baseline build and
with the loop a user would write on OCCT alone, in one run:

    /usr/bin/python3 bench/classification_bench.py [--baseline MODDIR [--baseline-is TEXT]] [--repeats 3]

MODDIR is an installed addon (cmake --install BUILD --component addon --prefix MODDIR)
of the build to compare with; without it only this build runs. "This build" is the
addon the main job installs (~/.local/share/FreeCAD/Mod/Clearance). Each case runs in
a process of its own per build, the builds alternating, `--repeats` times; medians.
Writes docs/benchmark/classification.md and .json (bench/report.py appends the
former to REPORT.md). Needs ../shared/models (AS1, CrankArm)."""

import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
MODELS = os.path.join(ROOT, "..", "shared", "models")
AS1 = os.path.join(MODELS, "gmsh", "as1-tu-203.stp")
CRANK = os.path.join(MODELS, "OCCT", "CrankArm.brep")
INSTALLED = os.path.expanduser("~/.local/share/FreeCAD/Mod/Clearance")
PYTHON = "/usr/bin/python3"


# --- workers: one case in this process, JSON on stdout ---

def _import(moddir):
    sys.path.insert(0, "/usr/lib/freecad/lib")
    import FreeCAD  # noqa: F401 - FreeCAD's OCCT first: the other order crashes at import
    import Part  # noqa: F401
    sys.path.insert(0, moddir)
    import clearance
    return clearance


def moved(shape, dx, dy, dz, angle=0.0):
    import FreeCAD
    s = shape.copy()
    s.Placement = FreeCAD.Placement(FreeCAD.Vector(dx, dy, dz), FreeCAD.Rotation(FreeCAD.Vector(0, 0, 1), angle))
    return s


def worker_as1_cli(moddir):
    env = dict(os.environ, PYTHONPATH=moddir)
    t0 = time.perf_counter()
    p = subprocess.run([PYTHON, "-m", "clearance.cli", AS1, "--min-clearance", "0", "--json", "--progress", "never"],
                       capture_output=True, text=True, env=env, timeout=600)
    seconds = time.perf_counter() - t0
    data = json.loads(p.stdout)
    statuses = {}
    by = {}
    for r in data["pairs"]:
        statuses[r["status"]] = statuses.get(r["status"], 0) + 1
        key = f"{r['status']} by {r.get('classified_by') or 'occt'}"
        by[key] = by.get(key, 0) + 1
    return {"seconds": seconds, "statuses": statuses, "decided_by": by,
            "verdicts": sorted((r["a"], r["b"], r["status"]) for r in data["pairs"])}


def worker_as1_naive(_moddir):
    """The loop a user would write: distToShape on each pair whose boxes touch, a Boolean
    common where the distance reads 0 (interference when it holds volume)."""
    sys.path.insert(0, "/usr/lib/freecad/lib")
    import FreeCAD  # noqa: F401 - before Part, which crashes without it
    import Part
    t0 = time.perf_counter()
    solids = Part.read(AS1).Solids
    verdicts = {}
    for i in range(len(solids)):
        for j in range(i + 1, len(solids)):
            a, b = solids[i], solids[j]
            if not a.BoundBox.intersect(b.BoundBox):
                continue
            d = a.distToShape(b)[0]
            status = "clear"
            if d <= 1e-6 * (a.BoundBox.DiagonalLength + b.BoundBox.DiagonalLength):
                status = "interference" if a.common(b).Volume > 1e-9 else "contact"
            verdicts[status] = verdicts.get(status, 0) + 1
    return {"seconds": time.perf_counter() - t0, "statuses": verdicts}


def _timed_calls(clearance, a, b, placements):
    rows = []
    for m in placements:
        t0 = time.perf_counter()
        r = clearance.distance(a, b, placement2=m)
        rows.append({"seconds": time.perf_counter() - t0, "core": r.stats["time_total"], "status": str(r.status),
                     "by": getattr(r, "classified_by", "occt")})
    return rows


def _placements(size, n, spread):
    """Translations (and small turns) of a copy across the part: most interfere."""
    out = []
    for k in range(n):
        t = (k + 0.5) / n
        angle = 0.3 * math.sin(7 * t)
        c, s = math.cos(angle), math.sin(angle)
        out.append((c, -s, 0, s, c, 0, 0, 0, 1, spread * size * (t - 0.5), 0.05 * size * math.sin(5 * t),
                    0.02 * size * math.cos(3 * t)))
    return out


def worker_moving(moddir, path, n, whole=False):
    clearance = _import(moddir)
    import Part
    shape = Part.read(path) if whole else Part.read(path).Solids[0]
    a, b = clearance.prepare(shape), clearance.prepare(shape)
    clearance.distance(a, b)  # warm
    rows = _timed_calls(clearance, a, b, _placements(shape.BoundBox.DiagonalLength, n, 0.8))
    return {"rows": rows}


def worker_as1_pairs(moddir):
    """Each AS1 pair whose boxes touch, warm: the call's time by status and decider."""
    clearance = _import(moddir)
    import Part
    solids = Part.read(AS1).Solids
    bodies = [clearance.prepare(s) for s in solids]
    rows = []
    for i in range(len(solids)):
        for j in range(i + 1, len(solids)):
            if not solids[i].BoundBox.intersect(solids[j].BoundBox):
                continue
            clearance.distance(bodies[i], bodies[j])  # warm
            t0 = time.perf_counter()
            r = clearance.distance(bodies[i], bodies[j])
            rows.append({"seconds": time.perf_counter() - t0, "core": r.stats["time_total"], "status": str(r.status),
                         "by": getattr(r, "classified_by", "occt")})
    return {"rows": rows}


def worker_depth_overlap(moddir):
    clearance = _import(moddir)
    import FreeCAD
    import Part
    V = FreeCAD.Vector
    plate = Part.makeBox(40, 40, 10, V(-20, -20, -10))
    tilted = plate.copy()
    tilted.rotate(V(0, 0, 0), V(1, 0, 0), 30)
    cases = [("stud pressed 5 into a plate", Part.makeCylinder(0.5, 8, V(0, 0, -5)), plate, None, 5.0),
             ("stud pressed 0.001 into a plate", Part.makeCylinder(0.5, 8, V(0, 0, -0.001)), plate, None, 0.001),
             ("cube sunk to its centre in a plate tilted 30 deg, lifted", Part.makeBox(2, 2, 2, V(-1, -1, -1)), tilted,
              (0, 0, 1), 1 + math.tan(math.pi / 6))]
    depth = []
    for name, a, b, direction, exact in cases:
        t0 = time.perf_counter()
        r = clearance.distance(a, b, depth=True, depth_direction=direction)
        depth.append({"case": name, "seconds": time.perf_counter() - t0, "lower": r.depth[0], "upper": r.depth[1],
                      "exact": exact, "tolerance": r.tolerance, "held": r.depth[0] <= exact <= r.depth[1]})
    overlap = []
    box = Part.makeBox(10, 10, 10)
    for name, a, b in [("boxes 5 x 7 x 8 into each other", box, Part.makeBox(10, 10, 10, V(5, 3, 2))),
                       ("cylinder r 2 sunk 3 into a box", box, Part.makeCylinder(2, 8, V(5, 5, 7))),
                       ("CrankArm into a moved copy", Part.read(CRANK).Solids[0], moved(Part.read(CRANK).Solids[0], 5, 3, 1))]:
        t0 = time.perf_counter()
        r = clearance.distance(a, b, overlap=True)
        seconds = time.perf_counter() - t0
        occt = a.common(b).Volume
        overlap.append({"case": name, "seconds": seconds, "ours": r.overlap_volume, "occt": occt,
                        "relative": abs(r.overlap_volume - occt) / occt if r.overlap_volume else None})
    return {"depth": depth, "overlap": overlap}


def convergence_cases():
    """Issue 30's convergence holes (item 4) and the lifted l-bracket: (name, a, b)."""
    import FreeCAD
    import Part
    V = FreeCAD.Vector
    solids = Part.read(AS1).Solids
    bracket = solids[9].copy()
    bracket.translate(V(0, 0, 7))
    w = Part.BSplineSurface()
    poles = [[V(i, j, 0.3 * ((i + j) % 3)) for j in range(4)] for i in range(4)]
    weights = [[[0.05, 1, 20, 2][(i + 2 * j) % 4] for j in range(4)] for i in range(4)]
    w.buildFromPolesMultsKnots(poles, [4, 4], [4, 4], [0, 1], [0, 1], False, False, 3, 3, weights)
    h = Part.Hyperbola()
    h.MajorRadius, h.MinorRadius = 3, 2
    hyperbola = Part.Edge(h, -1.5, 1.5).extrude(V(0, 0, 10)).cut(Part.makeCylinder(1, 20, V(-5, 0, 5), V(1, 0, 0)))
    bs = Part.BSplineSurface()
    bs.buildFromPolesMultsKnots([[V(i, j, (1.5 if i == 2 else 0) + 0.2 * math.sin(j)) for j in range(4)] for i in range(5)],
                                [4, 1, 4], [4, 4], [0, 1, 2], [0, 1], False, False, 3, 3)
    offset = Part.OffsetSurface(bs, 0.5).toShape()
    ob = offset.BoundBox
    holed = []
    for far in (V(1e4, 1e4, 0), V(1e6, -1e6, 3e5)):
        f = Part.BSplineSurface()
        f.buildFromPolesMultsKnots([[V(i, j, 0.6 * math.sin(i) * math.cos(j)) for j in range(4)] for i in range(4)],
                                   [4, 4], [4, 4], [0, 1], [0, 1], False, False, 3, 3)
        face = f.toShape().cut(Part.makeCylinder(0.5, 4, V(1.5, 1.5, -2))).Faces[0]
        face.translate(far)
        holed.append((far, face))
    cases = [("AS1's l-bracket 7 above its plate", bracket, solids[10]),
             ("rational B-spline, weights 0.05-20, against a point", V(1.5, 1.5, 2), w.toShape()),
             ("rational B-spline, weights 0.05-20, against a ball", Part.makeSphere(0.4, V(1.5, 1.5, 2)), w.toShape()),
             ("hyperbola extrusion with a hole, a point on the drill's axis", V(2.5, 0, 5), hyperbola),
             ("hyperbola extrusion with a hole, against a ball", Part.makeSphere(0.5, V(2.2, 0.5, 7.5)), hyperbola),
             ("offset B-spline (C2), against a point", V(ob.Center.x + 0.3, ob.Center.y, ob.ZMax + 0.25), offset),
             ("offset B-spline (C2), against a ball", Part.makeSphere(0.4, V(ob.Center.x + 0.3, ob.Center.y, ob.ZMax + 0.5)), offset)]
    for far, face in holed:
        cases.append((f"holed B-spline {abs(far.x):.0e} from the origin, against a ball",
                      Part.makeSphere(0.1, far + V(1.6, 1.4, 1.2)), face))
    return cases


def worker_convergence(moddir):
    """Each case warm (both prepared), 5 calls with the GUI's 2 s limit: the median call and the interval."""
    clearance = _import(moddir)
    import FreeCAD
    rows = []
    for name, a, b in convergence_cases():
        pa = a if isinstance(a, FreeCAD.Vector) else clearance.prepare(a)
        pb = clearance.prepare(b)
        clearance.distance(pa, pb, time_limit=2)  # warm
        times = []
        for _ in range(5):
            t0 = time.perf_counter()
            r = clearance.distance(pa, pb, time_limit=2)
            times.append(time.perf_counter() - t0)
        rows.append({"case": name, "seconds": statistics.median(times), "lower": r.lower, "upper": r.upper,
                     "tolerance": r.tolerance, "met": bool(r.tolerance_reached), "stop": str(r.stop_reason)})
    return {"rows": rows}


WORKERS = {"as1_cli": worker_as1_cli, "as1_naive": worker_as1_naive, "as1_pairs": worker_as1_pairs,
           "crank_moving": lambda d: worker_moving(d, CRANK, 60), "as1_copy": lambda d: worker_moving(d, AS1, 12, whole=True),
           "depth_overlap": worker_depth_overlap, "convergence": worker_convergence}


# --- the driver ---

def run_worker(case, moddir):
    p = subprocess.run([PYTHON, os.path.abspath(__file__), "--worker", case, "--module-dir", moddir],
                       capture_output=True, text=True, timeout=1200)
    if p.returncode != 0:
        raise RuntimeError(f"{case} ({moddir}) failed: {p.stderr[-2000:]}")
    return json.loads(p.stdout.strip().splitlines()[-1])


def ms(x):
    return f"{1000 * x:.3g} ms" if x < 1 else f"{x:.3g} s"


def median_of(rows, key, pick=lambda r: True):
    xs = [r[key] for r in rows if pick(r)]
    return statistics.median(xs) if xs else None


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--baseline", metavar="MODDIR", help="an installed addon of the build to compare with")
    ap.add_argument("--baseline-is", default="the build before the core classified (OCCT's classifier and Boolean "
                    "common for every verdict)", help="what the baseline build is, for the report")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--out", default=os.path.join(ROOT, "docs", "benchmark", "classification"))
    ap.add_argument("--worker", help=argparse.SUPPRESS)
    ap.add_argument("--module-dir", default=INSTALLED, help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.worker:
        print(json.dumps(WORKERS[args.worker](args.module_dir)))
        return
    builds = {"this build": INSTALLED}
    if args.baseline:
        builds["baseline"] = args.baseline
    results = {name: {} for name in builds}
    results["OCCT loop"] = {"as1_naive": []}
    for rep in range(args.repeats):
        for case in ("as1_cli", "as1_pairs", "crank_moving", "as1_copy"):
            for name, moddir in builds.items():
                results[name].setdefault(case, []).append(run_worker(case, moddir))
        results["OCCT loop"]["as1_naive"].append(run_worker("as1_naive", INSTALLED))
        print(f"repeat {rep + 1}/{args.repeats} done", file=sys.stderr)
    results["this build"]["depth_overlap"] = run_worker("depth_overlap", INSTALLED)
    for name, moddir in builds.items():
        results[name]["convergence"] = run_worker("convergence", moddir)
    with open(args.out + ".json", "w") as f:
        json.dump(results, f, indent=1)
    with open(args.out + ".md", "w") as f:
        f.write(render(results, builds, args.baseline_is))
    print(f"wrote {args.out}.md and .json")


def render(results, builds, baseline_is):
    lines = ["## Classification in the core (issue 30)", "",
             "Written by `bench/classification_bench.py`; machine: 2 cores, CPU backend. Each build ran in processes "
             "of its own, alternating, " + f"{len(results['this build']['as1_cli'])} times; medians. "
             + (f"*Baseline* is {baseline_is}. " if "baseline" in builds else "")
             + "*OCCT loop* is what a user would write: `distToShape` on each pair whose boxes touch, and a Boolean "
             "`common` where the distance reads 0.", ""]
    lines += ["### AS1 (`as1-tu-203.stp`, 18 solids) at minimum clearance 0, `clearance-check`", "",
              "| run | wall time | verdicts | decided by |", "|---|---|---|---|"]
    for name in list(builds) + ["OCCT loop"]:
        runs = results[name]["as1_cli" if name != "OCCT loop" else "as1_naive"]
        t = statistics.median(r["seconds"] for r in runs)
        verdicts = ", ".join(f"{v} {k}" for k, v in sorted(runs[0]["statuses"].items()))
        by = ", ".join(f"{v} {k}" for k, v in sorted(runs[0].get("decided_by", {}).items())) or "-"
        lines.append(f"| {name} | {ms(t)} | {verdicts} | {by if name == 'this build' else '-'} |")
    naive = statistics.median(r["seconds"] for r in results["OCCT loop"]["as1_naive"])
    ours = statistics.median(r["seconds"] for r in results["this build"]["as1_cli"])
    lines += ["", f"OCCT loop over this build: {naive / ours:.2f}x."]
    if "baseline" in builds:
        same = results["baseline"]["as1_cli"][0]["verdicts"] == results["this build"]["as1_cli"][0]["verdicts"]
        base = statistics.median(r["seconds"] for r in results["baseline"]["as1_cli"])
        lines[-1] += f" Baseline over this build: {base / ours:.2f}x. Same verdicts pair by pair: {'yes' if same else 'NO'}."
    lines += ["", "### One pair, warm: the whole call (query, witness check, classification)", "",
              "| case | run | pairs | median call | max call | median core query |", "|---|---|---|---|---|---|"]
    groups = [("AS1 pairs, contact", "as1_pairs", lambda r: r["status"] == "contact"),
              ("AS1 pairs, contact decided in the core", "as1_pairs", lambda r: r["status"] == "contact" and r["by"] == "core"),
              ("AS1 pairs, contact decided by OCCT", "as1_pairs", lambda r: r["status"] == "contact" and r["by"] == "occt"),
              ("AS1 pairs, clear", "as1_pairs", lambda r: r["status"] == "clear"),
              ("CrankArm into a moving copy, interfering", "crank_moving", lambda r: r["status"] == "interference"),
              ("CrankArm into a moving copy, other", "crank_moving", lambda r: r["status"] != "interference"),
              ("as1-tu-203 into a moved copy, interfering", "as1_copy", lambda r: r["status"] == "interference")]
    for label, case, pick in groups:
        for name in builds:
            rows = [row for run in results[name][case] for row in run["rows"] if pick(row)]
            if not rows:
                continue
            n = len(rows) // len(results[name][case])
            lines.append(f"| {label} | {name} | {n} | {ms(statistics.median(r['seconds'] for r in rows))} | "
                         f"{ms(max(r['seconds'] for r in rows))} | {ms(statistics.median(r['core'] for r in rows))} |")
    lines += ["", "### Convergence: each case to the default tolerance, warm, 2 s limit (target: met in 20 ms or less)", "",
              "| case | run | certified [lower, upper] | width / tolerance | met | median call | <= 20 ms and met |",
              "|---|---|---|---|---|---|---|"]
    for k, row in enumerate(results["this build"]["convergence"]["rows"]):
        for name in builds:
            r = results[name]["convergence"]["rows"][k]
            ok = r["met"] and r["seconds"] <= 0.02
            lines.append(f"| {row['case']} | {name} | [{r['lower']:.9g}, {r['upper']:.9g}] | "
                         f"{(r['upper'] - r['lower']) / r['tolerance']:.2f} | {'yes' if r['met'] else 'no: ' + r['stop']} | "
                         f"{ms(r['seconds'])} | {'yes' if ok else 'no'} |")
    d = results["this build"]["depth_overlap"]
    lines += ["", "### Interference depth (translation depth, certified), this build", "",
              "| case | by hand | certified [lower, upper] | width / tolerance | holds | time |", "|---|---|---|---|---|---|"]
    for r in d["depth"]:
        lines.append(f"| {r['case']} | {r['exact']:.9g} | [{r['lower']:.9g}, {r['upper']:.9g}] | "
                     f"{(r['upper'] - r['lower']) / r['tolerance']:.2f} | {'yes' if r['held'] else 'NO'} | {ms(r['seconds'])} |")
    lines += ["", "### Overlap volume on request, this build, against OCCT's `common`", "",
              "| case | ours | OCCT common | relative difference | time (whole call) |", "|---|---|---|---|---|"]
    for r in d["overlap"]:
        rel = f"{r['relative']:.1e}" if r["relative"] is not None else "-"
        lines.append(f"| {r['case']} | {r['ours']:.9g} | {r['occt']:.9g} | {rel} | {ms(r['seconds'])} |")
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    main()
