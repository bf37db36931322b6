#!/usr/bin/env bash
# Fuzzing, bounded in time, outside CI's default path: builds the libFuzzer
# targets with clang, ASan and UBSan in build-fuzz/, and runs each for
# SECONDS (default 300) starting from fuzz/seeds/ and the corpus of earlier
# runs. It runs in fork mode, so a finding is recorded and the run goes on.
# Inputs that crash, leak, hang or run out of memory are copied to
# fuzz/regressions/TARGET/ for triage; CTest replays that folder from then on
# (fuzz_regressions_*), so a finding left with another project (an OCCT bug)
# goes to fuzz/occt-findings/ instead.
#   bash tools/fuzz.sh [SECONDS] [query|brep|shapes|all] [WORKERS]
# Long runs beside other work: nice -n 19 bash tools/fuzz.sh 7200 query 1
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
SECONDS_EACH=${1:-300}
TARGETS=${2:-all}
[ "$TARGETS" = all ] || [ "$TARGETS" = both ] && TARGETS="query brep shapes"
WORKERS=${3:-2}
ensure_packages
if ! command -v clang++ >/dev/null; then
  step "Installing clang for libFuzzer"
  DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends clang
fi
FUZZ=$ROOT/build-fuzz
[ -f "$FUZZ/CMakeCache.txt" ] || CC=clang CXX=clang++ cmake -S "$ROOT" -B "$FUZZ" -G Ninja \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCLEARANCE_FUZZ=ON -DCLEARANCE_SANITIZE=ON \
  -DCLEARANCE_BUILD_PYTHON=OFF -DCLEARANCE_BUILD_BENCH=OFF
cmake --build "$FUZZ" -j "$(nproc)" --target fuzz_query fuzz_brep fuzz_shapes
for target in $TARGETS; do
  step "fuzz_$target for ${SECONDS_EACH}s"
  work=$FUZZ/corpus-$target
  mkdir -p "$work" "$FUZZ/artifacts-$target"
  touch "$FUZZ/run-start-$target"  # findings of this run are the artifacts newer than this
  set +e
  # Fork mode keeps its temporary files in the working folder: the build folder.
  (cd "$FUZZ" && ASAN_OPTIONS=detect_leaks=0 "$FUZZ/fuzz/fuzz_$target" "$work" "$ROOT/fuzz/seeds/$target" \
    -max_total_time="$SECONDS_EACH" -fork="$WORKERS" -ignore_crashes=1 -ignore_ooms=1 -ignore_timeouts=1 \
    -timeout=60 -rss_limit_mb=4096 -max_len=4096 \
    -artifact_prefix="$FUZZ/artifacts-$target/" > "$FUZZ/fuzz-$target.log" 2>&1)
  set -e
  grep -hE "^#[0-9]+" "$FUZZ/fuzz-$target.log" 2>/dev/null | tail -1 || true
  new=$(find "$FUZZ/artifacts-$target" -type f -newer "$FUZZ/run-start-$target" \
        \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \))
  echo "fuzz_$target: $(echo -n "$new" | grep -c . || true) findings"
  if [ -n "$new" ]; then
    # shellcheck disable=SC2086
    cp $new "$ROOT/fuzz/regressions/$target/"
    echo "copied to fuzz/regressions/$target/: replay with $FUZZ/fuzz/fuzz_${target}_replay FILE"
  fi
done
