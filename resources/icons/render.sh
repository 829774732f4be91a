#!/bin/sh
# Renders the PNG sizes of the icon from inbetween-studio.svg. The PNGs are
# committed so that a build needs no SVG renderer; run this after editing
# the SVG (needs rsvg-convert, Debian package librsvg2-bin).
set -eu
cd "$(dirname "$0")"
for size in 16 22 24 32 48 64 128 256; do
    rsvg-convert -w "$size" -h "$size" inbetween-studio.svg -o "inbetween-studio-$size.png"
done
