"""What a query costs around the core, from Python and through the document (issue 29,
"From Python"), in one run; needs ../shared/models:

    /usr/bin/python3 bench/python_bench.py [--count 10000]

CrankArm's two solids, the second moved to a clear placement before each query (a
part dragged beside another):

- clearance.distance on prepared bodies, and on the Part.Shapes (the prepared-body
  cache finds them again), COUNT times each: the call's median time over the core's
  own time_total (what the query measured inside the library: the traversal,
  refinement and witness search, not the refit, the witnesses' check on the OCCT
  shapes or the result's conversion);
- a Clearance object between two Part::Features, recomputed COUNT times after a
  placement change: doc.recompute()'s median over the query's time_total, and the
  process's resident memory after each tenth of them;
- 30 recomputes with the cache missing the moved input (as with OCCT's isEqual, its
  old test: FreeCAD makes a new location each time a placement is set, so each
  recompute prepared again), beside 30 with it finding it.

Writes docs/benchmark/python.md and .json (bench/report.py appends the former to
REPORT.md)."""

import argparse
import json
import os
import statistics
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
CRANK = os.path.join(ROOT, "..", "shared", "models", "OCCT", "CrankArm.brep")
INSTALLED = os.path.expanduser("~/.local/share/FreeCAD/Mod/Clearance")
# Targets (issue 29): the call within 10% of time_total, a recompute within 2x of the
# query, and memory flat: at most this much growth after the first tenth of the recomputes.
CALL_OVER_CORE, RECOMPUTE_OVER_QUERY, FLAT_MIB = 1.10, 2.0, 2.0


def resident_mib():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20


def placement(k):
    """The k-th clear placement of the second solid: lifted 2 to 3 mm and shifted up to 0.08 mm
    sideways (0.25-1.2 mm from the first; turned, it would swing into it)."""
    import FreeCAD
    return FreeCAD.Placement(FreeCAD.Vector(0.02 * (k % 5), 0.02 * (k % 3), 2.0 + 0.01 * (k % 97)), FreeCAD.Rotation())


def calls(clearance, a, b, count):
    call, core, statuses = [], [], set()
    for k in range(count):
        p = placement(k)
        t0 = time.perf_counter()
        r = clearance.distance(a, b, placement2=p)
        call.append(time.perf_counter() - t0)
        core.append(r.stats["time_total"])
        statuses.add(str(r.status))
    return {"call_ms": 1e3 * statistics.median(call), "core_ms": 1e3 * statistics.median(core),
            "ratio": statistics.median(call) / statistics.median(core), "statuses": sorted(statuses)}


