#!/usr/bin/env bash
# A line-art start model trained beforehand on synthetic drawings of our own
# (core/synthetic; never ../shared/data), as measured in docs/quality.md,
# "A start model on a short cut". Usage:
#
#   tools/quality-lab/pretrain_line_model.sh OUTDIR [MINUTES]   (default 30)
#
# Writes OUTDIR/drawings/ (eight 41-frame sequences, seeds 100-107, motion
# 0.02 on even seeds and 0.04 on odd ones, in one folder: 328 drawings,
# whose 14 triplets across a sequence boundary are left in) and
# OUTDIR/trained.ibm, the aligned preset trained on them on two threads,
# and OUTDIR/synthetic-line.ibm, the same without the optimizer's state:
# the file shipped as resources/models/synthetic-line.ibm, which a line-art
# cut too short to check a correction learned from it starts from
# (docs/quality.md, "A start model on a short cut").
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${BUILD_DIR:-$here/build}
out=${1:?usage: pretrain_line_model.sh OUTDIR [MINUTES]}
minutes=${2:-30}
mkdir -p "$out/drawings" "$out/sequences"
for seed in 100 101 102 103 104 105 106 107; do
    motion=0.02
    [ $((seed % 2)) -eq 1 ] && motion=0.04
    "$build/tools/make-synthetic-sequence" "$out/sequences/s$seed" --seed $seed --style line --frames 41 --motion $motion >/dev/null
    for f in "$out/sequences/s$seed"/*.png; do
        cp "$f" "$out/drawings/s${seed}_$(basename "$f")"
    done
done
"$build/core/inbetween" train "$out/drawings" --model "$out/trained.ibm" --preset aligned \
    --minutes "$minutes" --threads 2 --progress lines --random-weights
"$build/tools/strip-model" "$out/trained.ibm" "$out/synthetic-line.ibm"
