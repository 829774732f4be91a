#!/usr/bin/env bash
# Builds the Debian package from a built tree and checks it as a user's
# machine would see it:
#   - `dpkg-deb -c` lists the programs, desktop file, metainfo, icons, man
#     pages, MIME type and sample cut where Debian and freedesktop want them;
#   - Depends names libtorch, Qt 6, OpenCV and OpenBLAS, and a package for
#     every library the programs link;
#   - unpacked into a scratch root (`dpkg -x`), the metainfo validates with
#     its desktop file and icons, and the programs run against the system's
#     libraries only: --version, the Japanese catalogue, and one training
#     iteration on the installed sample cut.
#
#   package_test.sh BUILD_DIR WORK_DIR VERSION
set -euo pipefail

build=$1
work=$2
version=$3

fail() { echo "FAIL: $*" >&2; exit 1; }

# The package that installed a library. dpkg knows each file by the path its
# package ships, /lib or /usr/lib, while ldd may print either (merged /usr).
owner() {
    local p q
    for p in "$1" "$(readlink -f "$1")"; do
        for q in "$p" "${p#/usr}" "/usr$p"; do
            dpkg-query -S "$q" 2>/dev/null | grep -v '^diversion' | head -1 | cut -d: -f1 | grep . && return 0
        done
    done
    return 1
}

rm -rf "$work"
mkdir -p "$work"
# cpack re-runs the install step of the whole tree into its own staging
# folder; -B keeps that and the .deb out of the build folder.
cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work" > "$work/cpack.log" 2>&1 \
    || { cat "$work/cpack.log" >&2; fail "cpack -G DEB"; }
