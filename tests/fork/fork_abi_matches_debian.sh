#!/bin/sh
# fork_abi_matches_debian: the fork is a drop-in replacement for Debian's OpenSceneGraph.
# Every libosg*.so and libOpenThreads.so in the fork has Debian's SONAME (libosg.so.161 ...)
# and exports every dynamic symbol Debian's library exports; extra symbols are fine (the
# patches add some).
# Missing weak ('W', 'V') and unique ('u') symbols are listed but do not fail: they are the
# out-of-line copies of inline functions and templates from the headers, which every user
# of the headers emits itself (OSG declares no `extern template`, checked below), and which
# of them a library exports depends on the optimiser's inlining, not on the ABI.
set -eu

here=$(cd "$(dirname "$0")" && pwd)
prefix=${OSGRT_OSG_PREFIX:?OSGRT_OSG_PREFIX must name the fork}
debian_libdir=$(sh "$here/debian-osg-libdir.sh") || exit $?
for tool in readelf nm c++filt; do
  command -v $tool >/dev/null 2>&1 || { echo "skipped: $tool is not installed (binutils)"; exit 77; }
done

tmp=$(mktemp -d "${TMPDIR:-/tmp}/osgrt-abi.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
trap 'exit 1' INT TERM HUP

status=0
fail() { echo "FAIL: $*"; status=1; }

soname() { readelf -d "$1" | sed -n 's/.*Library soname: \[\(.*\)\].*/\1/p'; }
# symbols LIB: "name type" of every defined dynamic symbol, sorted by name.
symbols() { nm -D --defined-only "$1" | awk 'NF >= 3 { print $3, $2 }' | LC_ALL=C sort -u; }

if grep -rlE 'extern[[:space:]]+template' "$prefix/include" >"$tmp/extern-templates"; then
  fail "the fork's headers declare extern templates, so missing weak symbols may matter:"
  sed 's/^/  /' "$tmp/extern-templates"
fi

libs=$(cd "$prefix/lib" && ls libosg*.so libOpenThreads.so 2>/dev/null || true)
[ -n "$libs" ] || { echo "FAIL: no libosg*.so in $prefix/lib"; exit 1; }
for name in $libs; do
  fork="$prefix/lib/$name"
  debian="$debian_libdir/$name"
  if [ ! -e "$debian" ]; then
    fail "$name: Debian has no $debian to compare with"
    continue
  fi
  fs=$(soname "$fork")
  ds=$(soname "$debian")
  [ "$fs" = "$ds" ] || fail "$name: SONAME $fs, Debian's is $ds"

  symbols "$debian" >"$tmp/debian"
  symbols "$fork" | cut -d' ' -f1 >"$tmp/fork"
  LC_ALL=C join -v 1 "$tmp/debian" "$tmp/fork" >"$tmp/missing"
  strong=$(awk '$2 !~ /^[WVu]$/' "$tmp/missing" | wc -l)
  weak=$(awk '$2 ~ /^[WVu]$/' "$tmp/missing" | wc -l)
  extra=$(cut -d' ' -f1 "$tmp/debian" | LC_ALL=C join -v 1 "$tmp/fork" - | wc -l)
  echo "$name: SONAME $fs; Debian exports $(wc -l <"$tmp/debian"), the fork $(wc -l <"$tmp/fork"): missing $strong strong, $weak weak/inline; $extra extra"
  if [ "$strong" -gt 0 ]; then
    fail "$name lacks $strong symbol(s) Debian's exports:"
    awk '$2 !~ /^[WVu]$/ { print $1 }' "$tmp/missing" | c++filt | head -n 50 | sed 's/^/  /'
  fi
  if [ "$weak" -gt 0 ]; then
    echo "  weak/inline symbols not exported (not an ABI break), e.g.:"
    awk '$2 ~ /^[WVu]$/ { print $1 }' "$tmp/missing" | c++filt | uniq | head -n 3 | sed 's/^/    /'
  fi
done

# Debian libraries the fork does not build at all would break programs linked against them.
for debian in "$debian_libdir"/libosg*.so "$debian_libdir"/libOpenThreads.so; do
  [ -e "$debian" ] || continue
  name=$(basename "$debian")
  [ -e "$prefix/lib/$name" ] || fail "the fork lacks $name (Debian ships it)"
done

[ $status -eq 0 ] && echo "the fork's libraries carry Debian's SONAMEs and all of its strong symbols"
exit $status
