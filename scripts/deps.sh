#!/usr/bin/env bash
# Installs what Payload Studio needs on Debian 12 and builds Qwt for Qt 6 when the system
# has none. Idempotent: a second run only checks. Usable as root or as a user with sudo.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

# Debian 12 packages. SUNDIALS pulls in MPI/PETSc/hypre: the first install is large.
packages=(
  cmake ninja-build g++ make pkg-config ccache bzip2 ca-certificates
  qt6-base-dev qt6-base-dev-tools qt6-svg-dev libqt6opengl6-dev libgl-dev
  libeigen3-dev libsundials-dev liburdfdom-dev libtinyxml-dev libassimp-dev nlohmann-json3-dev
  googletest libgtest-dev libbenchmark-dev liborocos-kdl-dev coinor-libipopt-dev
  xvfb xauth
  clang libclang-rt-14-dev
)

as_root() {
  if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi
}

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ "${#missing[@]}" -gt 0 ]; then
  echo "deps: installing ${#missing[@]} Debian packages: ${missing[*]}" >&2
  as_root apt-get update -q
  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
else
  echo "deps: all Debian packages present" >&2
fi

"$here/scripts/qwt.sh"
