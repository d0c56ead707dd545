#!/usr/bin/env bash
# Installs the Debian 12 packages caliber builds and runs with, if any is missing.
# Runs as root, or through sudo when that is available.
# Usage: scripts/setup-debian.sh [--fuzz | --report]
#   --fuzz: also clang and libFuzzer, for scripts/fuzz.sh
#   --report: also headless Chromium, for the test that renders report.html (skipped without it)
set -euo pipefail

packages=(
  g++ make cmake pkg-config          # toolchain
  libeigen3-dev libyaml-cpp-dev      # linear algebra, configuration
  libnlopt-dev libnlopt-cxx-dev      # optimizer back end (NLopt)
  coinor-libipopt-dev                # optimizer back end (Ipopt)
  libcli11-dev                       # command line
  nlohmann-json3-dev                 # JSON outputs
  libpugixml-dev libzip-dev zlib1g-dev  # RockSim .rse and OpenRocket .ork (a zip of XML) import
  catch2 libbenchmark-dev            # tests, benchmarks
  gnuplot-nox                        # plots (PNG) from the CSV outputs
  libopenmpi-dev openmpi-bin         # optional: Monte Carlo across processes (mpirun)
)
if [ "${1:-}" = "--fuzz" ]; then
  # clang 14 with its runtimes (libFuzzer, ASan, UBSan) and its OpenMP, for the fuzz targets.
  packages+=(clang-14 libclang-rt-14-dev libomp-14-dev)
fi
if [ "${1:-}" = "--report" ]; then
  packages+=(chromium fonts-dejavu-core)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

if [ "$(id -u)" -eq 0 ]; then
  sudo=()
elif command -v sudo >/dev/null 2>&1; then
  sudo=(sudo)
else
  echo "setup-debian.sh: these packages are missing and I am not root: ${missing[*]}" >&2
  exit 1
fi
echo "setup-debian.sh: installing ${missing[*]}" >&2
"${sudo[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
