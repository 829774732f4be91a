#!/usr/bin/env bash
# Set-up, build and the two things a newcomer wants first.
#
#   tools/build.sh --run    install what is missing, build, open the app on the
#                           bundled sample cut (without a display: train and
#                           generate it with the command-line tool instead)
#   tools/build.sh --test   install what is missing, build, run every test
#   tools/build.sh --check  the engine's tests under AddressSanitizer and
#                           UndefinedBehaviorSanitizer, the fuzzers for the
#                           file readers (clang, in build-check/), and the
#                           threaded engine tests under ThreadSanitizer
#                           (in build-tsan/)
#
# Packages come from Debian 12. Needs root (or sudo) only when something is
# missing. BUILD_DIR (default ./build) and JOBS (default: cores) can be set.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${BUILD_DIR:-$here/build}
jobs=${JOBS:-$(nproc)}
mode=${1:---run}
case "$mode" in
--run | --test | --check) ;;
esac

packages=(
    build-essential cmake ninja-build pkg-config
    libtorch-dev libopenblas0-pthread
    libopencv-dev
    qt6-base-dev qt6-base-dev-tools qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools
    qt6-charts-dev qt6-translations-l10n libgl-dev libqt6opengl6-dev
    xvfb xauth
    desktop-file-utils appstream
    slurm-wlm munge
)

if [ "$mode" = --check ]; then
    packages+=(clang libclang-rt-14-dev)
fi

missing=()
for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
    echo "Installing: ${missing[*]}"
    sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

if [ "$mode" = --check ]; then
    # A separate tree: everything compiled by clang with the sanitizers and
    # libFuzzer's coverage instrumentation; no GUI (its tests need the
    # uninstrumented Qt GUI libraries and are covered by --test).
    check_dir=${CHECK_BUILD_DIR:-$here/build-check}
    CC=clang CXX=clang++ cmake -S "$here" -B "$check_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
        -DIB_BUILD_GUI=OFF -DIB_SANITIZE_ADDRESS=ON -DIB_BUILD_FUZZERS=ON
    cmake --build "$check_dir" -j "$jobs"
    cd "$check_dir"
    # Any sanitizer report fails the test that caused it.
    export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:detect_odr_violation=0}
    export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
    # Left out here (they run in --test): core.project and core.xdts, whose
    # test executables crash under ASan before main, inside the static
    # initialiser of libQt5Widgets (Debian's LibTorch loads OpenCV's highgui
    # and with it Qt 5 next to our Qt 6); the readers they test are fuzzed
    # here instead. core.crash, whose kill-and-resume loop outlasts QtTest's
    # five-minute limit with the instrumented command-line tool.
    ctest -j "$jobs" -L "core|fuzz" -E "^core\.(project|xdts|crash)$" --output-on-failure --timeout 900

    # The engine's threads under ThreadSanitizer, in a third tree: the
    # trainer with its data-preparation thread, pause and resume, and
    # generation. (Tests that start the command-line tool are left out:
    # TSan's runtime aborts in the clone() that QProcess uses.) The few
    # reports from uninstrumented third-party code are in tests/tsan.supp.
    tsan_dir=${TSAN_BUILD_DIR:-$here/build-tsan}
    CC=clang CXX=clang++ cmake -S "$here" -B "$tsan_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
        -DIB_BUILD_GUI=OFF -DIB_SANITIZE_THREAD=ON
    cmake --build "$tsan_dir" -j "$jobs" --target test_core_training test_core_generation test_core_soak test_core_cpumemory
    cd "$tsan_dir"
    export TSAN_OPTIONS=${TSAN_OPTIONS:-halt_on_error=1:report_signal_unsafe=0:suppressions=$here/tests/tsan.supp}
    exec ctest -j "$jobs" -R "^core\.(training|generation|soak|cpumemory)$" --output-on-failure --timeout 900
fi

cmake -S "$here" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build "$build_dir" -j "$jobs"

case "$mode" in
--run)
    if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
        exec "$build_dir/gui/inbetween-studio" "$here/resources/sample_cut"
    fi
    echo "No display: training the sample cut with the command-line tool instead (2 minutes)."
    out=$build_dir/sample-run
    mkdir -p "$out"
    "$build_dir/core/inbetween" train "$here/resources/sample_cut" --model "$out/sample.ibm" \
        --minutes 2 --resume
    "$build_dir/core/inbetween" generate "$here/resources/sample_cut" --model "$out/sample.ibm" \
        --out "$out/frames" --factor 4
    echo "Result: $out/frames"
    ;;
--test)
    cd "$build_dir"
    # Tests run two at a time with one compute thread each (see tests/CMakeLists.txt).
    ctest -j "$jobs" --output-on-failure --timeout 900
    ;;
*)
    echo "usage: $0 --run | --test | --check" >&2
    exit 2
    ;;
esac
