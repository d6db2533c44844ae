#!/bin/sh
# expect_failure.sh EXIT_CODE PATTERN COMMAND [ARG...]
#
# Runs COMMAND and passes when it exits with EXIT_CODE and its stderr matches the extended
# regular expression PATTERN: a tool's refusal of bad input must be both distinct and explained.
set -u
expected_code=$1 pattern=$2
shift 2
stderr_file=$(mktemp) || exit 1
trap 'rm -f "$stderr_file"' EXIT

"$@" 2>"$stderr_file"
code=$?
echo "command: $*"
echo "exit status: $code (expecting $expected_code)"
echo "stderr:"
cat "$stderr_file"

status=0
[ "$code" -eq "$expected_code" ] || { echo "FAIL: exit status $code, not $expected_code"; status=1; }
grep -Eq -- "$pattern" "$stderr_file" || { echo "FAIL: stderr does not match /$pattern/"; status=1; }
[ "$status" -eq 0 ] && echo PASS
exit "$status"
