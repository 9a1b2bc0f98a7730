#!/usr/bin/env bash
# icesim set-up on a Debian 12 machine: installs what is missing (apt-get, as root), builds the
# optimised tree, then either runs the default scenario or the whole test suite.
#   bash tools/bootstrap.sh run     # build and run scenarios/quickstart.yaml
#   bash tools/bootstrap.sh test    # build and run every test (ctest)
#   bash tools/bootstrap.sh build   # set up and build only
set -euo pipefail
cd "$(dirname "$0")/.."

mode="${1:-run}"
packages=(cmake clang g++ ninja-build pkg-config git
  libeigen3-dev libfcl-dev libccd-dev libsundials-dev libfftw3-dev libhdf5-dev libyaml-cpp-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3-h5py python3-numpy python3-matplotlib openmpi-bin libopenmpi-dev)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "icesim: installing ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then
    echo "icesim: missing packages need root: run as root or install them with apt-get" >&2
    exit 2
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

cmake --preset release >/dev/null
cmake --build --preset release

case "$mode" in
  run)
    shift || true
    ./build/release/bin/icesim run scenarios/quickstart.yaml --out icesim-out/quickstart "$@"
    ;;
  test)
    ctest --preset release
    ;;
  build) ;;
  *)
    echo "usage: bash tools/bootstrap.sh [run|test|build]" >&2
    exit 2
    ;;
esac
