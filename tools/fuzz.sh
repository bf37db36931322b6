#!/usr/bin/env bash
# Fuzzing, bounded in time, outside CI's default path: builds the libFuzzer
# targets with clang, ASan and UBSan in build-fuzz/, and runs each for
# SECONDS (default 300) on 2 jobs, starting from fuzz/seeds/. Inputs that
# crash or break an invariant are copied to fuzz/regressions/TARGET/, which
# CTest replays from then on (fuzz_regressions_*).
#   bash tools/fuzz.sh [SECONDS]
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
SECONDS_EACH=${1:-300}
ensure_packages
if ! command -v clang++ >/dev/null; then
  step "Installing clang for libFuzzer"
  DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends clang
fi
FUZZ=$ROOT/build-fuzz
[ -f "$FUZZ/CMakeCache.txt" ] || CC=clang CXX=clang++ cmake -S "$ROOT" -B "$FUZZ" -G Ninja \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCLEARANCE_FUZZ=ON -DCLEARANCE_SANITIZE=ON \
  -DCLEARANCE_BUILD_PYTHON=OFF -DCLEARANCE_BUILD_BENCH=OFF
cmake --build "$FUZZ" -j "$(nproc)" --target fuzz_query fuzz_brep
for target in query brep; do
  step "fuzz_$target for ${SECONDS_EACH}s"
  work=$FUZZ/corpus-$target
  mkdir -p "$work" "$FUZZ/artifacts-$target"
  set +e
  # -jobs writes its fuzz-N.log files into the working folder: the build folder.
  (cd "$FUZZ" && ASAN_OPTIONS=detect_leaks=0 "$FUZZ/fuzz/fuzz_$target" "$work" "$ROOT/fuzz/seeds/$target" \
    -max_total_time="$SECONDS_EACH" -jobs=2 -workers=2 -max_len=4096 \
    -artifact_prefix="$FUZZ/artifacts-$target/" > "$FUZZ/fuzz-$target.log" 2>&1)
  set -e
  grep -hE "^#[0-9]+.*DONE" "$FUZZ"/fuzz-*.log 2>/dev/null | tail -2 || true
  found=$(ls "$FUZZ/artifacts-$target" 2>/dev/null | grep -cE '^(crash|leak|timeout|oom)-' || true)
  echo "fuzz_$target: $found findings"
  if [ "$found" -gt 0 ]; then
    cp "$FUZZ/artifacts-$target"/{crash,leak,timeout,oom}-* "$ROOT/fuzz/regressions/$target/" 2>/dev/null || true
    echo "copied to fuzz/regressions/$target/: replay with $FUZZ/fuzz/fuzz_${target}_replay FILE"
  fi
done
