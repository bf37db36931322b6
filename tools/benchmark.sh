#!/usr/bin/env bash
# The benchmark: ours (CPU backend and OpenCL) side by side with BRepExtrema
# (one thread and multi-threaded) and FCL (two tessellations) in one run, and
# issue 29's unseen solids against FCL in another, then the report:
# docs/benchmark/REPORT.md with its plots. Installs and builds first, like the
# main job. About 12 minutes on 2 cores. `--quick`: fewer placements (a smoke
# run, about 3 minutes).
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

ensure_packages
build

OUT=$ROOT/docs/benchmark
mkdir -p "$OUT" "$BUILD/bench"
step "Compute layer: arithmetic peak, box-pair throughput, preparation per stage"
"$BUILD/bench/clearance_bench" --repeats 3 | tee "$BUILD/bench/compute.txt"
step "Queries: ours, BRepExtrema, FCL on the paper's surfaces, solid pairs, a moving part"
"$BUILD/bench/clearance_query_bench" --json "$BUILD/bench/queries.json" "$@"
step "Unseen solids against FCL, and two moving parts (issue 29's targets)"
"$BUILD/bench/clearance_query_bench" --unseen --json "$BUILD/bench/unseen.json" "$@"
"$PYTHON" "$ROOT/bench/unseen_report.py" "$BUILD/bench/unseen.json" "$OUT/unseen.md"
step "Report"
"$PYTHON" "$ROOT/bench/report.py" "$BUILD/bench/queries.json" "$BUILD/bench/compute.txt" "$OUT"
echo "report: $OUT/REPORT.md"
