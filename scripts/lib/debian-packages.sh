# shellcheck shell=bash
# Sourced by scripts/deps.sh and scripts/qt-tsan.sh.
# install_debian_packages TAG PACKAGE...: installs those of the Debian packages that are
# missing (as root, or through sudo), and says which; TAG prefixes the messages.
install_debian_packages() {
  local tag="$1" p
  shift
  local missing=()
  for p in "$@"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  if [ "${#missing[@]}" -eq 0 ]; then
    echo "$tag: all Debian packages present" >&2
    return 0
  fi
  echo "$tag: installing ${#missing[@]} Debian packages: ${missing[*]}" >&2
  local sudo=()
  [ "$(id -u)" -eq 0 ] || sudo=(sudo)
  "${sudo[@]}" apt-get update -q
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
}
