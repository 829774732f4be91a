#!/usr/bin/env bash
# The man pages format without warnings, carry the project's version, and
# document every option that `inbetween COMMAND --help` lists.
#
#   manpage_test.sh SOURCE_DIR VERSION INBETWEEN_BINARY
set -euo pipefail

src=$1
version=$2
cli=$3
page=$src/packaging/inbetween.1

fail() { echo "FAIL: $*" >&2; exit 1; }

for p in "$page" "$src/packaging/inbetween-studio.1"; do
    # What lintian runs: groff's warnings, at the width of a terminal.
    if command -v man > /dev/null; then
        warnings=$(LC_ALL=C.UTF-8 MANROFFSEQ='' MANWIDTH=80 man --warnings -E UTF-8 -l -Tutf8 -Z "$p" 2>&1 >/dev/null)
        [ -z "$warnings" ] || fail "$(basename "$p"): $warnings"
    else
        echo "man-db is not installed: $(basename "$p") is not formatted"
    fi
    grep -q "^\.TH .*\"Inbetween Studio $version\"" "$p" || fail "$(basename "$p") is not for version $version"
done

missing=()
for cmd in train generate evaluate "farm submit" "farm status" "farm run-task"; do
    # shellcheck disable=SC2086  # the farm commands are two words
    help=$(LC_ALL=C "$cli" $cmd --help)
    for opt in $(echo "$help" | grep -oE '^ +(-[a-z], )?--[a-z0-9-]+' | grep -oE -- '--[a-z0-9-]+' | sort -u); do
        # groff wants the hyphens of options escaped: --model is \-\-model.
        escaped=${opt//-/\\-}
        grep -qF -- "$escaped" "$page" || missing+=("$cmd $opt")
    done
done
[ ${#missing[@]} -eq 0 ] || fail "inbetween.1 does not document: ${missing[*]}"
echo "man pages: no warnings, version $version, every option documented"
