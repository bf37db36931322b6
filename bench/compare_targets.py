"""Ours and BRepExtrema on both targets: two runs of clearance_query_bench (Debian 12,
OCCT 7.6; Debian 13, OCCT 7.8, in tools/trixie.sh's tree), one table per case.

    python3 bench/compare_targets.py DEBIAN12.json DEBIAN13.json OUT.md

tools/trixie.sh bench runs both, alternating, and writes docs/benchmark/targets.md,
which bench/report.py appends to REPORT.md. BRepExtrema is the peer on each target:
its own OCCT's BRepExtrema_DistShapeShape, one thread.
"""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from report import finite, fmt_t, med, summarize  # noqa: E402


def main(first, second, out):
    import json
    runs = []
    for path in (first, second):
        with open(path) as f:
            runs.append(json.load(f))
    cases = [{c["name"]: c for c in r["cases"]} for r in runs]
    md = ["## Debian 12 (OCCT 7.6) and Debian 13 (OCCT 7.8)", "",
          "Written by `bash tools/trixie.sh bench` (`bench/compare_targets.py`): `clearance_query_bench --quick` "
          "built and run on each target on this machine, one after the "
          "other, nothing else running; each run's BRepExtrema is its own OCCT's `BRepExtrema_DistShapeShape` "
          "(one thread). Warm medians over placements; *agree* is the largest difference between the two "
          "targets' certified upper bounds over the case's first placement, relative to its size.", "",
          "| case | ours 7.6 | ours 7.8 | ratio | BRepExtrema 7.6 | BRepExtrema 7.8 | ratio | agree |",
          "|---|---|---|---|---|---|---|---|"]
    ours_ratios, peer_ratios = [], []
    for name in cases[0]:
        if name not in cases[1]:
            continue
        a, b = summarize(cases[0][name])[0], summarize(cases[1][name])[0]
        oa, ob = a.get("ours-cpu", {}).get("warm"), b.get("ours-cpu", {}).get("warm")
        pa, pb = a.get("brepextrema", {}).get("warm"), b.get("brepextrema", {}).get("warm")
        va, vb = a.get("ours-cpu", {}).get("value"), b.get("ours-cpu", {}).get("value")
        ratio = f"{ob / oa:.2f}" if finite(oa) and finite(ob) and oa > 0 else "-"
        peer = f"{pb / pa:.2f}" if finite(pa) and finite(pb) and pa > 0 else "-"
        if ratio != "-":
            ours_ratios.append(ob / oa)
        if peer != "-":
            peer_ratios.append(pb / pa)
        agree = f"{abs(va - vb) / cases[0][name]['size']:.1g}" if finite(va) and finite(vb) else "-"
        md.append(f"| {name} | {fmt_t(oa)} | {fmt_t(ob)} | {ratio} | {fmt_t(pa)} | {fmt_t(pb)} | {peer} | {agree} |")
    md += ["", f"Median ratio 7.8 / 7.6: ours {med(ours_ratios):.2f}, BRepExtrema {med(peer_ratios):.2f} "
           f"(over {len(ours_ratios)} and {len(peer_ratios)} cases).", ""]
    with open(out, "w") as f:
        f.write("\n".join(md) + "\n")
    print(f"wrote {out}")


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(*sys.argv[1:])
