#!/usr/bin/env bash
# Makes Qwt >= 6.2 for Qt 6 available to CMake (cmake/FindQwt.cmake).
#  - a system Qwt for Qt 6 (libqwt-qt6-dev, or pkg-config Qt6Qwt6) is used as it is;
#  - otherwise Qwt 6.3.0's upstream source is fetched, with apt's own tools, from the
#    source package `qwt` in the unstable suite of the archive this machine's apt already
#    uses (the host is read from the apt configuration, never written here), verified by
#    its pinned SHA-256 and built once into .deps/qwt-6.3.0 (reused while intact).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
deps="$here/.deps"
version=6.3.0
prefix="$deps/qwt-$version"
tarball_name="qwt_$version.orig.tar.bz2"
sha256=dcb085896c28aaec5518cbc08c0ee2b4e60ada7ac929d82639f6189851a6129a
stamp="$prefix/.payload-studio-built"
# shellcheck source=SCRIPTDIR/lib/debian-source.sh
. "$here/scripts/lib/debian-source.sh"

if dpkg-query -W -f='${Status}' libqwt-qt6-dev 2>/dev/null | grep -q "install ok installed" \
   || pkg-config --exists Qt6Qwt6 2>/dev/null; then
  echo "qwt: using the system's Qwt for Qt 6" >&2
  exit 0
fi

intact() {
  [ -f "$stamp" ] && [ -f "$prefix/include/qwt_plot.h" ] && [ -f "$prefix/include/qwt_plot_renderer.h" ] \
    && ls "$prefix"/lib/libqwt.so.* >/dev/null 2>&1 && [ "$(cat "$stamp")" = "$sha256" ]
}
if intact; then
  echo "qwt: $prefix is built" >&2
  exit 0
fi

echo "qwt: no Qwt for Qt 6 on this system; building Qwt $version into $prefix" >&2
rm -rf "$prefix"
mkdir -p "$deps"
tarball="$deps/$tarball_name"

have_tarball() {
  [ -f "$tarball" ] && echo "$sha256  $tarball" | sha256sum -c --status
}

fail_fetch() {
  cat >&2 <<MSG
qwt: could not fetch $tarball_name ($1).
qwt: install Qwt >= 6.2 built for Qt 6 instead, either
       - the distribution package libqwt-qt6-dev (Debian 13 and newer), or
       - Qwt $version's source tarball placed at $tarball (SHA-256 $sha256),
     then run this script again.
MSG
  exit 1
}

if ! have_tarball; then
  rm -f "$tarball"
  uri=$(debian_archive_uri)
  [ -n "$uri" ] || fail_fetch "no Debian archive found in the apt sources"
  echo "qwt: reading the unstable suite's source index" >&2
  # --no-valid-until: a mirror that is a dated snapshot (common behind company proxies) serves
  # a Release file past its Valid-Until date, and apt-get update refuses it as "expired". The
  # date check guards against being served an old index; here the index is only used to find
  # the tarball's URL, and the tarball itself must match the SHA-256 pinned above (apt-helper
  # and have_tarball check it), so an old or replayed index cannot change what is built. The
  # signature of the Release file is still checked. Only this private list is affected: the
  # system's apt sources and state are not touched.
  debian_source_lists --no-valid-until "$deps/apt" "$uri" unstable \
    || fail_fetch "apt-get update of the private source list failed"
  src_uri=$(apt-get "${debian_apt_options[@]}" --print-uris source "qwt=$version-*" 2>/dev/null \
            | grep -o "'[^']*$tarball_name'" | tr -d "'" | head -n 1 || true)
  if [ -z "$src_uri" ]; then
    src_uri=$(apt-get "${debian_apt_options[@]}" --print-uris source qwt 2>/dev/null \
              | grep -o "'[^']*$tarball_name'" | tr -d "'" | head -n 1 || true)
  fi
  [ -n "$src_uri" ] || fail_fetch "the source package qwt does not list $tarball_name"
  /usr/lib/apt/apt-helper download-file "$src_uri" "$tarball" "SHA256:$sha256" >&2 \
    || fail_fetch "download or checksum failed"
  have_tarball || fail_fetch "checksum mismatch"
fi

build="$deps/qwt-build"
rm -rf "$build"
mkdir -p "$build"
tar -xjf "$tarball" -C "$build"
src="$build/qwt-$version"
[ -f "$src/qwtconfig.pri" ] || { echo "qwt: unexpected tarball layout" >&2; exit 1; }

# qwtconfig.pri decides the prefix and the parts built; a prefix given to qmake6 on the
# command line is overridden by it, so the file itself is edited.
sed -i \
  -e "s|^\(\s*QWT_INSTALL_PREFIX\s*=\).*|\1 $prefix|" \
  -e 's|^\(\s*QWT_CONFIG\s*+=\s*QwtDesigner\)|#\1|' \
  -e 's|^\(\s*QWT_CONFIG\s*+=\s*QwtExamples\)|#\1|' \
  -e 's|^\(\s*QWT_CONFIG\s*+=\s*QwtPlayground\)|#\1|' \
  -e 's|^\(\s*QWT_CONFIG\s*+=\s*QwtTests\)|#\1|' \
  -e 's|^\(\s*QWT_CONFIG\s*+=\s*QwtOpenGL\)|#\1|' \
  "$src/qwtconfig.pri"
grep -q "QwtSvg" "$src/qwtconfig.pri" || { echo "qwt: qwtconfig.pri has no QwtSvg switch" >&2; exit 1; }

qmake=$(command -v qmake6 || true)
[ -n "$qmake" ] || qmake=/usr/lib/qt6/bin/qmake
[ -x "$qmake" ] || { echo "qwt: qmake6 not found (install qt6-base-dev-tools)" >&2; exit 1; }

jobs=$(nproc 2>/dev/null || echo 2)
( cd "$src" && "$qmake" qwt.pro >&2 && make -j"$jobs" >&2 && make install >&2 )
echo "$sha256" > "$stamp"
rm -rf "$build"
intact || { echo "qwt: build finished but $prefix is incomplete" >&2; exit 1; }
echo "qwt: built into $prefix" >&2
