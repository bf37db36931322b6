#!/usr/bin/env bash
# The main job: install what is missing, build, install the workbench, and run
# it on the bundled models (and on ../shared/models when it is there).
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

ensure_packages
build
install_addon

step "Clearance on the bundled models"
"$PYTHON" "$ROOT/tools/describe_models.py" --faces "$ROOT"/tests/data/*.{stp,STEP,iges}
if [ -d "$ROOT/../shared/models" ]; then
  step "Conversion accuracy on ../shared/models"
  "$PYTHON" "$ROOT/tools/describe_models.py" --root "$ROOT/../shared/models" \
    $(find "$ROOT/../shared/models" -type f \( -iname '*.step' -o -iname '*.stp' -o -iname '*.iges' -o -iname '*.igs' -o -iname '*.brep' \) | sort)
fi
