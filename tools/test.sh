#!/bin/sh
# README command 2: build if needed, then run every test, in three stages:
#   1. the normal build in build/ and its CTest suite, then the `raytrace` label once more with
#      OSGRT_BACKEND=egl (headless/: the same tools rendering through EGL instead of OSMesa),
#      its cases counted in the same stage as egl/NAME;
#   2. the same targets and tests under ASan and UBSan in build-asan/ (CMakePresets.json `asan`);
#      OSGRT_ASAN=0 turns it off;
#   3. the bounded fuzz run (tools/run-fuzz.sh, clang, build-fuzz/); OSGRT_FUZZ=0 turns it off.
# Every stage runs even when an earlier one failed (only a failed project build stops the run),
# each writes JUnit XML into build/test-results/, and tools/test-summary.py counts them: the last
# line printed is `N passed, N failed, N skipped`. The run fails on any failure, on a skipped
# test that tests/skip-allowlist.txt (or $OSGRT_SKIP_ALLOWLIST) does not list with its reason,
# and, with CI=true, on a stage turned off. Each stage's wall and CPU time and counts go to
# build/test-times.csv (tools/test-times-table.py turns a committed copy into the README table).
# One more stage is one more run_stage line (its JUnit XML path, or - when it writes none).
set -eu
repo=$(cd "$(dirname "$0")/.." && pwd)
# ccache hits across clones and worktrees: paths below the repository are hashed relative to
# it (the debug info then names the first clone's paths).
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$repo}" CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-true}"
build=${OSGRT_BUILD_DIR:-$repo/build}
jobs=${OSGRT_TEST_JOBS:-2}
allowlist=${OSGRT_SKIP_ALLOWLIST:-$repo/tests/skip-allowlist.txt}
cache=${OSGRT_CACHE_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/osgraytrace}
results=$build/test-results
stages=$results/stages.tsv

mkdir -p "$build"
rm -rf "$results"
mkdir -p "$results"
: >"$stages"

# User plus system seconds of every child this shell has waited for (the second line of
# `times`), as a variable: `times` must run in this shell, not in a command substitution's.
cpu_seconds() {
    times >"$results/.times"
    cpu_now=$(awk 'NR == 2 {
        split($1, u, /[ms]/); split($2, s, /[ms]/); printf "%.1f", u[1] * 60 + u[2] + s[1] * 60 + s[2]
    }' "$results/.times")
}

# run_stage NAME WHAT RESULTS COMMAND...: runs COMMAND and records in $stages its exit status,
# wall and CPU seconds and RESULTS, the JUnit XML it writes (- for none). Returns the status.
run_stage() {
    name=$1 what=$2 stage_results=$3
    shift 3
    echo "test: stage $name: $what"
    cpu_seconds
    start=$(date +%s) cpu_start=$cpu_now code=0
    "$@" || code=$?
    cpu_seconds
    cpu=$(awk -v a="$cpu_start" -v b="$cpu_now" 'BEGIN { printf "%.1f", b - a }')
    printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$name" "$what" "$code" "$(($(date +%s) - start))" "$cpu" \
        "$stage_results" >>"$stages"
    return "$code"
}

# stage_off NAME WHAT VARIABLE: a stage the variable turned off, counted as one skipped item.
stage_off() {
    echo "test: stage $1: off ($3)"
    printf '%s\t%s\toff:%s\t0\t0.0\t-\n' "$1" "$2" "$3" >>"$stages"
}

forks_built() { find "$cache" -maxdepth 2 -name .osgrt-complete 2>/dev/null | wc -l; }

summary() {
    fork_built=no
    [ "$(forks_built)" -gt "$forks_before" ] && fork_built=yes
    ci=""
    [ "${CI:-}" = true ] && ci=--ci
    # shellcheck disable=SC2086
    python3 "$repo/tools/test-summary.py" --stages "$stages" --allowlist "$allowlist" $ci \
        --times "$build/test-times.csv" --cores "$(nproc)" --fork-built "$fork_built" \
        --commit "$(git -C "$repo" describe --always --dirty 2>/dev/null || echo unknown)"
}

asan_stage() (
    cd "$repo"
    [ -f build-asan/CMakeCache.txt ] || cmake --preset asan || return
    cmake --build --preset asan || return
    # Kept for tools/reliability-report.sh, which quotes the sanitized run's result.
    status=0
    ctest --preset asan --parallel "$jobs" --output-junit "$results/asan.xml" \
        >build-asan/ctest-output.txt 2>&1 || status=$?
    cat build-asan/ctest-output.txt
    return "$status"
)

forks_before=$(forks_built)
if ! run_stage build "dependencies, the OSG fork if not cached, the project in build/" - \
    sh "$repo/tools/configure-and-build.sh"; then
    summary || true
    exit 1
fi

# Stage 1: every test, then the raytrace label through the EGL backend, one JUnit file.
ctest_stage() {
    ctest_status=0
    ctest --test-dir "$build" --output-on-failure --parallel "$jobs" \
        --output-junit "$results/ctest.xml" || ctest_status=$?
    OSGRT_BACKEND=egl ctest --test-dir "$build" --label-regex '^raytrace$' --output-on-failure \
        --parallel "$jobs" --output-junit "$results/ctest-egl.xml" || ctest_status=$?
    if [ -f "$results/ctest.xml" ]; then
        python3 "$repo/tools/junit-append.py" "$results/ctest.xml" "$results/ctest-egl.xml" \
            egl/ || ctest_status=$?
    fi
    return "$ctest_status"
}
run_stage ctest "CTest in build/, and its raytrace label with OSGRT_BACKEND=egl" \
    "$results/ctest.xml" ctest_stage || true

asan_what="build-asan/: the project and CTest under ASan and UBSan"
if [ "${OSGRT_ASAN:-1}" != 0 ]; then
    run_stage asan "$asan_what" "$results/asan.xml" asan_stage || true
else
    stage_off asan "$asan_what" OSGRT_ASAN=0
fi

fuzz_what="build-fuzz/: the fuzz targets, each run from its seed corpus"
if [ "${OSGRT_FUZZ:-1}" != 0 ]; then
    run_stage fuzz "$fuzz_what" "$results/fuzz.xml" \
        env OSGRT_FUZZ_JUNIT="$results/fuzz.xml" sh "$repo/tools/run-fuzz.sh" || true
else
    stage_off fuzz "$fuzz_what" OSGRT_FUZZ=0
fi

summary
