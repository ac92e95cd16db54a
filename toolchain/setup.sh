#!/usr/bin/env bash
# Installs every Debian package the project needs (idempotent; Debian 12, run as root), and
# the replay page's npm packages (sim/replay/package-lock.json) into sim/replay/node_modules.
# Usage: toolchain/setup.sh
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git ca-certificates
  libeigen3-dev             # fixed-size linear algebra in the core
  cpputest libcpputest-dev  # unit tests
  gcovr                     # coverage reports
  libbenchmark-dev          # Google Benchmark
  libnanoflann-dev          # kd-tree reference for the benchmark
  gnuplot-nox               # PNG figures from the CSV results
  libcli11-dev              # command-line parsing of the tools
  libyaml-cpp-dev           # task files and simulation scenarios
  nlohmann-json3-dev        # JSON summaries of the simulation
  libssl-dev                # SHA-256 of code generation inputs
  libmatio-dev              # the LASA dataset's MATLAB files
  clang libclang-rt-14-dev  # libFuzzer targets of the parsers
  clang-format clang-tidy   # the test command's lint (.clang-format, .clang-tidy)
  liburdfdom-dev            # robot descriptions (URDF)
  liborocos-kdl-dev         # independent reference for the generated dynamics
  libsimbody-dev            # the second reference, and the simulated plant
  gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib  # the firmware
  qemu-system-arm           # runs the firmware image (mps2-an500)
  python3-scapy             # an independent decoder of the frames on the emulated Ethernet
  python3-yaml              # the teaching family writes its scenario variants (sim/teaching_family.py)
  python3-dev pybind11-dev  # the Python module (python/)
  python3-numpy python3-matplotlib python3-pandas python3-pytest  # its arrays, figures, tables and tests
  libsundials-dev           # CVODE: the passivity suite's task-space plant
  libz3-dev                 # SMT proofs of the tank and authority bounds
  gappa                     # the proof of the tank step's rounding bound (verification/proofs)
  cvc5                      # the second solver of the SMT proofs
  libnlopt-cxx-dev libnlopt-dev  # SEDS and LPV-DS learning (LASA benchmark)
  libdsdp-dev               # the semidefinite programs of LPV-DS (LASA benchmark)
  chromium                  # the replay page's tests in a real browser (headless)
  munge slurmctld slurmd slurm-client  # the cluster test: a one-node Slurm (verification/cluster)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

# Node.js and npm bundle and test the replay page; Debian's unless the machine has its own.
command -v node > /dev/null && command -v npm > /dev/null || missing+=(nodejs npm)

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
elif [ "$(id -u)" -ne 0 ]; then
  echo "setup: missing packages (${missing[*]}); run as root to install them" >&2
  exit 1
else
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The replay page's libraries (three.js, urdf-loader, uPlot) and its test's (esbuild,
# playwright-core, pngjs), as the lock file pins them; again only when the lock file changed.
replay="$(dirname "$0")/../sim/replay"
if cmp -s "$replay/package-lock.json" "$replay/node_modules/.tandem-lock.json"; then
  echo "setup: npm packages of sim/replay present"
else
  echo "setup: npm ci in sim/replay"
  (cd "$replay" && npm ci --no-audit --no-fund --loglevel=error)
  cp "$replay/package-lock.json" "$replay/node_modules/.tandem-lock.json"
fi
