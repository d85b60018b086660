#!/usr/bin/env bash
# Installs what Payload Studio needs on Debian 12 and builds Qwt for Qt 6 when the system
# has none. Idempotent: a second run only checks. Usable as root or as a user with sudo.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

# Debian 12 packages. SUNDIALS pulls in MPI/PETSc/hypre: the first install is large.
packages=(
  cmake ninja-build g++ make pkg-config ccache bzip2 ca-certificates
  qt6-base-dev qt6-base-dev-tools qt6-svg-dev libqt6opengl6-dev libgl-dev
  libeigen3-dev libsundials-dev liburdfdom-dev libtinyxml-dev libassimp-dev nlohmann-json3-dev libcli11-dev
  googletest libgtest-dev libbenchmark-dev liborocos-kdl-dev coinor-libipopt-dev
  xvfb xauth
  clang libclang-rt-14-dev
)

# shellcheck source=SCRIPTDIR/lib/debian-packages.sh
. "$here/scripts/lib/debian-packages.sh"
install_debian_packages deps "${packages[@]}"

"$here/scripts/qwt.sh"
