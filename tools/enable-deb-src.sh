#!/bin/sh
# Adds deb-src entries mirroring the machine's existing Debian deb entries, so
# `apt-get source openscenegraph` works without naming any archive host here.
set -eu
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
out=/etc/apt/sources.list.d/osgraytrace-deb-src.sources
if apt-get indextargets --format '$(CREATED_BY)' 2>/dev/null | grep -qx Sources; then
  exit 0
fi
tmp=$(mktemp)
for f in /etc/apt/sources.list.d/*.sources; do
  [ -f "$f" ] || continue
  [ "$f" = "$out" ] && continue
  # deb822 stanzas: keep those whose Types has "deb", rewrite Types to deb-src.
  awk 'BEGIN{RS="";ORS="\n\n"} /(^|\n)Types:([^\n]* )?deb( [^\n]*)?(\n|$)/ {
        gsub(/(^|\n)Types:[^\n]*/, "\nTypes: deb-src"); sub(/^\n/, ""); print }' "$f" >>"$tmp"
done
if [ -f /etc/apt/sources.list ]; then
  grep -E '^deb[[:space:]]' /etc/apt/sources.list | grep -v -- '-src' | sed 's/^deb /deb-src /' >"$tmp.list" || true
  if [ -s "$tmp.list" ]; then $SUDO cp "$tmp.list" /etc/apt/sources.list.d/osgraytrace-deb-src.list; fi
  rm -f "$tmp.list"
fi
if [ -s "$tmp" ]; then $SUDO cp "$tmp" "$out"; $SUDO chmod 644 "$out"; fi
rm -f "$tmp"
