#!/usr/bin/env bash
# The second target: Debian 13 (trixie) with FreeCAD 1.0, OCCT 7.8 and Python 3.13, in a
# chroot tree made by mmdebstrap and cached outside the checkout.
#
#   bash tools/trixie.sh tree           make the tree (only when its package list changed)
#   bash tools/trixie.sh test           build in the tree and run its suites; ends "trixie: N passed, M failed"
#   bash tools/trixie.sh shell [CMD]    a shell (or CMD) in the tree, the checkout at /clearance/src
#   bash tools/trixie.sh bench          clearance_query_bench --quick on both targets, one after the
#                                       other: docs/benchmark/targets.md (ours and BRepExtrema 7.6 and 7.8)
#
# The tree lives in $CLEARANCE_TREE_CACHE (default /var/cache/clearance), named after a hash of
# its package list: a changed list makes a new tree, an unchanged one is reused.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

MIRROR=${CLEARANCE_TRIXIE_MIRROR:-http://deb.debian.org/debian}
CACHE=${CLEARANCE_TREE_CACHE:-/var/cache/clearance}

# Every package the build and the suites use in the tree: tools/lib.sh's list, whose names
# trixie keeps (OCCT 7.8 and FreeCAD 1.0 under the same package names).
TREE_PACKAGES=("${PACKAGES[@]}")
TREE_HASH=$(printf '%s\n' "${TREE_PACKAGES[@]}" | sort | sha256sum | cut -c1-12)
TREE=$CACHE/trixie-$TREE_HASH
INNER=/clearance            # where the checkout, ../shared and the build appear in the tree

make_tree() {
  if [ -f "$TREE/.clearance-tree-ok" ]; then
    step "Debian 13 tree: cached at $TREE"
    return
  fi
  [ "$(id -u)" -eq 0 ] || { echo "error: making the Debian 13 tree needs root (mmdebstrap, chroot)" >&2; exit 2; }
  command -v mmdebstrap >/dev/null || {
    step "Installing mmdebstrap"
    apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends mmdebstrap
  }
  if ! curl -fsI --max-time 30 "$MIRROR/dists/trixie/Release" >/dev/null 2>&1 &&
     ! wget -q --spider --timeout=30 "$MIRROR/dists/trixie/Release" 2>/dev/null; then
    echo "error: the Debian 13 tree cannot be made: $MIRROR/dists/trixie/Release is not reachable" >&2
    exit 3
  fi
  step "Making the Debian 13 tree in $TREE (${#TREE_PACKAGES[@]} packages and what they need; 2 to 5 minutes)"
  mkdir -p "$CACHE"
  rm -rf "$TREE.partial"
  local list
  list=$(IFS=,; echo "${TREE_PACKAGES[*]}")
  local start=$SECONDS
  mmdebstrap --variant=apt --include="$list" --aptopt='APT::Install-Recommends "false"' \
    trixie "$TREE.partial" "$MIRROR"
  printf '%s\n' "${TREE_PACKAGES[@]}" > "$TREE.partial/.clearance-tree-ok"
  rm -rf "$TREE"
  mv "$TREE.partial" "$TREE"
  # Older trees (another package list) are no longer used.
  find "$CACHE" -maxdepth 1 -name 'trixie-*' ! -name "trixie-$TREE_HASH" -exec rm -rf {} + 2>/dev/null || true
  echo "tree made in $((SECONDS - start)) s: $(du -sh "$TREE" | cut -f1)"
}

# Runs "$@" in the tree as root, with /proc, /dev, /sys and /tmp's own, the checkout at
# $INNER/src and ../shared (when there) at $INNER/shared, so that ../shared resolves as on the host.
in_tree() {
  local mounts=()
  mount_at() { mkdir -p "$TREE$2"; mount "${@:3}" "$1" "$TREE$2"; mounts=("$TREE$2" "${mounts[@]}"); }
  unmount_all() { local m; for m in "${mounts[@]}"; do umount -l "$m" 2>/dev/null || true; done; }
  trap unmount_all RETURN
  mount_at proc /proc -t proc
  mount_at /sys /sys --rbind
  mount_at /dev /dev --rbind
  mount_at tmpfs /tmp -t tmpfs
  mount_at "$ROOT" "$INNER/src" --bind
  if [ -d "$ROOT/../shared" ]; then mount_at "$(cd "$ROOT/../shared" && pwd)" "$INNER/shared" --bind; fi
  cp /etc/resolv.conf "$TREE/etc/resolv.conf" 2>/dev/null || true
  local rc=0
  chroot "$TREE" /usr/bin/env -i HOME=/root PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
    LANG=C.UTF-8 LC_ALL=C.UTF-8 TERM=dumb CI="${CI:-}" CLEARANCE_BUILD_DIR=$INNER/build PYTHONDONTWRITEBYTECODE=1 \
    "$@" || rc=$?
  return $rc
}

case "${1:-test}" in
  tree) make_tree ;;
  shell) make_tree; shift; if [ $# -eq 0 ]; then in_tree /bin/bash; else in_tree "$@"; fi ;;
  test)
    make_tree
    # The suites inside the tree: the same script as on the host, with the tree's own FreeCAD.
    set +e
    in_tree /usr/bin/env CLEARANCE_TARGET=trixie /bin/bash "$INNER/src/tools/test.sh"
    rc=$?
    set -e
    exit $rc ;;
  bench)
    make_tree
    build
    in_tree /bin/bash -c "cd $INNER/src && source tools/lib.sh && build >/dev/null && mkdir -p $INNER/build/bench"
    step "clearance_query_bench --quick on Debian 12 (OCCT 7.6)"
    mkdir -p "$BUILD/bench"
    "$BUILD/bench/clearance_query_bench" --quick --json "$BUILD/bench/queries-debian12.json"
    step "clearance_query_bench --quick on Debian 13 (OCCT 7.8)"
    in_tree "$INNER/build/bench/clearance_query_bench" --quick --json "$INNER/build/bench/queries-debian13.json"
    "$PYTHON" "$ROOT/bench/compare_targets.py" "$BUILD/bench/queries-debian12.json" \
      "$TREE$INNER/build/bench/queries-debian13.json" "$ROOT/docs/benchmark/targets.md" ;;
  *) echo "usage: $0 tree|test|shell [CMD]|bench" >&2; exit 2 ;;
esac
