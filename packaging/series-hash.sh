#!/bin/sh
# Prints the hash that names a state of osg-patches/series: the series file and
# every patch it lists, in order (16 hex digits of their SHA-256). The
# packaging report records it; packaging_report_matches_series compares.
set -eu
patches=${1:-$(cd "$(dirname "$0")/../osg-patches" && pwd)}
(cat "$patches/series"
 while read -r p; do [ -n "$p" ] && cat "$patches/$p"; done <"$patches/series") |
  sha256sum | cut -c1-16
