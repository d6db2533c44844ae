#!/bin/sh
# The fuzz campaign against OpenSceneGraph's own readers: runs the osgt_reader and osgb_reader
# targets (and osg_reader, the deprecated .osg format) of fuzz/ against the instrumented OSG of
# tools/build-osg-fuzz.sh, so libFuzzer's coverage and ASan's checks reach inside osg, osgDB
# and the serializers. Not part of .ci/run: CI replays what a campaign found
# (fuzz/corpus/<target>/regression-osg-*) against the normal fork instead.
#
#   sh tools/run-osg-fuzz-campaign.sh                       # each target 600 s
#   OSGRT_OSG_FUZZ_SECONDS=60 OSGRT_OSG_FUZZ_TARGETS=osgt_reader sh tools/run-osg-fuzz-campaign.sh
#   OSGRT_OSG_FUZZ_OUT=DIR: results there instead (e.g. one folder per target, run side by side)
#
# libFuzzer runs in fork mode and goes on after a crash, an out-of-memory or a timeout, so one
# run collects every failing input (build-fuzz/osg-campaign/artifacts/<target>/). Each is then
# replayed once and reduced to its crash site: the kind of failure and the first three stack
# frames inside OpenSceneGraph (the dedup key). Writes build-fuzz/osg-campaign/summary.csv
# (target,seconds,executions,coverage_start,coverage_end,failing_inputs,crash_sites) and
# crash-sites.csv (target,kind,site,input); prints both. Exit status 1 when a crash site exists.
set -eu
repo=$(cd "$(dirname "$0")/.." && pwd)
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$repo}" CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-true}"
build=$repo/build-fuzz
out=${OSGRT_OSG_FUZZ_OUT:-$build/osg-campaign}
seconds=${OSGRT_OSG_FUZZ_SECONDS:-600}
targets=${OSGRT_OSG_FUZZ_TARGETS:-osgt_reader osgb_reader osg_reader}
jobs=${OSGRT_OSG_FUZZ_JOBS:-1}

osg_fuzz_lib=$(sh "$repo/tools/build-osg-fuzz.sh" | tail -n 1)
[ -f "$build/CMakeCache.txt" ] || (cd "$repo" && cmake --preset fuzz)
(cd "$repo" && cmake --build --preset fuzz)

# The instrumented libraries first: same SONAMEs as the fork's, whose RUNPATH this overrides.
export LD_LIBRARY_PATH="$osg_fuzz_lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
export OSG_LIBRARY_PATH="$osg_fuzz_lib"
export LSAN_OPTIONS="suppressions=$repo/tools/sanitizers/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# Leaks are off: OSG's readers leak objects on their error paths, which is not a crash site
# and would stop each run at the first refused file.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=0}"

mkdir -p "$out"
summary=$out/summary.csv
sites=$out/crash-sites.csv
echo "target,seconds,executions,coverage_start,coverage_end,failing_inputs,crash_sites" >"$summary"
echo "target,kind,site,input" >"$sites"
found=0
for target in $targets; do
    binary=$build/bin/fuzz_$target
    corpus=$out/corpus/$target
    artifacts=$out/artifacts/$target
    log=$out/$target.log
    rm -rf "$artifacts"
    mkdir -p "$corpus" "$artifacts"
    # Only the loaded libraries matter here: the instrumented osgDB must be the one running.
    if ! LD_DEBUG=libs "$binary" -runs=0 "$repo/fuzz/corpus/$target" 2>&1 |
            grep -q "calling init: $osg_fuzz_lib/libosgDB.so"; then
        echo "run-osg-fuzz-campaign: $target does not load $osg_fuzz_lib/libosgDB.so" >&2
        exit 2
    fi
    code=0
    "$binary" -fork="$jobs" -ignore_crashes=1 -ignore_ooms=1 -ignore_timeouts=1 \
        -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048 \
        -print_final_stats=1 \
        -artifact_prefix="$artifacts/" "$corpus" "$repo/fuzz/corpus/$target" >"$log" 2>&1 ||
        code=$?
    executions=$(sed -n 's/.*#\([0-9]*\): cov: .*/\1/p' "$log" | tail -n 1)
    cov_start=$(sed -n 's/.*INITED.* cov: \([0-9]*\).*/\1/p; s/.*#[0-9]*: cov: \([0-9]*\).*/\1/p' \
        "$log" | head -n 1)
    cov_end=$(sed -n 's/.*: cov: \([0-9]*\).*/\1/p' "$log" | tail -n 1)
    inputs=0
    target_sites=$out/sites-$target.txt
    : >"$target_sites"
    for input in "$artifacts"/*; do
        [ -f "$input" ] || continue
        inputs=$((inputs + 1))
        kind=$(basename "$input" | sed 's/-.*//')
        replay=$out/replay.log
        timeout 60 "$binary" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048 "$input" \
            >"$replay" 2>&1 || true
        # The first three frames inside OSG's sources (the build's src/ and include/), past
        # the notify and stream-state helpers a hang happens to be in when it is stopped.
        site=$(grep -E '^ *#[0-9]+ .* in .*/fuzz-work/src/' "$replay" |
            grep -vE 'Notify\.cpp|StreamOperator\.cpp|getCharacter|Referenced|InputException' | head -n 3 |
            sed -E 's/.* in ([^ ]+) .*fuzz-work\/src\/([^ ]+)$/\1 \2/' | tr '\n' ';' |
            sed 's/,/ /g')
        [ -n "$site" ] || site="(no OSG frame: $(grep -m1 -E 'ERROR|SUMMARY' "$replay" | cut -c1-80 | sed 's/,/ /g'))"
        echo "$target,$kind,$site,$input" >>"$sites"
        echo "$kind $site" >>"$target_sites"
    done
    distinct=$(sort -u "$target_sites" | grep -c . || true)
    found=$((found + distinct))
    echo "$target,$seconds,${executions:-0},${cov_start:-0},${cov_end:-0},$inputs,$distinct" >>"$summary"
    echo "run-osg-fuzz-campaign: $target: ${executions:-0} executions in $seconds s (exit $code)," \
        "coverage ${cov_start:-0} -> ${cov_end:-0}, $inputs failing inputs, $distinct crash sites"
    sort -u "$target_sites" | sed 's/^/  /'
done
echo "run-osg-fuzz-campaign: $summary, $sites"
[ "$found" -eq 0 ]
