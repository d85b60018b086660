#!/usr/bin/env bash
# Builds this machine's own Qt 6 base (the Debian source of the installed libqt6core6
# version, Debian's patches applied) with ThreadSanitizer into .deps/qt-tsan, for the tsan
# preset: its tests load these libraries instead of the system's (LD_LIBRARY_PATH in
# CMakePresets.json), so that TSan sees Qt's own locks, queues and thread pool. Only the
# modules the app uses are built (Core, Gui, Widgets, OpenGL, OpenGLWidgets, Test) and the
# offscreen platform. Built once (about an hour on two cores, 1.5 GB of disk while building);
# a second run only checks; `--check` checks without building. Not needed by CI or by any
# other preset. docs/reliability.md.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
deps="$here/.deps"
prefix="$deps/qt-tsan"
stamp="$prefix/.payload-studio-built"
# shellcheck source=SCRIPTDIR/lib/debian-source.sh
. "$here/scripts/lib/debian-source.sh"
# shellcheck source=SCRIPTDIR/lib/debian-packages.sh
. "$here/scripts/lib/debian-packages.sh"

# The source version (a binary-only rebuild's "+bN" is not part of it).
version=$(dpkg-query -W -f='${source:Version}' libqt6core6 2>/dev/null || true)
[ -n "$version" ] || { echo "qt-tsan: libqt6core6 is not installed (run scripts/deps.sh)" >&2; exit 1; }
upstream=${version%%+*}
upstream=${upstream%%-*}

intact() {
  [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$version" ] && [ -f "$prefix/lib/libQt6Widgets.so.6" ] \
    && [ -f "$prefix/plugins/platforms/libqoffscreen.so" ]
}
if intact; then
  echo "qt-tsan: $prefix holds Qt $version built with ThreadSanitizer" >&2
  exit 0
fi
# `--check`: only say whether it is there (scripts/test.sh asks before a tsan run).
if [ "${1:-}" = --check ]; then
  if [ -f "$stamp" ]; then
    echo "qt-tsan: $prefix was built from Qt $(cat "$stamp"), not the installed $version: run scripts/qt-tsan.sh" >&2
  else
    echo "qt-tsan: no ThreadSanitizer-built Qt in $prefix (scripts/qt-tsan.sh builds it)" >&2
  fi
  exit 1
fi

fail() { echo "qt-tsan: $1" >&2; exit 1; }
# What qtbase's configure looks for, beyond scripts/deps.sh (whose packages it also needs).
install_debian_packages qt-tsan dpkg-dev cmake ninja-build g++ pkg-config \
  libgl-dev libglib2.0-dev libicu-dev libdouble-conversion-dev libpcre2-dev libb2-dev libzstd-dev \
  zlib1g-dev libfreetype-dev libfontconfig-dev libharfbuzz-dev libpng-dev libjpeg-dev libxkbcommon-dev

work="$deps/qt-tsan-work"
mkdir -p "$work"
dsc="$work/qt6-base_${version#*:}.dsc"
if [ ! -f "$dsc" ]; then
  uri=$(debian_archive_uri)
  [ -n "$uri" ] || fail "no Debian archive found in the apt sources"
  codename=$(. /etc/os-release && echo "${VERSION_CODENAME:-}")
  [ -n "$codename" ] || fail "no VERSION_CODENAME in /etc/os-release"
  echo "qt-tsan: fetching the source of qt6-base $version ($codename)" >&2
  debian_source_lists "$work/apt" "$uri" "$codename" "$codename-updates" \
    || debian_source_lists "$work/apt" "$uri" "$codename" \
    || fail "apt-get update of the private source list failed"
  # apt checks every file against the signed source index.
  ( cd "$work" && apt-get "${debian_apt_options[@]}" -q --download-only source "qt6-base=$version" >&2 ) \
    || fail "the archive has no source of qt6-base $version"
fi

src="$work/qtbase-everywhere-src-$upstream"
if [ ! -f "$src/CMakeLists.txt" ]; then
  rm -rf "$src"
  ( cd "$work" && dpkg-source -x "$dsc" "$src" >&2 ) || fail "dpkg-source could not unpack $dsc"
fi

# Debian's own feature choices where they change what the app sees (glib event loop, ICU,
# desktop OpenGL); off what the app does not load (SQL, network, D-Bus, print support,
# xcb: the tests use the offscreen platform). RelWithDebInfo keeps Qt's frames named in
# TSan's reports.
build="$work/build"
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$src" -B "$build" -G Ninja \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_INSTALL_PREFIX="$prefix" \
  -DFEATURE_sanitize_thread=ON -DBUILD_WITH_PCH=OFF \
  -DQT_BUILD_EXAMPLES=OFF -DQT_BUILD_TESTS=OFF -DQT_BUILD_BENCHMARKS=OFF \
  -DFEATURE_sql=OFF -DFEATURE_network=OFF -DFEATURE_dbus=OFF -DFEATURE_printsupport=OFF \
  -DFEATURE_opengl=ON -DINPUT_opengl=desktop -DFEATURE_vulkan=OFF -DFEATURE_xcb=OFF -DFEATURE_xlib=OFF \
  -DFEATURE_concurrent=OFF -DFEATURE_glib=ON -DFEATURE_icu=ON \
  -DFEATURE_rpath=OFF -DFEATURE_relocatable=OFF -DFEATURE_mimetype_database=OFF \
  -DFEATURE_system_textmarkdownreader=OFF \
  "${launcher[@]}" >&2 || fail "configuring Qt failed (see the output above)"
# Only the libraries and the plugin the tests load (not qmake, the other tools and plugins),
# taken from the build folder: the tests find them through LD_LIBRARY_PATH and QT_PLUGIN_PATH.
jobs=$(nproc 2>/dev/null || echo 2)
cmake --build "$build" -j"$jobs" --target Core Gui Widgets OpenGL OpenGLWidgets Test QOffscreenIntegrationPlugin >&2 \
  || fail "building Qt failed (see the output above)"
rm -rf "$prefix"
mkdir -p "$prefix/lib" "$prefix/plugins/platforms"
for module in Core Gui Widgets OpenGL OpenGLWidgets Test; do
  cp -a "$build/lib/libQt6$module.so"* "$prefix/lib/"
done
cp -a "$build/plugins/platforms/libqoffscreen.so" "$prefix/plugins/platforms/"
echo "$version" > "$stamp"
intact || fail "the build finished but $prefix is incomplete"
rm -rf "$work"
echo "qt-tsan: built Qt $version with ThreadSanitizer into $prefix" >&2
