#!/bin/sh
# osgrt_compare_exit_status_and_diff_image.sh OSGRT_COMPARE WRITE_COMPARE_FIXTURES WORKDIR
#
# osgrt-compare on images with a known difference (CompareFixtures.h): identical images pass
# and write no diff; the printed metrics are the exact values; limits equal to the values pass;
# a limit below them fails with status 1 and writes the diff image, which must equal |a - b| * 10;
# a mask restricts the check; different sizes, missing files and bad options have their own
# statuses.
set -u
compare=$1 fixtures=$2 work=$3
rm -rf "$work" && mkdir -p "$work" || exit 1
"$fixtures" "$work" || { echo "FAIL: cannot write the fixtures"; exit 1; }
failures=0

# expect STATUS DESCRIPTION COMMAND...: runs COMMAND, output in $work/out.txt.
expect() {
    want=$1 what=$2
    shift 2
    "$@" >"$work/out.txt" 2>&1
    got=$?
    if [ "$got" -eq "$want" ]; then
        echo "ok:   $what (exit $got)"
    else
        echo "FAIL: $what: exit $got, expected $want"
        cat "$work/out.txt"
        failures=$((failures + 1))
    fi
}
# output_has TEXT: the last command printed TEXT.
output_has() {
    if grep -qF -- "$1" "$work/out.txt"; then
        echo "ok:   printed '$1'"
    else
        echo "FAIL: expected '$1' in:"
        cat "$work/out.txt"
        failures=$((failures + 1))
    fi
}

a=$work/a.exr b=$work/b.exr

expect 0 "identical images pass the strictest limits" \
    "$compare" "$a" "$a" --max-rmse 0 --max-abs 0 --max-abs-p99 0 --max-bad-fraction 0 \
    --diff "$work/no-diff.exr"
output_has "image: pixels 100, rmse 0, mean-abs 0, p99-abs 0, max-abs 0, bad 0"
[ ! -e "$work/no-diff.exr" ] && echo "ok:   no diff image when passing" ||
    { echo "FAIL: a diff image was written for a pass"; failures=$((failures + 1)); }

expect 0 "limits equal to the measured values pass" \
    "$compare" "$a" "$b" --bad-threshold 0.1 --max-rmse 0.025 --max-abs-p99 0.25 \
    --max-abs 0.25 --max-bad-fraction 0.03
output_has "image: pixels 100, rmse 0.025, mean-abs 0.0025, p99-abs 0.25, max-abs 0.25, bad 3 (fraction 0.03, threshold 0.1)"

expect 1 "a bad fraction above the limit fails" \
    "$compare" "$a" "$b" --bad-threshold 0.1 --max-bad-fraction 0.02 --diff "$work/diff.exr"
output_has "FAIL: bad-fraction 0.03 <= 0.02"
expect 0 "the diff image written on failure is |a - b| x 10" \
    "$compare" "$work/diff.exr" "$work/expected-diff.exr" --max-abs 0 --alpha

expect 1 "an rmse above the limit fails" "$compare" "$a" "$b" --max-rmse 0.024
expect 1 "a p99 above the limit fails" "$compare" "$a" "$b" --max-abs-p99 0.2

expect 1 "inside the mask (rows 2-3): 2 of 20 pixels bad" \
    "$compare" "$a" "$b" --mask "$work/mask.exr" --bad-threshold 0.1 --max-bad-fraction 0.05
output_has "mask: pixels 20, rmse 0.0456435"
output_has "bad 2 (fraction 0.1, threshold 0.1)"
expect 0 "outside the mask: 1 of 80 pixels bad" \
    "$compare" "$a" "$b" --mask "$work/mask.exr" --invert-mask --bad-threshold 0.1 \
    --max-bad-fraction 0.0125
output_has "outside mask: pixels 80"

expect 3 "different sizes are refused" "$compare" "$a" "$work/small.exr"
output_has "sizes differ: 10x10 and 4x4"
expect 3 "a missing file is reported" "$compare" "$a" "$work/missing.exr"
expect 2 "an unknown option is a usage error" "$compare" "$a" "$b" --max-foo 1
expect 2 "a negative limit is a usage error" "$compare" "$a" "$b" --max-rmse -1

[ "$failures" -eq 0 ] && echo PASS || echo "FAIL: $failures check(s)"
[ "$failures" -eq 0 ]
