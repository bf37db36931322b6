#!/usr/bin/env bash
# The freecad-clearance .deb: built with cpack from the build folder, its file
# list and dependencies checked, then (as root) installed on this machine,
# used from freecadcmd, /usr/bin/python3 and /usr/bin/clearance-check with an
# empty user folder (so nothing of the user's own install is seen), and removed.
# Usage: tests/package/check_deb.sh BUILD_DIR. Ends with "package: N passed, M failed".
set -uo pipefail
BUILD=$1
passed=0
failed=0
check() {  # check NAME COMMAND...
  local name=$1; shift
  if "$@" > "$LOG" 2>&1; then passed=$((passed + 1)); echo "ok   $name"
  else failed=$((failed + 1)); echo "FAIL $name"; sed 's/^/     /' "$LOG" | tail -20; fi
}
WORK=$(mktemp -d)
LOG=$WORK/log
trap 'rm -rf "$WORK"' EXIT

rm -f "$BUILD"/package/freecad-clearance_*.deb
check "cpack builds the .deb" cpack --config "$BUILD/CPackConfig.cmake"
DEB=$(ls "$BUILD"/package/freecad-clearance_*.deb 2>/dev/null | head -1)
if [ -z "$DEB" ]; then echo "package: $passed passed, $((failed + 1)) failed"; exit 1; fi
dpkg-deb -c "$DEB" | awk '{print $6}' > "$WORK/files"
has_files() {
  local f
  for f in ./usr/bin/clearance-check ./usr/lib/python3/dist-packages/clearance.pth \
           ./usr/share/freecad/Mod/Clearance/Init.py ./usr/share/freecad/Mod/Clearance/InitGui.py \
           ./usr/share/freecad/Mod/Clearance/package.xml ./usr/share/freecad/Mod/Clearance/clearance/cli.py \
           ./usr/share/freecad/Mod/Clearance/clearance/viewproviders/clearance.py \
           ./usr/share/freecad/Mod/Clearance/Resources/icons/Clearance.svg; do
    grep -qxF "$f" "$WORK/files" || { echo "missing: $f"; return 1; }
  done
  grep -q '^./usr/share/freecad/Mod/Clearance/clearance/_core.*\.so$' "$WORK/files" || { echo "no _core module"; return 1; }
  ! grep -q "__pycache__\|/home/\|/root/" "$WORK/files" || { echo "stray files"; return 1; }
}
check "the .deb holds the workbench, the module, the command and the .pth" has_files
depends() {
  local d
  d=$(dpkg-deb -f "$DEB" Depends)
  echo "$d"
  # This system's Python and OCCT (3.11 and 7.6 on Debian 12, 3.13 and 7.8 on Debian 13).
  local py occt
  py=$(/usr/bin/python3 -c 'import sys; print(f"{sys.version_info[0]}.{sys.version_info[1] + 1}")')
  occt=$(dpkg-query -W -f='${Version}' libocct-foundation-dev | cut -d. -f1,2)
  for want in "freecad-python3" "python3 (<< $py)" "libocct-modeling-algorithms-$occt" "libocct-data-exchange-$occt"; do
    grep -qF "$want" <<<"$d" || { echo "Depends lacks $want"; return 1; }
  done
}
check "Depends names FreeCAD's Python, the interpreter the module is built for, OCCT" depends

if [ "$(id -u)" -ne 0 ] || dpkg-query -W -f='${Status}' freecad-clearance 2>/dev/null | grep -q "ok installed"; then
  echo "package: $passed passed, $failed failed (not root, or freecad-clearance already installed: install not tried)"
  [ "$failed" -eq 0 ]; exit
fi
trap 'dpkg -r freecad-clearance > /dev/null 2>&1; rm -rf "$WORK"' EXIT
check "dpkg installs it" dpkg -i "$DEB"
EMPTY=$WORK/home
mkdir -p "$EMPTY"
cat > "$WORK/boxes.py" <<'PY'
import sys
sys.path.append("/usr/lib/freecad/lib")
import FreeCAD, Part, clearance
assert clearance.__file__.startswith("/usr/share/freecad/Mod/Clearance/"), clearance.__file__
r = clearance.distance(Part.makeBox(1, 1, 1), Part.makeBox(1, 1, 1, FreeCAD.Vector(3, 0, 0)))
assert r.lower <= 2 <= r.upper and r.upper - r.lower < 1e-5, r
if hasattr(FreeCAD, "Metadata"):  # what the Addon Manager reads
    m = FreeCAD.Metadata("/usr/share/freecad/Mod/Clearance/package.xml")
    assert m.Name == "Clearance" and m.Content["workbench"][0].Classname == "ClearanceWorkbench", m.Name
    assert str(m.FreeCADMin).startswith("0.20"), m.FreeCADMin
print("distance", r.distance, clearance.__file__)
print("boxes: ok")  # freecadcmd exits 0 whatever happened: the line is the verdict
PY
boxes() {
  env HOME="$EMPTY" timeout 300 "$@" "$WORK/boxes.py" 2>&1 | tee "$WORK/boxes.out"
  grep -qx "boxes: ok" "$WORK/boxes.out"
}
check "freecadcmd imports the installed copy and measures (empty user folder)" boxes freecadcmd
check "/usr/bin/python3 imports the installed copy through its .pth" boxes /usr/bin/python3
cli() {
  env HOME="$EMPTY" /usr/bin/python3 -c "
import sys; sys.path.append('/usr/lib/freecad/lib')
import FreeCAD, Part
Part.makeBox(1, 1, 1).exportBrep('$WORK/a.brep'); Part.makeBox(1, 1, 1, FreeCAD.Vector(1.5, 0, 0)).exportBrep('$WORK/b.brep')"
  env HOME="$EMPTY" /usr/bin/clearance-check "$WORK/a.brep" "$WORK/b.brep" --all-distances | tee "$WORK/cli.out"
  grep -q "clear" "$WORK/cli.out" && grep -q " 0.5 " "$WORK/cli.out"
}
check "/usr/bin/clearance-check from the package" cli
removed() {
  dpkg -r freecad-clearance && [ ! -e /usr/share/freecad/Mod/Clearance ] && [ ! -e /usr/bin/clearance-check ] \
    && [ ! -e /usr/lib/python3/dist-packages/clearance.pth ]
}
check "dpkg removes every file" removed
echo "package: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
