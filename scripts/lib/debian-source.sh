# shellcheck shell=bash
# Sourced by the scripts that fetch a Debian source package (scripts/qwt.sh,
# scripts/qt-tsan.sh). Reads the host of this machine's own apt configuration, never
# writes one into the repository, and keeps apt's lists in a private folder so that the
# system's apt state is not touched.

# The main Debian archive URI of this machine's apt sources (deb822 or one-line form),
# skipping the security archive; empty when there is none.
debian_archive_uri() {
  local uri=""
  if compgen -G "/etc/apt/sources.list.d/*.sources" >/dev/null; then
    uri=$(awk 'tolower($1)=="uris:" {for (i=2;i<=NF;i++) print $i}' /etc/apt/sources.list.d/*.sources \
          | grep -v -- '-security' | grep '/debian/\?$' | head -n 1 || true)
  fi
  if [ -z "$uri" ] && [ -f /etc/apt/sources.list ]; then
    uri=$(awk '$1=="deb" {for (i=2;i<=NF;i++) if ($i ~ /^(https?|ftp|file):/) {print $i; break}}' /etc/apt/sources.list \
          | grep -v -- '-security' | head -n 1 || true)
  fi
  echo "$uri"
}

# debian_source_lists [--no-valid-until] DIR URI SUITE...: a private deb-src list for
# SUITE... of URI in DIR, updated; sets the array `debian_apt_options` for apt-get calls that
# use it. --no-valid-until accepts a Release file past its Valid-Until date (a dated snapshot
# mirror), for these lists only: for a caller whose download is pinned by its own checksum.
debian_source_lists() {
  local valid_until=()
  if [ "${1:-}" = --no-valid-until ]; then
    valid_until=(-o "Acquire::Check-Valid-Until=false")
    shift
  fi
  local dir="$1" uri="$2" suite
  shift 2
  rm -rf "$dir" || return 1
  mkdir -p "$dir/lists/partial" "$dir/cache/archives/partial" "$dir/sources.list.d" || return 1
  : > "$dir/sources.list" || return 1
  for suite in "$@"; do
    echo "deb-src [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] $uri $suite main" >> "$dir/sources.list" \
      || return 1
  done
  debian_apt_options=(-o "Dir::Etc::SourceList=$dir/sources.list" -o "Dir::Etc::SourceParts=$dir/sources.list.d"
                      -o "Dir::State::Lists=$dir/lists" -o "Dir::Cache=$dir/cache" -o "Debug::NoLocking=1"
                      "${valid_until[@]}")
  apt-get "${debian_apt_options[@]}" -q update >&2
}
