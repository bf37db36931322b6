# Shared by tools/main-job.sh and tools/test.sh: packages, build, install.
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=${CLEARANCE_BUILD_DIR:-$ROOT/build}
MOD_DIR=$HOME/.local/share/FreeCAD/Mod/Clearance   # where FreeCAD loads user addons from
PYTHON=/usr/bin/python3   # FreeCAD's interpreter; the PATH's python3 may be another one

# Every Debian package the build, the tests and the job use.
PACKAGES=(
  freecad freecad-python3                       # FreeCAD 0.20 on Debian 12, 1.0 on Debian 13 (GUI, freecadcmd)
  libocct-foundation-dev libocct-modeling-data-dev libocct-modeling-algorithms-dev
  libocct-data-exchange-dev libocct-ocaf-dev libtbb-dev   # OCCT 7.6 (7.8 on Debian 13); its CMake targets name libtbb
  pocl-opencl-icd ocl-icd-opencl-dev opencl-headers opencl-clhpp-headers clinfo
  pybind11-dev python3-dev libgtest-dev
  cmake ninja-build g++ pkg-config
  xvfb xauth                                    # GUI tests and screenshots
  libfcl-dev python3-matplotlib                 # the benchmark's FCL peer; plots (benchmark, --report)
  libxml2-utils                                 # xmllint: the JUnit schema test
  dpkg-dev file                                 # dpkg-shlibdeps and file: the .deb's library dependencies (cpack)
  libfontconfig-dev                             # OCCT 7.8's CMake targets link -lfontconfig (Debian 13)
  python3-distributed                           # Dask: clearance-check --scheduler and its test cluster
)

step() { printf '\n==> %s\n' "$*"; }

ensure_packages() {
  local missing=() p
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -eq 0 ]; then
    step "Debian packages: all ${#PACKAGES[@]} present"
    return
  fi
  step "Installing ${#missing[@]} missing Debian packages: ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then
    echo "error: installing packages needs root; run as root or: sudo apt-get install ${missing[*]}" >&2
    exit 2
  fi
  apt-get update -q
  DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
}

build() {
  if [ ! -f "$BUILD/CMakeCache.txt" ]; then
    step "Configuring (Release) in $BUILD"
    cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE="$PYTHON"
  fi
  step "Building (incremental)"
  cmake --build "$BUILD" -j "$(nproc)"
}

install_addon() {
  step "Installing the workbench into $MOD_DIR"
  rm -rf "$MOD_DIR/clearance" "$MOD_DIR/clearance_tests"   # no stale modules from an older build
  cmake --install "$BUILD" --component addon --prefix "$MOD_DIR" >/dev/null
  # /usr/bin/python3 finds `import clearance` through a .pth file in its user site.
  local site
  site=$("$PYTHON" -m site --user-site)
  mkdir -p "$site"
  echo "$MOD_DIR" > "$site/clearance.pth"
  # The headless command, on PATH (root: /usr/local/bin; others: ~/.local/bin).
  local bin=/usr/local/bin
  [ -w "$bin" ] || { bin=$HOME/.local/bin; mkdir -p "$bin"; }
  cat > "$bin/clearance-check" <<SH
#!/bin/sh
# Installed by Clearance's tools/lib.sh: the headless clearance check.
exec $PYTHON -m clearance.cli "\$@"
SH
  chmod +x "$bin/clearance-check"
  echo "installed; /usr/bin/python3 sees it through $site/clearance.pth; clearance-check is in $bin"
}
