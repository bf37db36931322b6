"""Assembly benchmark: clearance-check on generated assemblies of N parts.

Each cell of a grid holds one part, its neighbours 0.2 to 2 mm away: plates
with a drilled hole and a pin 0.1 to 0.6 mm smaller in it, boxes, cylinders,
balls. Every assembly is written as an FCStd document and checked headless
with `clearance-check ASSEMBLY --min-clearance 1.0`, as a CI job would; the
time includes reading the file. Prints one line per size and, with --json, the
rows for the report.

    /usr/bin/python3 bench/assembly_bench.py 100 1000 [--jobs 1,2] [--dask-workers 2] [--json OUT]
"""

import argparse
import json
import os
import random
import resource
import subprocess
import sys
import tempfile
import time

sys.path.append("/usr/lib/freecad/lib")


def build(n, path, seed=1):
    """An FCStd document of about n parts on a grid (a plate and its pin count as two)."""
    import FreeCAD
    import Part
    V = FreeCAD.Vector
    rng = random.Random(seed)
    doc = FreeCAD.newDocument("Assembly")
    side = 12.0  # each part fits in 10 mm; gaps of 0.2 .. 2 mm between cells
    count, k = 0, 0
    cols = max(1, int(round(n ** 0.5)))
    while count < n:
        x, y = (k % cols) * side, (k // cols) * side
        z = rng.uniform(0, 1.8)  # lifts cells against each other: gaps 0.2 .. 2
        kind = k % 4
        if kind == 0 and count + 2 <= n:  # a plate with a hole, and its pin
            hole = rng.uniform(2.0, 3.0)
            plate = Part.makeBox(10 - rng.uniform(0, 0.3), 10, 3, V(x, y, z)).cut(
                Part.makeCylinder(hole, 3, V(x + 5, y + 5, z)))
            doc.addObject("Part::Feature", f"Plate{k}").Shape = plate
            pin = Part.makeCylinder(hole - rng.uniform(0.1, 0.6), 8, V(x + 5, y + 5, z - 2))
            doc.addObject("Part::Feature", f"Pin{k}").Shape = pin
            count += 2
        elif kind == 1:
            doc.addObject("Part::Feature", f"Box{k}").Shape = Part.makeBox(9.5, 9.5, 6, V(x, y, z))
            count += 1
        elif kind == 2:
            doc.addObject("Part::Feature", f"Cylinder{k}").Shape = Part.makeCylinder(4.8, 7, V(x + 5, y + 5, z))
            count += 1
        else:
            doc.addObject("Part::Feature", f"Ball{k}").Shape = Part.makeSphere(4.7, V(x + 5, y + 5, z + 5))
            count += 1
        k += 1
    doc.recompute()
    doc.saveAs(path)
    FreeCAD.closeDocument(doc.Name)
    return count


def check(path, minimum, jobs, scheduler=None):
    """clearance-check on the document: its row, or None on an error (printed)."""
    t0 = time.perf_counter()
    extra = ["--scheduler", scheduler] if scheduler else []
    p = subprocess.run([sys.executable, "-m", "clearance.cli", path, "--json", "--progress", "never",
                        "--min-clearance", str(minimum), "--jobs", jobs] + extra, capture_output=True, text=True)
    seconds = time.perf_counter() - t0
    if p.returncode == 2:
        print(p.stderr, file=sys.stderr)
        return None
    data = json.loads(p.stdout)
    return {"jobs": int(jobs), "scheduler": bool(scheduler), "pairs": len(data["pairs"]) + data["passed_on_boxes"],
            "answers": sorted((r["a"], r["b"], r["status"], r["lower"], r["upper"]) for r in data["pairs"]),
            "measured": sum(1 for r in data["pairs"] if r["measured"]), "failed": data["failed"], "seconds": seconds,
            # the largest child so far: this run's unless an earlier one was larger
            "peak_mib": resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024.0,
            "query_seconds": sum(r["seconds"] for r in data["pairs"]),
            "stages": data.get("stage_seconds", {}), "mib_per_part": data.get("prepared_mib_per_shape")}


def naive(path):
    """OCCT's distToShape over every pair of the document's parts, uncertified: (seconds, failing at 1 mm)."""
    import FreeCAD
    import Part
    doc = FreeCAD.openDocument(path)
    try:
        t0 = time.perf_counter()
        shapes = [Part.getShape(o) for o in doc.Objects if o.TypeId == "Part::Feature"]
        below = sum(1 for i in range(len(shapes)) for j in range(i + 1, len(shapes))
                    if shapes[i].distToShape(shapes[j])[0] < 1.0)
        return time.perf_counter() - t0, below
    finally:
        FreeCAD.closeDocument(doc.Name)


def plot(rows, path):
    """Seconds end to end and pairs measured against parts, log-log, per --jobs."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.5), dpi=100)
    local = [r for r in rows if "jobs" in r and not r.get("scheduler")]
    for jobs in sorted({r["jobs"] for r in local}):
        pts = sorted((r["parts"], r["seconds"]) for r in local if r["jobs"] == jobs)
        ax.loglog(*zip(*pts), "o-", label=f"clearance-check --jobs {jobs}, seconds")
    dask = sorted((r["parts"], r["seconds"]) for r in rows if r.get("scheduler"))
    if dask:
        ax.loglog(*zip(*dask), "s--", label="on a 2-worker Dask cluster, seconds")
    pts = sorted({(r["parts"], r["measured"]) for r in local})
    ax.loglog(*zip(*pts), "^:", color="grey", label="pairs measured (left by the broadphase)")
    pairs = sorted({(r["parts"], r["pairs"]) for r in local})
    ax.loglog(*zip(*pairs), "x:", color="lightgrey", label="pairs in all")
    ax.set_xlabel("parts")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title("Assembly check: time grows with the near pairs, not with all pairs")
    fig.tight_layout()
    fig.savefig(path)


class LocalCluster:
    """A Dask scheduler and `workers` worker processes (one thread each) on loopback."""

    def __init__(self, workers):
        import socket
        from distributed import Client
        with socket.socket() as s:
            s.bind(("127.0.0.1", 0))
            port = s.getsockname()[1]
        self.address = f"tcp://127.0.0.1:{port}"
        quiet = {"stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL}
        self.processes = [subprocess.Popen(["dask-scheduler", "--host", "127.0.0.1", "--port", str(port),
                                            "--no-dashboard"], **quiet)]
        self.processes += [subprocess.Popen(["dask-worker", self.address, "--nthreads", "1", "--memory-limit", "4GB",
                                             "--no-dashboard"], **quiet) for _ in range(workers)]
        self.client = Client(self.address, timeout=60)
        self.client.wait_for_workers(workers, timeout=120)

    def peak_mib(self):
        """The largest worker's peak resident memory."""
        import resource as r
        return max(self.client.run(lambda: r.getrusage(r.RUSAGE_SELF).ru_maxrss / 1024.0).values())

    def close(self):
        self.client.close()
        for p in self.processes:
            p.terminate()
            p.wait(timeout=30)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("sizes", nargs="*", type=int, default=[100, 1000])
    ap.add_argument("--json", default=None)
    ap.add_argument("--min-clearance", type=float, default=1.0)
    ap.add_argument("--jobs", default="1", help="clearance-check --jobs; several, comma-separated, run side by side")
    ap.add_argument("--plot", default=None, help="a PNG of time and measured pairs against the number of parts")
    ap.add_argument("--with", dest="earlier", action="append", default=[], metavar="JSON",
                    help="rows of an earlier run (its --json) to plot and write with these (a 10,000-part run)")
    ap.add_argument("--naive", action="store_true", help="also time a distToShape loop over every pair (100 parts: minutes)")
    ap.add_argument("--dask-workers", type=int, default=0,
                    help="also check on a local Dask cluster of that many worker processes, against the first --jobs run")
    args = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for n in args.sizes:
            path = os.path.join(tmp, f"asm{n}.FCStd")
            parts = build(n, path)
            for jobs in args.jobs.split(","):
                row = check(path, args.min_clearance, jobs)
                if row is None:
                    return 2
                row["parts"] = parts
                rows.append(row)
                print(f"{parts:6d} parts {row['pairs']:8d} pairs {row['measured']:6d} measured {row['failed']:5d} "
                      f"failing  --jobs {jobs}: {row['seconds']:8.1f} s end to end, peak {row['peak_mib']:.0f} MiB", flush=True)
                st = row["stages"]
                print(f"         stages: reading {st.get('read', 0):.1f} s, broadphase {st.get('broadphase', 0):.2f} s, "
                      f"pairs {st.get('pairs', 0):.1f} s (of which preparing {st.get('prepare_cpu', 0):.1f} s of CPU, "
                      f"queries {row['query_seconds'] - st.get('prepare_cpu', 0):.1f} s), "
                      f"{row['mib_per_part'] or 0:.2f} MiB per prepared part", flush=True)
            if args.naive:
                seconds, below = naive(path)
                rows.append({"parts": parts, "naive_distToShape_seconds": seconds, "naive_below_minimum": below})
                print(f"{parts:6d} parts  distToShape on every pair (uncertified): {seconds:8.1f} s, {below} below "
                      f"{args.min_clearance:g}", flush=True)
            if args.dask_workers:
                cluster = LocalCluster(args.dask_workers)
                try:
                    row = check(path, args.min_clearance, "1", cluster.address)
                    if row is None:
                        return 2
                    row.update(parts=parts, workers=args.dask_workers, worker_peak_mib=cluster.peak_mib())
                finally:
                    cluster.close()
                same = row["answers"] == rows[-1]["answers"]
                row["same_as_local"] = same
                rows.append(row)
                print(f"{parts:6d} parts {row['pairs']:8d} pairs {row['measured']:6d} measured {row['failed']:5d} "
                      f"failing  Dask, {args.dask_workers} workers: {row['seconds']:8.1f} s end to end, worker peak "
                      f"{row['worker_peak_mib']:.0f} MiB, answers {'identical to' if same else 'DIFFERENT from'} the "
                      f"local run", flush=True)
    for path in args.earlier:
        with open(path) as f:
            rows += json.load(f)
    if args.plot:
        plot(rows, args.plot)
    if args.json:
        with open(args.json, "w") as f:
            json.dump([{k: v for k, v in r.items() if k != "answers"} for r in rows], f, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