deb=$(ls "$work"/*.deb)
echo "package: $(basename "$deb") ($(du -h "$deb" | cut -f1))"

gui=false
[ -x "$build/gui/inbetween-studio" ] && gui=true

# --- What the package holds.
dpkg-deb -c "$deb" | awk '{print $6}' | sed 's|^\./|/|' > "$work/contents"
expect=(
    /usr/bin/inbetween
    /usr/share/man/man1/inbetween.1.gz
    /usr/share/inbetween-studio/sample_cut/A0001.png
    /usr/share/inbetween-studio/sample_cut/A0009.png
    /usr/share/inbetween-studio/sample_cut/sample.xdts
    /usr/share/inbetween-studio/models/synthetic-line.ibm
)
if $gui; then
    expect+=(
        /usr/bin/inbetween-studio
        /usr/share/man/man1/inbetween-studio.1.gz
        /usr/share/applications/inbetween-studio.desktop
        /usr/share/metainfo/io.github.inbetween_studio.InbetweenStudio.metainfo.xml
        /usr/share/mime/packages/inbetween-studio.xml
        /usr/share/icons/hicolor/scalable/apps/inbetween-studio.svg
    )
    for size in 16 22 24 32 48 64 128 256; do
        expect+=("/usr/share/icons/hicolor/${size}x${size}/apps/inbetween-studio.png")
    done
fi
for path in "${expect[@]}"; do
    grep -qxF "$path" "$work/contents" || fail "$path is not in the package"
done
# Nothing but the two programs in bin, nothing outside /usr, no headers or
# static libraries from the build.
unexpected=$(grep -vE '^/usr/$|^/usr/(bin/(inbetween|inbetween-studio)?|share/.*)$|/$' "$work/contents" || true)
[ -z "$unexpected" ] || fail "unexpected files in the package:\n$unexpected"
echo "contents: ${#expect[@]} expected paths present, nothing else in /usr/bin"

# --- The dependencies.
depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
names=$(echo "$depends" | tr ',|' '\n\n' | sed 's/(.*)//; s/^ *//; s/ *$//' | sort -u)
required=(libtorch1.13 libqt6core6 libopencv-core406 libopencv-imgcodecs406 libopenblas0-pthread)
$gui && required+=(libqt6widgets6 libqt6charts6 qt6-qpa-plugins)
for p in "${required[@]}"; do
    echo "$names" | grep -qxF "$p" || fail "Depends does not name $p"
done
[ "$(dpkg-deb -f "$deb" Version)" = "$version" ] || fail "package version is not $version"

# --- Unpacked into a scratch root, run with the system's libraries only.
root=$work/root
dpkg -x "$deb" "$root"
unset LD_LIBRARY_PATH
programs=("$root/usr/bin/inbetween")
$gui && programs+=("$root/usr/bin/inbetween-studio")
for bin in "${programs[@]}"; do
    # Every library it links comes from a package it depends on.
    for lib in $(objdump -p "$bin" | awk '$1 == "NEEDED" {print $2}'); do
        # "libfoo.so.1 => /path (addr)", or "/path (addr)" for the loader.
        path=$(ldd "$bin" | awk -v l="$lib" 'found {next} $1 == l {print $3; found = 1; next}
                                          {n = split($1, a, "/")} n > 1 && a[n] == l {print $1; found = 1}')
        [ -n "$path" ] && [ "$path" != "not" ] || fail "$(basename "$bin"): $lib not found on this system"
        pkg=$(owner "$path") || fail "$(basename "$bin"): $path belongs to no Debian package"
        echo "$names" | grep -qxF "$pkg" || fail "$(basename "$bin") links $lib from $pkg, which Depends does not name"
    done
    # An rpath into the build tree would hide a missing dependency.
    if readelf -d "$bin" | grep -E 'R(UN)?PATH' | grep -qF "$build"; then
        fail "$(basename "$bin") has an rpath into the build folder"
    fi
done

# The metainfo as installed, next to its desktop file and icons.
if $gui; then
    appstreamcli validate-tree --no-net "$root" > "$work/appstream.log" 2>&1 \
        || { cat "$work/appstream.log" >&2; fail "appstreamcli validate-tree"; }
fi

out=$("$root/usr/bin/inbetween" --version)
[ "$out" = "inbetween $version" ] || fail "inbetween --version printed '$out'"
echo "$out"
if $gui; then
    out=$(QT_QPA_PLATFORM=offscreen "$root/usr/bin/inbetween-studio" --version)
    echo "$out" | grep -qF "$version" || fail "inbetween-studio --version printed '$out'"
    echo "$out"
fi
usage=$(LC_ALL=ja_JP.UTF-8 LANG=ja_JP.UTF-8 "$root/usr/bin/inbetween" 2>&1 || true)
echo "$usage" | grep -qF '使い方' || fail "the installed inbetween does not speak Japanese:\n$usage"
echo "Japanese usage: $(echo "$usage" | head -1)"

# The installed sample cut is a cut the installed program can train on.
"$root/usr/bin/inbetween" train "$root/usr/share/inbetween-studio/sample_cut" --model "$work/sample.ibm" \
    --iterations 1 --threads 1 --progress none > "$work/train.log" 2>&1 \
    || { cat "$work/train.log" >&2; fail "training one iteration on the installed sample cut"; }
[ -s "$work/sample.ibm" ] || fail "no model written"
echo "trained one iteration on the installed sample cut"

# A line-art cut too short to check a correction learned from it starts
# from the installed line-art model (not the copy in the source tree).
mkdir -p "$work/short_cut"
cp "$root/usr/share/inbetween-studio/sample_cut/A000"[1-5].png "$work/short_cut/"
"$root/usr/bin/inbetween" train "$work/short_cut" --model "$work/short.ibm" \
    --iterations 1 --threads 1 --progress none > "$work/short.log" 2>&1 \
    || { cat "$work/short.log" >&2; fail "training the five-drawing cut"; }
grep -qF "$root/usr/share/inbetween-studio/models/synthetic-line.ibm" "$work/short.log" \
    || { cat "$work/short.log" >&2; fail "the five-drawing cut did not start from the installed line-art model"; }
echo "a short line-art cut starts from the installed line-art model"
