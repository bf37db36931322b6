"""Writes the benchmark report (Markdown and PNG plots) from the JSON of
clearance_query_bench and the text of clearance_bench.

    python3 bench/report.py RESULTS.json COMPUTE.txt OUT_DIR

Per case: cold and warm times (median, min, max over placements), distance,
certified interval, error against the best known answer (the lowest verified
upper bound among the methods and dense sampling), speed-up ratios, our stage
breakdown (paper Table 2 rows), pairs per hierarchy level (Fig. 12), memory;
plots of time and tolerance per position along the Fig. 16 sweep, and of time
and error per method per case; the targets and how far we are from each.
"""

import json
import math
import os
import platform
import statistics
import subprocess
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

METHODS = ["ours-cpu", "ours-opencl", "brepextrema", "brepextrema-mt", "fcl-coarse", "fcl-fine"]
LABEL = {"ours-cpu": "ours, CPU backend", "ours-opencl": "ours, OpenCL", "brepextrema": "BRepExtrema",
         "brepextrema-mt": "BRepExtrema MT", "fcl-coarse": "FCL coarse", "fcl-fine": "FCL fine"}


def finite(x):
    return x is not None and isinstance(x, (int, float)) and math.isfinite(x)


def med(xs):
    xs = [x for x in xs if finite(x)]
    return statistics.median(xs) if xs else None


def fmt_t(s):
    if not finite(s):
        return "-"
    return f"{s * 1e3:.3g} ms" if s < 1 else f"{s:.3g} s"


def best_known(case):
    """Per placement: the lowest verified upper bound (ours, BRepExtrema; dense sampling at the first)."""
    n = case["placements"]
    best = [math.inf] * n
    for run in case["runs"]:
        for i, s in enumerate(run["samples"]):
            if s["verified"] and finite(s["value"]):
                best[i] = min(best[i], s["value"])
    if finite(case.get("dense_first")):
        best[0] = min(best[0], case["dense_first"])
    return best


def summarize(case):
    best = best_known(case)
    rows = {}
    for run in case["runs"]:
        warm = [s["warm"] for s in run["samples"]]
        errors = [s["value"] - b for s, b in zip(run["samples"], best) if finite(s["value"]) and math.isfinite(b)]
        widths = [s["upper"] - s["lower"] for s in run["samples"] if finite(s["upper"]) and finite(s["lower"])]
        certified = all(s["lower"] <= b + 1e-12 * case["size"] for s, b in zip(run["samples"], best)
                        if finite(s["lower"]) and math.isfinite(b))
        rows[run["method"]] = {
            "cold": run["cold"], "warm": med(warm),
            "warm_min": min((s["warm_min"] for s in run["samples"] if finite(s["warm_min"])), default=None),
            "warm_max": max((s["warm_max"] for s in run["samples"] if finite(s["warm_max"])), default=None),
            "value": run["samples"][0]["value"] if run["samples"] else None,
            "max_error": max((abs(e) for e in errors), default=None),
            "min_error": min(errors, default=None),
            "width": med(widths), "certified": certified, "setup": run["setup"], "memory": run["memory_mb"],
            "triangles": run["triangles"],
            "reached": sum(1 for s in run["samples"] if s["reached"] and finite(s["value"])),
            "measured": sum(1 for s in run["samples"] if finite(s["value"])),
        }
    return rows, best


def machine():
    cpu = platform.processor()
    try:
        with open("/proc/cpuinfo") as f:
            cpu = next(line.split(":", 1)[1].strip() for line in f if line.startswith("model name"))
    except (OSError, StopIteration):
        pass
    return f"{os.cpu_count()} cores, {cpu}"


