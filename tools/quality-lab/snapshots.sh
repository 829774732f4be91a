#!/usr/bin/env bash
# The check and the real inbetweens of one run's weights, look by look
# (docs/quality.md, "The best weights of the run"). Needs a build with
# tools/quality-lab/snapshots.patch applied. Usage:
#
#   BUILD_DIR=/path/to/patched/build tools/quality-lab/snapshots.sh SEQ OUTDIR [THREADS]
#
# Trains SEQ (a folder of ../shared/data, say) five minutes with the
# aligned preset, copying the weights and the check's score every 30 s
# into OUTDIR, then scores each copy on the real inbetweens, untrained:
# OUTDIR/summary.txt has one line per look (iteration, check, the
# network's figure against the motion alone's).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${BUILD_DIR:-$here/build}
seq=${1:?usage: snapshots.sh SEQ OUTDIR [THREADS]}
out=${2:?usage: snapshots.sh SEQ OUTDIR [THREADS]}
threads=${3:-1}
mkdir -p "$out"
IB_SNAPSHOTS="$out" IB_SNAPSHOT_SECONDS=30 "$build/core/inbetween" evaluate "$seq" --preset aligned --minutes 5 \
    --threads "$threads" --progress none > "$out/train.log" 2>&1
grep SNAPSHOT "$out/train.log"
: > "$out/summary.txt"
for f in $(ls "$out"/snap_*.ibm | sort -t_ -k2 -n); do
    n=$(basename "$f" .ibm)
    IB_NO_TRAIN=1 "$build/core/inbetween" evaluate "$seq" --preset aligned --minutes 1 --threads "$threads" \
        --progress none --start-from "$f" --json "$out/$n.json" > "$out/$n.log" 2>&1
    echo "$n $(grep -o 'it scored [0-9.e-]*' "$out/$n.log") $(grep -h "network's correction:" "$out/$n.log")" >> "$out/summary.txt"
done
cat "$out/summary.txt"
