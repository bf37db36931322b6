"""Issue 29's targets on solids the benchmark's other cases do not tune for:
`clearance_query_bench --unseen` (ours on the CPU backend at relative tolerances 5e-5
and 1e-6, FCL on the fine tessellation, one-thread BRepExtrema, each placement in one
run) to docs/benchmark/unseen.md, which bench/report.py appends to REPORT.md.

    python3 bench/unseen_report.py build/bench/unseen.json docs/benchmark/unseen.md
"""

import json
import math
import statistics
import sys

LOOSE, TIGHT, FCL, BREP = "ours-cpu-5e-05", "ours-cpu", "fcl-fine", "brepextrema"


def fmt(s):
    if s is None or not math.isfinite(s):
        return "-"
    return f"{s * 1000:.3g} ms" if s < 1 else f"{s:.3g} s"


def runs(case):
    return {r["method"]: r for r in case["runs"]}


def ratios(cases, num, den):
    """Per placement: method num's warm time over method den's."""
    out = []
    for c in cases:
        r = runs(c)
        if num in r and den in r:
            for x, y in zip(r[num]["samples"], r[den]["samples"]):
                if x.get("warm") and y.get("warm"):
                    out.append(x["warm"] / y["warm"])
    return out


def main(path, out):
    data = json.load(open(path))
    solids = [c for c in data["cases"] if c["kind"] == "unseen"]
    moving = [c for c in data["cases"] if c["kind"] == "moving"]
    md = ["## Unseen solids against FCL (issue 29)", "",
          "Written by `clearance_query_bench --unseen` and `bench/unseen_report.py`; 2 cores, ours on the CPU "
          "backend, every method in one run on the same placements (three per solid, its copy moved). FCL 0.7 "
          "(OBBRSS) runs on a tessellation with linear deflection 1e-4 of the size (*FCL fine*, its error about "
          "5e-5 of the size); BRepExtrema is OCCT's `BRepExtrema_DistShapeShape`, one thread. Warm medians over "
          "the placements; *ratio* is FCL's time over ours per placement, median (worst).", "",
          "| case | ours 5e-5 | ours 1e-6 | FCL fine | FCL / ours 5e-5 | FCL / ours 1e-6 | BRepExtrema | "
          "BRepExtrema / ours 1e-6 | certified |",
          "|---|---|---|---|---|---|---|---|---|"]
    for c in solids:
        r = runs(c)
        cells = [c["name"]]
        for m in (LOOSE, TIGHT, FCL):
            cells.append(fmt(statistics.median(s["warm"] for s in r[m]["samples"])) if m in r else "-")
        for m in (LOOSE, TIGHT):
            x = ratios([c], FCL, m)
            cells.append(f"{statistics.median(x):.2f} ({min(x):.2f})" if x else "-")
        cells.append(fmt(statistics.median(s["warm"] for s in r[BREP]["samples"])) if BREP in r else "-")
        x = ratios([c], BREP, TIGHT)
        cells.append(f"{statistics.median(x):.0f}x" if x else "-")
        met = [s["reached"] for m in (LOOSE, TIGHT) for s in r[m]["samples"]]
        cells.append(f"{sum(met)}/{len(met)}")
        md.append("| " + " | ".join(cells) + " |")
    md += ["", "| moving part | ours 1e-6: updates/s | median | worst | certified | FCL fine: updates/s |",
           "|---|---|---|---|---|---|"]
    for c in moving:
        r = runs(c)
        w = [s["warm"] for s in r[TIGHT]["samples"]]
        f = [s["warm"] for s in r[FCL]["samples"]] if FCL in r else []
        md.append(f"| {c['name']} ({c['placements']} placements) | {1 / statistics.median(w):.0f} | "
                  f"{fmt(statistics.median(w))} | {fmt(max(w))} | "
                  f"{sum(s['reached'] for s in r[TIGHT]['samples'])}/{len(w)} | "
                  f"{f'{1 / statistics.median(f):.0f}' if f else '-'} |")

    def target(label, measured, goal, at_least=True):
        ok = measured is not None and (measured >= goal if at_least else measured <= goal)
        md.append(f"| {label} | {'-' if measured is None else f'{measured:.3g}'} | {'yes' if ok else 'no'} |")

    md += ["", "| target | measured | met |", "|---|---|---|"]
    loose, tight, brep = ratios(solids, FCL, LOOSE), ratios(solids, FCL, TIGHT), ratios(solids, BREP, TIGHT)
    target("FCL fine / ours at 5e-5, median over placements >= 1", statistics.median(loose) if loose else None, 1)
    target("FCL fine / ours at 1e-6, median >= 0.5", statistics.median(tight) if tight else None, 0.5)
    target("FCL fine / ours at 1e-6, worst placement >= 0.25", min(tight) if tight else None, 0.25)
    target("one-thread BRepExtrema / ours at 1e-6, median >= 300", statistics.median(brep) if brep else None, 300)
    for c in moving:
        w = [s["warm"] for s in runs(c)[TIGHT]["samples"]]
        target(f"{c['name']}: updates per second >= 1000", 1 / statistics.median(w), 1000)
        target(f"{c['name']}: worst update (ms) <= 5", 1000 * max(w), 5, at_least=False)
    cold = []
    for c in solids:
        r = runs(c)
        if TIGHT in r and FCL in r:
            cold.append(r[FCL]["setup"] / r[TIGHT]["cold"])
    target("cold: FCL's meshing and BVH build over our preparation and first query, worst >= 1",
           min(cold) if cold else None, 1)
    certified = [s["reached"] for c in solids + moving for m in (LOOSE, TIGHT) if m in runs(c)
                 for s in runs(c)[m]["samples"]]
    md.append(f"| every query certified to its tolerance | {sum(certified)}/{len(certified)} | "
              f"{'yes' if all(certified) else 'no'} |")
    open(out, "w").write("\n".join(md) + "\n")
    print("\n".join(md))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
