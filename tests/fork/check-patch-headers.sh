#!/bin/sh
# Checks the form of a quilt patch directory: every patch carries the DEP-3 fields
# Description (or its alias Subject), Author (or From), Forwarded and Last-Update
# (YYYY-MM-DD), and the series file and the directory list the same patches, each once.
# Bug: and the other DEP-3 fields are optional.
# Usage: check-patch-headers.sh PATCH_DIR
set -eu

dir=$1
series="$dir/series"
status=0
fail() { echo "FAIL: $*"; status=1; }

[ -f "$series" ] || { echo "FAIL: no series file in $dir"; exit 1; }

# series entries: first word of each line that is neither blank nor a comment.
entries=$(sed -e 's/#.*//' "$series" | awk 'NF { print $1 }')
options=$(sed -e 's/#.*//' "$series" | awk 'NF > 1')
[ -z "$options" ] || fail "series lines with patch options (only plain -p1 patches are expected): $options"
dups=$(echo "$entries" | sort | uniq -d)
[ -z "$dups" ] || fail "listed more than once in series: $dups"

# field NAME: the value of header field NAME in $header.
field() { echo "$header" | sed -n "s/^$1:[[:space:]]*//p" | head -n 1; }

for p in $entries; do
  f="$dir/$p"
  if [ ! -f "$f" ]; then fail "$p is in series but not in $dir"; continue; fi
  # The DEP-3 header ends where the diff starts.
  header=$(awk '/^(---|\+\+\+|diff |Index: )/ { exit } { print }' "$f")
  missing=""
  [ -n "$(field Description)$(field Subject)" ] || missing="$missing Description"
  [ -n "$(field Author)$(field From)" ] || missing="$missing Author"
  [ -n "$(field Forwarded)" ] || missing="$missing Forwarded"
  last=$(field Last-Update)
  [ -n "$last" ] || missing="$missing Last-Update"
  if [ -n "$missing" ]; then fail "$p lacks DEP-3 field(s):$missing"; continue; fi
  echo "$last" | grep -Eq '^[0-9]{4}-[0-9]{2}-[0-9]{2}$' || fail "$p: Last-Update '$last' is not YYYY-MM-DD"
  grep -q '^+++ ' "$f" || fail "$p has no diff"
  echo "ok:   $p: DEP-3 header (Last-Update $last, Forwarded $(field Forwarded))"
done

# Every file beside series (but a README) must be in series, or it is a forgotten patch.
# Folders (pending/) are series of their own, checked by their own call.
for f in "$dir"/*; do
  [ -d "$f" ] && continue
  name=$(basename "$f")
  case $name in series | README | README.md) continue ;; esac
  echo "$entries" | grep -qxF "$name" || fail "$name is in $dir but not in series"
done
exit $status
