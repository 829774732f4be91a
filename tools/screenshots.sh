#!/bin/sh
# Renders the screenshots in docs/ from the real main window: a cut loaded
# (timesheet, light table), training in progress (progress, loss plot,
# prediction), and generated inbetweens under the onion skin.
#
#   tools/screenshots.sh [CUT_FOLDER] [--train-seconds N] [--factor 2|4] [--language ja]
#
# Default cut: resources/sample_cut, trained for 300 s with the default
# preset on the CPU. --language ja renders the Japanese interface into
# screenshot-*-ja.png. Environment:
#   BUILD=<build folder>           (default: build-gui next to this script's repo)
#   IB_SCREENSHOT_PLATFORM=xvfb    run under Xvfb and grab the whole screen with
#                                  xwd as well (default: Qt's offscreen platform,
#                                  grabbing the window with QWidget::grab)
set -eu
SRC=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${BUILD:-$SRC/build-gui}
[ -f "$BUILD/build.ninja" ] || cmake -S "$SRC" -B "$BUILD" -G Ninja
ninja -C "$BUILD" -j1 gui-screenshots
# Without a Japanese font Qt draws every kana and kanji as a box.
case " $* " in
*" --language ja "*)
    if [ -z "$(fc-list :lang=ja 2>/dev/null)" ]; then
        echo "screenshots.sh: no Japanese font installed (apt-get install fonts-noto-cjk)" >&2
        exit 1
    fi
    ;;
esac
OUT=$(mktemp -d)
# A fresh data folder, so the sample cut's project (model, generated frames)
# starts empty and the pictures do not depend on earlier runs.
DATA=$(mktemp -d)
trap 'rm -rf "$OUT" "$DATA"' EXIT
export XDG_DATA_HOME="$DATA"
TOOL="$BUILD/gui/gui-screenshots"
if [ "${IB_SCREENSHOT_PLATFORM:-offscreen}" = xvfb ]; then
    # The xcb platform on a virtual 1600×1000 screen; xwd takes the screen too.
    xvfb-run -a -s "-screen 0 1600x1000x24" sh -c \
        "QT_QPA_PLATFORM=xcb '$TOOL' '$OUT' $* && xwd -root -silent | /usr/bin/convert xwd:- '$OUT/screen-xvfb.png'"
else
    QT_QPA_PLATFORM=offscreen "$TOOL" "$OUT" "$@"
fi
mkdir -p "$SRC/docs"
cp "$OUT"/*.png "$SRC/docs/"
ls -l "$SRC"/docs/*.png