def recomputes(doc, moving, fp, count, memory=False):
    times, core, rss = [], [], []
    for k in range(count):
        moving.Placement = placement(k)
        t0 = time.perf_counter()
        doc.recompute()
        times.append(time.perf_counter() - t0)
        if "Invalid" in fp.State:  # a recompute that failed would time nothing
            sys.exit(f"python_bench: {fp.Label}'s recompute failed (see the report view's messages)")
        core.append(fp.Proxy._last[1].stats["time_total"])
        if memory and (k + 1) % max(1, count // 10) == 0:
            rss.append(round(resident_mib(), 1))
    out = {"recompute_ms": 1e3 * statistics.median(times), "core_ms": 1e3 * statistics.median(core),
           "ratio": statistics.median(times) / statistics.median(core), "status": str(fp.Status)}
    if memory:
        out["resident_mib"] = rss
    return out


def run(count):
    sys.path.insert(0, "/usr/lib/freecad/lib")
    import FreeCAD
    import Part
    sys.path.insert(0, INSTALLED)
    import clearance
    from clearance import api
    solids = Part.read(CRANK).Solids
    out = {"machine": os.uname().nodename, "cpus": os.cpu_count(), "count": count}
    out["resident_start_mib"] = round(resident_mib(), 1)
    a, b = clearance.prepare(solids[0]), clearance.prepare(solids[1])
    calls(clearance, a, b, 20)  # warms the caches
    out["resident_warm_mib"] = round(resident_mib(), 1)
    out["bodies"] = calls(clearance, a, b, count)
    out["shapes"] = calls(clearance, solids[0], solids[1], count)
    out["resident_after_calls_mib"] = round(resident_mib(), 1)

    doc = FreeCAD.newDocument("PythonBench")
    fa, fb = doc.addObject("Part::Feature", "A"), doc.addObject("Part::Feature", "B")
    fa.Shape, fb.Shape = solids[0], solids[1]
    doc.recompute()
    fp = clearance.make_clearance(fa, fb)
    doc.recompute()
    out["document"] = recomputes(doc, fb, fp, count, memory=True)
    found = recomputes(doc, fb, fp, 30)
    original = api._cached
    api._cached = lambda *args, **kwargs: None
    try:
        missed = recomputes(doc, fb, fp, 30)
    finally:
        api._cached = original
    out["cache"] = {"found_ms": found["recompute_ms"], "missed_ms": missed["recompute_ms"]}
    FreeCAD.closeDocument(doc.Name)
    return out


def write(out, folder):
    n = out["count"]
    d, rss = out["document"], out["document"]["resident_mib"]
    growth = rss[-1] - rss[0]
    md = ["## From Python and through the document (issue 29)", "",
          f"Measured on {out['machine']} ({out['cpus']} cores), CPU backend, one run (bench/python_bench.py). "
          "CrankArm's two solids, the second moved to a clear placement (lifted 2-3 mm, shifted up to 0.08 mm) "
          "before each query, at the default relative tolerance 1e-6. *Core* is the query's own `time_total` "
          "(traversal, refinement, witness search); the call adds the refit to the new placement, the witnesses' "
          "check on the OCCT shapes and the result's conversion. Medians.", "",
          "| path | time | core | over the core |", "|---|---|---|---|"]
    for key, label in (("bodies", "clearance.distance, prepared bodies"),
                       ("shapes", "clearance.distance, Part.Shapes (the cache finds their bodies)")):
        x = out[key]
        md.append(f"| {label}, {n} calls | {x['call_ms']:.3f} ms | {x['core_ms']:.3f} ms | {x['ratio']:.3f} |")
    md.append(f"| Clearance object: doc.recompute() after a move, {n} times | {d['recompute_ms']:.3f} ms | "
              f"{d['core_ms']:.3f} ms | {d['ratio']:.3f} |")
    md += ["", f"Resident memory: {out['resident_start_mib']:.0f} MiB at the start, "
           f"{out['resident_warm_mib']:.0f} MiB with both solids prepared and 20 queries made, "
           f"{out['resident_after_calls_mib']:.0f} MiB after the {2 * n} calls; over the recomputes, after each "
           f"tenth: {', '.join(f'{x:.0f}' for x in rss)} MiB. The prepared-body cache missing the moved input "
           f"(each recompute prepares again, as with OCCT's isEqual): {out['cache']['missed_ms']:.0f} ms per "
           f"recompute, against {out['cache']['found_ms']:.1f} ms finding it.", "",
          "| target | measured | met |", "|---|---|---|"]
    worst_call = max(out["bodies"]["ratio"], out["shapes"]["ratio"])
    for label, value, limit in ((f"the call's time over the core's time_total <= {CALL_OVER_CORE}", worst_call, CALL_OVER_CORE),
                                (f"a recompute after a move over the query <= {RECOMPUTE_OVER_QUERY}", d["ratio"], RECOMPUTE_OVER_QUERY),
                                (f"resident memory from the {n // 10}th to the {n}th recompute grows <= {FLAT_MIB} MiB", growth, FLAT_MIB)):
        md.append(f"| {label} | {value:.3g} | {'yes' if value <= limit else 'no'} |")
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, "python.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    with open(os.path.join(folder, "python.json"), "w") as f:
        json.dump(out, f, indent=1)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--count", type=int, default=10000, help="queries per path, and recomputes (default 10000)")
    ap.add_argument("--out", default=os.path.join(ROOT, "docs", "benchmark"), help="folder for python.md and .json")
    args = ap.parse_args()
    if not os.path.exists(CRANK):
        sys.exit(f"python_bench: {CRANK} not found (../shared/models beside the checkout)")
    out = run(args.count)
    write(out, args.out)
    print(open(os.path.join(args.out, "python.md")).read(), flush=True)


if __name__ == "__main__":
    main()
    os._exit(0)  # FreeCAD's modules do not always let the interpreter end by itself
