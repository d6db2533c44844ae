#!/bin/sh
# tools/test.sh itself, on a fake repository (fixtures/fake-repo: a CMake project of a passing,
# a skipping and a raytrace-label test, stand-ins for the project build and the fuzz run): stage
# 1 runs the raytrace label again with OSGRT_BACKEND=egl and counts it as egl/NAME, every stage
# runs after another failed, a stage turned off counts as one skipped item and fails only with
# CI=true, a failed build ends the run with the count line, and the count line is the last line.
# usage: test_command_counts_every_stage.sh SOURCE_DIR WORK_DIR
set -u
src=$1 work=$2
status=0

# run TITLE EXPECTED_LAST_LINE EXPECTED_EXIT [VAR=VALUE...]: a fresh fake repository each time.
run() {
    title=$1 expected_line=$2 expected_exit=$3
    shift 3
    rm -rf "$work"
    mkdir -p "$work"
    cp -R "$src/tests/runner/fixtures/fake-repo" "$work/repo"
    mkdir -p "$work/repo/tests"
    cp "$src/tools/test.sh" "$src/tools/test-summary.py" "$src/tools/junit-append.py" \
        "$work/repo/tools/"
    printf 'fake_skips\tfake prerequisite is absent\n' >"$work/allowed.txt"
    : >"$work/repo/tests/skip-allowlist.txt"
    code=0
    env -u CI -u OSGRT_ASAN -u OSGRT_FUZZ -u OSGRT_BUILD_DIR -u OSGRT_SKIP_ALLOWLIST \
        OSGRT_SKIP_ALLOWLIST="$work/allowed.txt" "$@" sh "$work/repo/tools/test.sh" \
        >"$work/output.txt" 2>&1 || code=$?
    last=$(tail -n 1 "$work/output.txt")
    if [ "$last" = "$expected_line" ] && [ "$code" -eq "$expected_exit" ]; then
        echo "ok:   $title: '$last', exit status $code"
    else
        echo "FAIL: $title: '$last', exit status $code; expected '$expected_line', $expected_exit"
        sed 's/^/    /' "$work/output.txt"
        status=1
    fi
}

# Each CTest stage: fake_passes, fake_skips and fake_raytrace, and stage ctest egl/fake_raytrace
# as well (the raytrace label again with OSGRT_BACKEND=egl); the fuzz stand-in: one passing target.
run "all stages, the skip allowed" "6 passed, 0 failed, 2 skipped" 0
grep -q "skipped: ctest: fake_skips: the fake prerequisite is absent (allowed" "$work/output.txt" ||
    { echo "FAIL: the allowed skip is not named with its reason"; status=1; }
grep -q "ok: OSGRT_BACKEND=egl" "$work/repo/build/test-results/ctest.xml" ||
    { echo "FAIL: stage ctest did not run the raytrace label with OSGRT_BACKEND=egl"; status=1; }
stages=$(cut -d, -f1 "$work/repo/build/test-times.csv" | tr '\n' ' ')
[ "$stages" = "stage build ctest asan fuzz " ] ||
    { echo "FAIL: build/test-times.csv has the stages '$stages'"; status=1; }
run "the skip not allowed" "6 passed, 0 failed, 2 skipped" 1 OSGRT_SKIP_ALLOWLIST="$work/repo/tests/skip-allowlist.txt"
run "a failing test in both CTest stages, fuzz still runs" "4 passed, 2 failed, 2 skipped" 1 FAKE_FAIL=1
grep -q "FAILED: asan: fake_passes" "$work/output.txt" ||
    { echo "FAIL: the asan stage did not run after the ctest stage failed"; status=1; }
run "a test failing with OSGRT_BACKEND=egl only" "5 passed, 1 failed, 2 skipped" 1 FAKE_EGL_FAIL=1
grep -q "FAILED: ctest: egl/fake_raytrace" "$work/output.txt" ||
    { echo "FAIL: the EGL run's failure is not named egl/fake_raytrace"; status=1; }
run "the asan stage off" "4 passed, 0 failed, 2 skipped" 0 OSGRT_ASAN=0
run "the asan stage off under CI=true" "4 passed, 0 failed, 2 skipped" 1 OSGRT_ASAN=0 CI=true
run "both stages off" "3 passed, 0 failed, 3 skipped" 0 OSGRT_ASAN=0 OSGRT_FUZZ=0
run "the fuzz build fails" "5 passed, 1 failed, 2 skipped" 1 FAKE_FUZZ_BUILD_FAILS=1
run "the project build fails" "0 passed, 1 failed, 0 skipped" 1 FAKE_BUILD_FAILS=1
grep -q "stage ctest" "$work/output.txt" &&
    { echo "FAIL: tests ran after the project build failed"; status=1; }
exit $status
