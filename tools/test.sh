#!/usr/bin/env bash
# Every test suite: C++ (CTest), Python under freecadcmd and /usr/bin/python3,
# the GUI under Xvfb, and the .deb package. Installs what is missing and builds first.
# Then the same suites on the second target, Debian 13 with FreeCAD 1.0, in a cached
# chroot tree (tools/trixie.sh runs this script inside it with CLEARANCE_TARGET=trixie).
# Ends with one line "total: N passed, M failed"; exits non-zero on any failure.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

# debian12: this machine's Debian, every suite, then the trixie target. trixie: inside the
# tree, every suite but the sanitizer builds (the same code, and an hour more on 2 cores).
TARGET=${CLEARANCE_TARGET:-debian12}
# Which of the two targets the host run covers; both unless told (a developer's shortcut).
TARGETS=${CLEARANCE_TARGETS:-debian12,trixie}

ensure_packages
build
install_addon

ARTIFACTS=$BUILD/test-artifacts
rm -rf "$ARTIFACTS"
mkdir -p "$ARTIFACTS"
passed=0
failed=0
suite_failed=()

# Adds the counts from a suite's closing line 'LABEL: N passed, M failed'.
count() {
  local line=$1 name=$2
  local p f
  p=$(sed -n 's/.* \([0-9]\+\) passed.*/\1/p' <<<"$line" | tail -1)
  f=$(sed -n 's/.* \([0-9]\+\) failed.*/\1/p' <<<"$line" | tail -1)
  if [ -z "$p" ]; then
    echo "!! $name printed no result line"
    failed=$((failed + 1)); suite_failed+=("$name"); return
  fi
  passed=$((passed + p)); failed=$((failed + ${f:-0}))
  [ "${f:-0}" -eq 0 ] || suite_failed+=("$name")
}

# Adds the counts of a CTest log's summary line.
count_ctest() {
  local log=$1 name=$2 line total bad
  line=$(grep -E "tests passed, [0-9]+ tests failed out of [0-9]+" "$log" | tail -1 || true)
  if [ -z "$line" ]; then count "" "$name"; return; fi
  total=$(sed -E 's/.*out of ([0-9]+).*/\1/' <<<"$line")
  bad=$(sed -E 's/.* ([0-9]+) tests failed.*/\1/' <<<"$line")
  count "$name: $((total - bad)) passed, $bad failed" "$name"
}

step "C++ tests (CTest)"
set +e
ctest --test-dir "$BUILD" --output-on-failure -j "$(nproc)" 2>&1 | tee "$ARTIFACTS/ctest.log"
set -e
count_ctest "$ARTIFACTS/ctest.log" "c++"

# The same C++ tests built with AddressSanitizer and UndefinedBehaviorSanitizer
# (any report fails the test). Leak checking is off: OCCT's and PoCL's
# process-lifetime caches would drown it. The ../shared model sweeps and the
# 51-placement oracle suite run the same code as the other tests on more data and
# take tens of minutes under the sanitizers: left out here.
if [ "$TARGET" = debian12 ]; then
step "C++ tests under ASan + UBSan ($BUILD-sanitize)"
SAN=$BUILD-sanitize
[ -f "$SAN/CMakeCache.txt" ] || cmake -S "$ROOT" -B "$SAN" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCLEARANCE_SANITIZE=ON -DCLEARANCE_BUILD_PYTHON=OFF -DCLEARANCE_BUILD_BENCH=OFF > "$ARTIFACTS/sanitize-configure.log"
set +e
cmake --build "$SAN" -j "$(nproc)" > "$ARTIFACTS/sanitize-build.log" 2>&1 || tail -30 "$ARTIFACTS/sanitize-build.log"
ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$SAN" --output-on-failure -j "$(nproc)" -E "SharedModels|SharedSolidPairs|BundledSolidsAgainstMovedCopies" 2>&1 \
  | tee "$ARTIFACTS/ctest-sanitize.log"
set -e
count_ctest "$ARTIFACTS/ctest-sanitize.log" "c++ (sanitizers)"

