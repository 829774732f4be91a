#!/bin/sh
# Measures how long the studio takes to open: from the process start (so
# loading LibTorch, OpenCV and Qt counts) to the main window's first paint,
# and to the first drawing of the bundled sample cut on screen. Prints each
# run and the medians; --busy repeats everything with one core kept busy
# by another process, as when a training run or a render shares the machine.
#
#   tools/startup-benchmark.sh [--runs N] [--busy]
#
# Environment: BUILD=<build folder> (default: build). Runs under Xvfb (the
# xcb platform, as on a desktop) when xvfb-run is installed, otherwise on
# Qt's offscreen platform. Settings and the sample cut's project start
# empty each run, so nothing earlier is restored.
set -eu
SRC=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${BUILD:-$SRC/build}
STUDIO="$BUILD/gui/inbetween-studio"
RUNS=5
BUSY=0
while [ $# -gt 0 ]; do
    case "$1" in
    --runs) RUNS=$2; shift 2 ;;
    --busy) BUSY=1; shift ;;
    *) echo "usage: $0 [--runs N] [--busy]" >&2; exit 2 ;;
    esac
done
[ -x "$STUDIO" ] || { echo "No $STUDIO: build first (tools/build.sh --test)." >&2; exit 1; }

SCRATCH=$(mktemp -d)
SPINNER=""
cleanup() {
    [ -z "$SPINNER" ] || kill "$SPINNER" 2>/dev/null || true
    rm -rf "$SCRATCH"
}
trap cleanup EXIT

if command -v xvfb-run >/dev/null 2>&1; then
    PLATFORM=xcb
    run_studio() { xvfb-run -a -s "-screen 0 1600x1000x24" env QT_QPA_PLATFORM=xcb "$@"; }
else
    PLATFORM=offscreen
    run_studio() { env QT_QPA_PLATFORM=offscreen "$@"; }
fi

median() { sort -n | awk '{ v[NR] = $1 } END { if (NR == 0) print "-"; else if (NR % 2) print v[(NR + 1) / 2]; else printf "%.2f\n", (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

# One measurement: prints "<seconds since process start>" for the event.
measure() { # $1 = event text, rest = arguments to the studio
    event=$1
    shift
    rm -rf "$SCRATCH/data" "$SCRATCH/config"
    mkdir -p "$SCRATCH/data" "$SCRATCH/config"
    XDG_DATA_HOME="$SCRATCH/data" XDG_CONFIG_HOME="$SCRATCH/config" IB_STARTUP_BENCHMARK=1 \
        run_studio timeout 60 "$STUDIO" "$@" 2>&1 >/dev/null \
        | sed -n "s/^$event .* ms after main(), \([0-9.]*\) s after the process started$/\1/p"
}

series() { # $1 = label
    label=$1
    : >"$SCRATCH/painted"
    : >"$SCRATCH/drawing"
    i=0
    while [ "$i" -lt "$RUNS" ]; do
        measure "window painted" >>"$SCRATCH/painted"
        measure "first drawing shown" "$SRC/resources/sample_cut" >>"$SCRATCH/drawing"
        i=$((i + 1))
    done
    echo "$label, window painted, s after the process start: $(tr '\n' ' ' <"$SCRATCH/painted")→ median $(median <"$SCRATCH/painted")"
    echo "$label, sample cut's first drawing shown: $(tr '\n' ' ' <"$SCRATCH/drawing")→ median $(median <"$SCRATCH/drawing")"
}

echo "inbetween-studio startup, $RUNS runs each, platform $PLATFORM, $(nproc) cores: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
series "idle"
if [ "$BUSY" = 1 ]; then
    sh -c 'while :; do :; done' &
    SPINNER=$!
    series "one core busy"
fi
