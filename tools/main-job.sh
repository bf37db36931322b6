#!/usr/bin/env bash
# The main job: install what is missing, build, install the workbench and the
# clearance-check command, run a clearance analysis of a demo assembly, and
# describe the bundled models (and ../shared/models when it is there).
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

ensure_packages
build
install_addon

step "Clearance analysis of the demo assembly (tools/make_demo_assembly.py)"
"$PYTHON" "$ROOT/tools/make_demo_assembly.py" "$BUILD/demo/assembly.FCStd"
set +e
"$PYTHON" -m clearance.cli "$BUILD/demo/assembly.FCStd"   # what clearance-check runs
code=$?
set -e
case $code in
  0) echo "every pair meets the minimum clearance" ;;
  1) echo "(exit 1: a pair interferes or is below the minimum clearance; the demo has one on purpose: the rod through the block)" ;;
  *) echo "clearance-check failed (exit $code)"; exit "$code" ;;
esac

# One line per model; CLEARANCE_FACES=1 lists every face as well.
step "What Clearance makes of the bundled models"
"$PYTHON" "$ROOT/tools/describe_models.py" ${CLEARANCE_FACES:+--faces} "$ROOT"/tests/data/*.{stp,STEP,iges}
if [ -d "$ROOT/../shared/models" ]; then
  step "Conversion accuracy on ../shared/models"
  "$PYTHON" "$ROOT/tools/describe_models.py" --root "$ROOT/../shared/models" \
    $(find "$ROOT/../shared/models" -type f \( -iname '*.step' -o -iname '*.stp' -o -iname '*.iges' -o -iname '*.igs' -o -iname '*.brep' \) | sort)
fi
