#!/bin/sh
# patch_series_applies_to_pristine_3_6_5 / patch_series_applies_on_debian_series: unpacks
# Debian's openscenegraph .orig tarball (OSG 3.6.5) and applies osg-patches/series twice, once
# with `quilt push -a --fuzz=0` and once with `patch -p1 --fuzz=0`. Any hunk of ours that
# fails, needs fuzz or lands at an offset fails the test: a patch that only applies
# approximately no longer says exactly what it changes. In mode "debian" Debian's own
# debian/patches/series goes first (as dpkg-source applies it for tools/build-osg-fork.sh);
# Debian's hunks may land at offsets, ours still may not. Both tools must produce the same tree.
# The patch directory's DEP-3 headers and series are checked first (check-patch-headers.sh).
# osg-patches/pending/series (reader hardening not yet packaged, pending/README.md) must apply
# exactly on top of the series too, with the same header rules.
# Usage: patch_series_applies.sh pristine|debian
set -eu

mode=$1
case $mode in pristine | debian) ;; *) echo "usage: $0 pristine|debian" >&2; exit 2 ;; esac
here=$(cd "$(dirname "$0")" && pwd)
source_dir=${OSGRT_SOURCE_DIR:-$(cd "$here/../.." && pwd)}
patches="$source_dir/osg-patches"

for tool in quilt patch tar xz; do
  command -v $tool >/dev/null 2>&1 || { echo "skipped: $tool is not installed (tools/install-deps.sh)"; exit 77; }
done

tmp=$(mktemp -d "${TMPDIR:-/tmp}/osgrt-patch-series.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
trap 'exit 1' INT TERM HUP

status=0
sh "$here/check-patch-headers.sh" "$patches" || status=1
pending="$patches/pending"
[ -f "$pending/series" ] || pending=""
[ -z "$pending" ] || sh "$here/check-patch-headers.sh" "$pending" || status=1

package=$(sh "$here/find-osg-source-package.sh" "$tmp/fetch") || exit $?
debian_version=${OSGRT_OSG_DEBIAN_VERSION:-3.6.5+dfsg1-8}
version=$(echo "$debian_version" | sed 's/^[0-9]*://')
orig="$package/openscenegraph_${version%-*}.orig.tar.gz"
debian_tar="$package/openscenegraph_$version.debian.tar.xz"
echo "source package: $orig"

if [ "$mode" = debian ]; then
  mkdir "$tmp/debian-package"
  tar -xJf "$debian_tar" -C "$tmp/debian-package"
  debian_patches="$tmp/debian-package/debian/patches"
  [ -f "$debian_patches/series" ] || { echo "FAIL: $debian_tar has no debian/patches/series"; exit 1; }
  echo "Debian's series ($debian_tar):"
  sed 's/^/  /' "$debian_patches/series"
fi

# unpack DIR: a fresh copy of the upstream tree (the tarball has one top directory).
unpack() {
  mkdir "$1"
  tar -xzf "$orig" -C "$1" --strip-components=1
}

# check_output WHO LOG: fails on any hunk in LOG that was not applied exactly as written.
check_output() {
  bad=$(grep -E 'offset|fuzz|FAILED|Reversed|malformed|garbage|unexpectedly ends|saving rejects|can.t find file' "$2" || true)
  if [ -n "$bad" ]; then
    echo "FAIL: $1 did not apply exactly:"
    echo "$bad" | sed 's/^/  /'
    return 1
  fi
}

# with_patch DIR PATCH_DIR STRICT: applies PATCH_DIR/series in order with patch(1).
with_patch() {
  for p in $(sed -e 's/#.*//' "$2/series" | awk 'NF { print $1 }'); do
    log="$tmp/patch.log"
    if ! patch -d "$1" -p1 --fuzz=0 --forward --batch --no-backup-if-mismatch -r - \
         <"$2/$p" >"$log" 2>&1; then
      echo "FAIL: patch -p1 --fuzz=0: $p does not apply:"
      sed 's/^/  /' "$log"
      return 1
    fi
    if [ "$3" = strict ]; then
      check_output "patch -p1: $p" "$log" || return 1
      echo "ok:   patch -p1 --fuzz=0: $p applies exactly"
    elif grep -q offset "$log"; then
      echo "note: Debian's $p applies at an offset (allowed for Debian's patches)"
    fi
  done
}

# with_quilt DIR PATCH_DIR STRICT: `quilt push -a --fuzz=0` of PATCH_DIR/series, then drops
# quilt's .pc so the next series starts a fresh stack on the patched tree.
with_quilt() {
  log="$tmp/quilt.log"
  if ! (cd "$1" && QUILT_PATCHES="$2" QUILT_PC=.pc quilt --quiltrc /dev/null push -a --fuzz=0) \
       >"$log" 2>&1; then
    echo "FAIL: quilt push -a --fuzz=0 of $2/series:"
    sed 's/^/  /' "$log"
    return 1
  fi
  if [ "$3" = strict ]; then
    # Attribute every line to the patch quilt was applying then.
    awk '/^Applying patch / { p = $3 } { print p ": " $0 }' "$log" >"$log.by-patch"
    check_output "quilt push" "$log.by-patch" || return 1
    for p in $(sed -e 's/#.*//' "$2/series" | awk 'NF { print $1 }'); do
      grep -q "^Applying patch $p\$" "$log" || { echo "FAIL: quilt did not apply $p"; return 1; }
      echo "ok:   quilt push --fuzz=0: $p applies exactly"
    done
  fi
  rm -rf "$1/.pc"
}

for tool in quilt patch; do
  tree="$tmp/$tool"
  unpack "$tree"
  if [ "$mode" = debian ]; then
    "with_$tool" "$tree" "$debian_patches" lenient || { status=1; continue; }
  fi
  "with_$tool" "$tree" "$patches" strict || { status=1; continue; }
  [ -z "$pending" ] || "with_$tool" "$tree" "$pending" strict || status=1
done

if [ $status -eq 0 ]; then
  if diff -r "$tmp/quilt" "$tmp/patch" >"$tmp/trees.diff"; then
    echo "ok:   quilt and patch produce the same tree"
  else
    echo "FAIL: quilt and patch produce different trees:"
    head -n 40 "$tmp/trees.diff" | sed 's/^/  /'
    status=1
  fi
fi

[ $status -eq 0 ] && echo "osg-patches/series${pending:+ and pending/series} apply exactly ($mode)"
exit $status