# Queries from many threads on shared bodies (clearance-check --jobs) under
# ThreadSanitizer: the concurrency tests only, on the CPU backend (PoCL's and
# OCCT's own code is not instrumented; the rest of the suite is single-threaded
# per query and runs under ASan above).
step "C++ concurrency tests under TSan ($BUILD-tsan)"
TSAN=$BUILD-tsan
[ -f "$TSAN/CMakeCache.txt" ] || cmake -S "$ROOT" -B "$TSAN" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCLEARANCE_SANITIZE_THREAD=ON -DCLEARANCE_BUILD_PYTHON=OFF -DCLEARANCE_BUILD_BENCH=OFF > "$ARTIFACTS/tsan-configure.log"
set +e
cmake --build "$TSAN" --target clearance_tests -j "$(nproc)" > "$ARTIFACTS/tsan-build.log" 2>&1 || tail -30 "$ARTIFACTS/tsan-build.log"
CLEARANCE_TSAN=1 TSAN_OPTIONS=halt_on_error=1 ctest --test-dir "$TSAN" --output-on-failure -R "^Concurrency\\." 2>&1 \
  | tee "$ARTIFACTS/ctest-tsan.log"
set -e
count_ctest "$ARTIFACTS/ctest-tsan.log" "c++ (thread sanitizer)"
fi

# Python suites run from a scratch folder so that nothing in the checkout shadows the installed package.
step "Python tests under freecadcmd"
set +e
(cd "$ARTIFACTS" && CLEARANCE_SUITE_LABEL=freecadcmd CLEARANCE_TEST_DATA="$ROOT/tests/data" \
  timeout 600 freecadcmd "$ROOT/tests/python/run.py") 2>&1 | tee "$ARTIFACTS/python-freecadcmd.log"
count "$(grep -E '^freecadcmd: ' "$ARTIFACTS/python-freecadcmd.log" | tail -1)" "python (freecadcmd)"

step "Python tests under /usr/bin/python3"
(cd "$ARTIFACTS" && CLEARANCE_SUITE_LABEL=python3 CLEARANCE_TEST_DATA="$ROOT/tests/data" \
  timeout 600 "$PYTHON" "$ROOT/tests/python/run.py") 2>&1 | tee "$ARTIFACTS/python3.log"
count "$(grep -E '^python3: ' "$ARTIFACTS/python3.log" | tail -1)" "python (/usr/bin/python3)"

step "GUI tests under Xvfb"
(cd "$ARTIFACTS" && QTWEBENGINE_DISABLE_SANDBOX=1 CLEARANCE_GUI_OUT="$ARTIFACTS" CLEARANCE_SOURCE="$ROOT" \
  timeout 300 xvfb-run -a -s "-screen 0 1280x1024x24" freecad "$ROOT/tests/gui/test_workbench.py") \
  > "$ARTIFACTS/gui.log" 2>&1
set -e
if [ -f "$ARTIFACTS/gui-result.txt" ]; then cat "$ARTIFACTS/gui-result.txt"; else tail -20 "$ARTIFACTS/gui.log"; fi
count "$(grep -E '^gui: ' "$ARTIFACTS/gui-result.txt" 2>/dev/null | tail -1)" "gui"
echo "screenshots: $ARTIFACTS/gui-workbench.png $ARTIFACTS/gui-view.png"

step "The freecad-clearance .deb (build, contents, install with an empty user folder, removal)"
set +e
bash "$ROOT/tests/package/check_deb.sh" "$BUILD" 2>&1 | tee "$ARTIFACTS/package.log"
set -e
count "$(grep -E '^package: ' "$ARTIFACTS/package.log" | tail -1)" "package"

# The second target: the tree is made (or taken from its cache), then this script runs in it.
# Where the tree cannot be made, that is a failure with its reason, never a silent pass.
if [ "$TARGET" = debian12 ]; then
  if [[ ",$TARGETS," == *,trixie,* ]]; then
    step "Debian 13 with FreeCAD 1.0 (tools/trixie.sh test)"
    set +e
    bash "$ROOT/tools/trixie.sh" test 2>&1 | tee "$ARTIFACTS/trixie.log"
    set -e
    count "$(grep -E '^total: ' "$ARTIFACTS/trixie.log" | tail -1)" "debian 13 (freecad 1.0)"
  else
    echo "!! CLEARANCE_TARGETS=$TARGETS: the Debian 13 target was not run"
  fi
fi

echo
if [ ${#suite_failed[@]} -gt 0 ]; then echo "failing suites: ${suite_failed[*]}"; fi
echo "total: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