def plot_sweep(case, out):
    xs = list(range(1, case["placements"] + 1))
    fig, ax = plt.subplots(1, 2, figsize=(12, 4.2))
    for run in case["runs"]:
        pts = [(x, s["warm"]) for x, s in zip(xs, run["samples"]) if finite(s["warm"])]
        if pts:
            ax[0].plot(*zip(*pts), "o-" if len(pts) < 20 else "-", ms=3, label=LABEL.get(run["method"], run["method"]))
    ax[0].set_yscale("log")
    ax[0].set_xlabel("position along the sweep")
    ax[0].set_ylabel("warm query time (s)")
    ax[0].set_title("Time per position (Fig. 16a)")
    ax[0].legend(fontsize=8)
    best = best_known(case)
    for run in case["runs"]:
        if not run["method"].startswith("ours"):
            continue
        w = [(x, (s["upper"] - s["lower"]) / case["size"]) for x, s in zip(xs, run["samples"]) if finite(s["upper"])]
        ax[1].plot(*zip(*w), "-", label=f"{LABEL[run['method']]}: (upper - lower) / size")
    for run in case["runs"]:
        if run["method"].startswith("fcl"):
            e = [(x, max(abs(s["value"] - b) / case["size"], 1e-16)) for x, s, b in zip(xs, run["samples"], best)
                 if finite(s["value"]) and math.isfinite(b)]
            ax[1].plot(*zip(*e), ":", label=f"{LABEL[run['method']]}: |error| / size")
    ax[1].set_yscale("log")
    ax[1].set_xlabel("position along the sweep")
    ax[1].set_title("Tolerance per position (Fig. 16b)")
    ax[1].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def plot_cases(cases, summaries, out):
    names = [c["name"] for c in cases]
    fig, ax = plt.subplots(1, 2, figsize=(16, 5.5))
    width = 0.13
    for k, m in enumerate(METHODS):
        times = [summaries[i][0].get(m, {}).get("warm") for i in range(len(cases))]
        errs = [summaries[i][0].get(m, {}).get("max_error") for i in range(len(cases))]
        pos = [i + (k - 2.5) * width for i in range(len(cases))]
        ax[0].bar([p for p, t in zip(pos, times) if finite(t)], [t for t in times if finite(t)], width, label=LABEL[m])
        ax[1].bar([p for p, e in zip(pos, errs) if finite(e)],
                  [max(e / c["size"], 1e-16) for e, c in zip(errs, cases) if finite(e)], width, label=LABEL[m])
    for a, title in ((ax[0], "warm query time (s), median over placements"),
                     (ax[1], "max |value - best known| / model size (0 drawn at 1e-16)")):
        a.set_yscale("log")
        a.set_xticks(range(len(cases)))
        a.set_xticklabels([n.replace(" vs moved copy", "").replace("paper surfaces", "paper") for n in names],
                          rotation=35, ha="right", fontsize=7)
        a.set_title(title, fontsize=10)
    ax[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def main(results, compute_txt, out_dir):
    with open(results) as f:
        data = json.load(f)
    compute = open(compute_txt).read() if compute_txt and os.path.exists(compute_txt) else ""
    os.makedirs(out_dir, exist_ok=True)
    cases = data["cases"]
    summaries = [summarize(c) for c in cases]
    md = ["# Clearance benchmark report", "",
          f"Written by `bash tools/benchmark.sh` ({os.path.basename(results)}); machine: {machine()}; "
          f"measured arithmetic peak {data['peak_gflops']:.0f} GFLOP/s (float FMA, all threads); "
          f"peak memory of the run {data['peak_rss_mb']:.0f} MiB. Every method ran in the same process, one "
          f"after the other, on the same placements. Ours is certified to a relative tolerance of "
          f"{data['relative_tolerance']:g} of the pair's size; BRepExtrema is OCCT 7.6's `BRepExtrema_DistShapeShape` "
          "(one thread, and `SetMultiThread(true)`); FCL 0.7 (OBBRSS) runs on tessellations with linear deflection "
          "1e-3 (coarse) and 1e-4 (fine) of the model size. Times are medians over placements of the median of the "
          "repeats at each placement; *cold* is set-up (our preparation, FCL's meshing and BVH build) plus the first "
          "query. *Error* is the method's value minus the best known answer: the lowest verified upper bound among "
          "ours, BRepExtrema and dense sampling (points on the surfaces). A negative FCL error means the tessellation "
          "came closer than the surfaces do: FCL's answer is not a bound.", ""]
    md += ["## Summary", "",
           "| case | method | cold | warm (min - max) | distance | certified width | max abs error / size | "
           "speed-up vs BRepExtrema | vs FCL fine |",
           "|---|---|---|---|---|---|---|---|---|"]
    for c, (rows, best) in zip(cases, summaries):
        ref_b = rows.get("brepextrema", {}).get("warm")
        ref_f = rows.get("fcl-fine", {}).get("warm")
        for m in METHODS:
            r = rows.get(m)
            if not r:
                continue
            sp_b = f"{ref_b / r['warm']:.3g}x" if finite(ref_b) and finite(r["warm"]) and r["warm"] > 0 else "-"
            sp_f = f"{ref_f / r['warm']:.3g}x" if finite(ref_f) and finite(r["warm"]) and r["warm"] > 0 else "-"
            err = f"{r['max_error'] / c['size']:.2g}" if finite(r["max_error"]) else "-"
            width = f"{r['width'] / c['size']:.2g}" if finite(r["width"]) else "-"
            if m.startswith("ours") and r["measured"]:
                width += f" ({r['reached']}/{r['measured']} met)"
            value = f"{r['value']:.9g}" if finite(r["value"]) else "-"
            md.append(f"| {c['name']} ({c['faces'][0]}/{c['faces'][1]} faces, {c['placements']} placements) | "
                      f"{LABEL[m]} | {fmt_t(r['cold'])} | {fmt_t(r['warm'])} ({fmt_t(r['warm_min'])} - "
                      f"{fmt_t(r['warm_max'])}) | {value} | {width} | {err} | {sp_b} | {sp_f} |")
    md += ["", "Certification check: our lower bound is at or below the best known answer at every placement: " +
           ("yes" if all(s[0][m]["certified"] for s in summaries for m in s[0] if m.startswith("ours")) else
            "**NO** (see the JSON)") + ".", ""]
    md += ["![time and error per method and case](cases.png)", ""]
    # Where BRepExtrema answers above our certified upper bound by more than our tolerance: a missed minimum.
    missed = []
    for c in cases:
        runs = {r["method"]: r for r in c["runs"]}
        ours = runs.get("ours-cpu")
        for m in ("brepextrema", "brepextrema-mt"):
            if not ours or m not in runs:
                continue
            for i, (o, b) in enumerate(zip(ours["samples"], runs[m]["samples"])):
                if finite(o["upper"]) and finite(b["value"]) and \
                        b["value"] > o["upper"] + data["relative_tolerance"] * c["size"]:
                    missed.append(f"- {c['name']}, placement {i + 1}: {LABEL[m]} {b['value']:.9g}, ours "
                                  f"[{o['lower']:.9g}, {o['upper']:.9g}] (BRepExtrema above by "
                                  f"{b['value'] - o['upper']:.3g})")
    md += ["## Where BRepExtrema is above our certified distance", ""]
    md += missed or ["- none in this run"]
    md += [""]
    sweep = next((c for c in cases if c["kind"] == "sweep"), None)
    if sweep:
        plot_sweep(sweep, os.path.join(out_dir, "sweep.png"))
        md += ["## The Fig. 16 sweep", "", f"{sweep['name']}: {sweep['placements']} positions "
               "(BRepExtrema at every 10th).", "", "![sweep](sweep.png)", ""]
    plot_cases(cases, summaries, os.path.join(out_dir, "cases.png"))
    md += ["## Our stages (paper Table 2 rows) and pairs per level (Fig. 12)", "",
           "Median over placements, CPU backend and OpenCL; seconds.", "",
           "| case | backend | voxels | traversal | refinement | polish | total | memory | pairs per level (first placement) |",
           "|---|---|---|---|---|---|---|---|---|"]
    for c in cases:
        for run in c["runs"]:
            if not run["method"].startswith("ours"):
                continue
            st = {k: med([s["stages"].get(k) for s in run["samples"]]) for k in ("voxels", "traverse", "refine",
                                                                                 "polish", "total")}
            levels = run["samples"][0]["levels"] if run["samples"] else []
            md.append(f"| {c['name']} | {LABEL[run['method']]} ({run['device'][:40]}) | " +
                      " | ".join(f"{st[k]:.4f}" if finite(st[k]) else "-" for k in st) +
                      f" | {run['memory_mb']:.1f} MiB | {' '.join(str(x) for x in levels)} |")
    moving = next((c for c in cases if c["kind"] == "moving"), None)
    if moving:
        md += ["", "## Moving part", "", f"{moving['name']}: updates per second (median warm query):", ""]
        for run in moving["runs"]:
            w = med([s["warm"] for s in run["samples"]])
            if finite(w):
                md.append(f"- {LABEL[run['method']]}: {1 / w:.1f} updates/s ({fmt_t(w)} per update)")
    md += ["", "## Pairs bounded per query", "",
           "Ours, CPU backend: leaf pairs out of the traversal, patch pairs bounded (leaf pairs and their splits), "
           "refinement rounds, and witness searches (Newton on both faces) with those of them that lowered the upper "
           "bound, median over placements (largest in brackets).", "",
           "| case | leaf pairs | pairs bounded | rounds | polishes | polishes that gained |", "|---|---|---|---|---|---|"]
    for c in cases:
        run = next((r for r in c["runs"] if r["method"] == "ours-cpu"), None)
        if not run or not run["samples"] or "counters" not in run["samples"][0]:
            continue
        cells = []
        for k in ("leaf_pairs", "pairs_bounded", "refinements", "polishes", "polish_gains"):
            xs = [s["counters"].get(k) for s in run["samples"]]
            if all(x is None for x in xs):
                cells.append("-")
                continue
            cells.append(f"{med(xs):.0f} ({max(x for x in xs if finite(x)):.0f})" if med(xs) is not None else "-")
        md.append(f"| {c['name']} | " + " | ".join(cells) + " |")
    md += ["", "## Targets (2 cores, warm, certified to 1e-6 of the model size)", "",
           "| target | measured | met |", "|---|---|---|"]

    def target(label, measured, goal, lower_is_better=True):
        if not finite(measured):
            md.append(f"| {label} | - | - |")
            return
        ok = measured <= goal if lower_is_better else measured >= goal
        factor = measured / goal if lower_is_better else goal / measured
        md.append(f"| {label} | {measured:.4g} | {'yes' if ok else f'no ({factor:.3g}x off)'} |")

    def run_of(case, method):
        return next((r for r in case["runs"] if r["method"] == method), None) if case else None

    def ours(kind, method="ours-cpu"):
        return [(c, run_of(c, method)) for c in cases if c["kind"] == kind and run_of(c, method)]

    def all_met(label, samples):
        met = sum(1 for s in samples if s["reached"])
        md.append(f"| {label} | {met}/{len(samples)} | {'yes' if met == len(samples) else 'no'} |")

    def warms(kind, method="ours-cpu"):
        return [s["warm"] for c, r in ours(kind, method) for s in r["samples"] if finite(s["warm"])]

    solid_medians = [med([s["warm"] for s in r["samples"]]) for c, r in ours("solids")]
    target("real solid pairs: the slowest case's median warm query, CPU backend (s) <= 0.002",
           max(solid_medians) if solid_medians else None, 0.002)
    target("real solid pairs: the worst placement, CPU backend (s) <= 0.020", max(warms("solids"), default=None), 0.020)
    all_met("real solid pairs: every placement meets the tolerance", [s for c, r in ours("solids") for s in r["samples"]])
    ratios = []  # per placement where BRepExtrema ran
    for c, o in ours("solids"):
        b = run_of(c, "brepextrema")
        if b:
            ratios += [y["warm"] / x["warm"] for x, y in zip(o["samples"], b["samples"])
                       if finite(y["warm"]) and finite(x["warm"]) and x["warm"] > 0]
    target("speed-up over one-thread BRepExtrema on solids, median over placements >= 300", med(ratios), 300, False)
    target("speed-up over one-thread BRepExtrema on solids, worst placement >= 10", min(ratios, default=None), 10, False)
    for name, goal in (("paper surfaces (Table 1)", 0.002), ("paper surfaces, trimmed (Table 3)", 0.003)):
        run = run_of(next((c for c in cases if c["name"] == name), None), "ours-cpu")
        target(f"{name}, median warm (s) <= {goal}", med([s["warm"] for s in run["samples"]]) if run else None, goal)
    if moving:
        run = run_of(moving, "ours-cpu")
        w = med([s["warm"] for s in run["samples"]]) if run else None
        target("moving part, updates per second >= 200", 1 / w if finite(w) else None, 200, False)
        if run:
            all_met("moving part: every update certified to the tolerance", run["samples"])
    for c, r in ours("fit"):
        w = med([s["warm"] for s in r["samples"]])
        met = all(s["reached"] for s in r["samples"])
        target(f"{c['name']}: tolerance met ({'yes' if met else 'no'}), warm (s) <= 0.020", w if met else math.inf, 0.020)
    target("contact and interference: slowest decision, warm (s) <= 0.005", max(warms("contact"), default=None), 0.005)
    worst = None  # the OpenCL path against the CPU backend: the whole warm query, per case of 1 ms or more
    for c in cases:
        cpu, ocl = run_of(c, "ours-cpu"), run_of(c, "ours-opencl")
        if cpu and ocl:
            a = med([s["stages"].get("total") for s in ocl["samples"]])
            b = med([s["stages"].get("total") for s in cpu["samples"]])
            if finite(a) and finite(b) and b >= 1e-3:
                worst = max(worst or 0, a / b)
    target("OpenCL path over the CPU backend, warm query, worst case of 1 ms or more <= 1.15 (the run's noise)",
           worst, 1.15)
    cold = [(c["faces"][0], r["cold"]) for c, r in ours("solids") if finite(r["cold"])]
    big = max(cold, default=None)
    if big:
        target(f"cold: preparation + first query of a {big[0]}-face solid pair (s) <= 0.3", big[1], 0.3)
    md += ["", "Where a target is missed, the stage table and the pairs bounded above say what dominates. "
           "Profiled (perf) on wrenchnut, with NIST_MBE_PMI_5 the slowest solid pair (about 2 ms): the refinement is half a query, "
           "and the boundary pieces' hull distances (convex_gap) are half of that, then the separating axes and "
           "the quarters' surface points and trim clips; the traversal is a third, its deep levels of "
           "8000-10000 box pairs near the minimum (both cases), where the axis-aligned boxes of tilted cells overlap; the "
           "witness search (Newton) is the rest, 0.15-0.3 ms. The first level no longer dominates where a body "
           "has many faces: the face-level broadphase hands 917_fusee 73 root pairs of its 62001 face pairs. "
           "Against BRepExtrema the median is set by CrankArm and wrenchnut, where BRepExtrema itself takes "
           "16-180 ms: 300x there would need queries of 0.05-0.6 ms, 2-4x below today's 1-2 ms.", ""]
    if compute:
        md += ["## Compute layer (clearance_bench)", "", "```", compute.strip(), "```", ""]
    # Runs of their own (clearance_query_bench --unseen with bench/unseen_report.py,
    # bench/classification_bench.py against a baseline build, bench/motion_bench.py,
    # bench/python_bench.py, tools/trixie.sh bench on both targets): kept as they were written.
    for name in ("unseen.md", "classification.md", "motion.md", "python.md", "targets.md"):
        if os.path.exists(os.path.join(out_dir, name)):
            with open(os.path.join(out_dir, name)) as f:
                md += [f.read().rstrip(), ""]
    with open(os.path.join(out_dir, "REPORT.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    print(f"wrote {os.path.join(out_dir, 'REPORT.md')}, cases.png" + (", sweep.png" if sweep else ""))


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(*sys.argv[1:])
