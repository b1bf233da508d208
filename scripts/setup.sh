#!/usr/bin/env bash
# Installs the Debian 12 (bookworm) packages lpctl needs to build, test and benchmark.
# Does nothing when every package is already installed, so it is cheap to run before each build.
# Run as root (as the README's commands do) or as a user with sudo.
set -euo pipefail

packages=(
  build-essential                # g++ 12, make
  cmake                          # 3.25
  pkg-config
  libsimbody-dev                 # Simbody 3.7: the plants
  liburdfdom-dev                 # URDF robots (lpctl robot --urdf); pulls TinyXML and console_bridge
  libeigen3-dev                  # matrices throughout
  libboost-program-options-dev   # the lpctl command line
  nlohmann-json3-dev             # the run's JSON summary (writer, and tests read it back)
  librsvg2-dev                   # --plot's PNG, rendered in-process from the SVG (librsvg + cairo)
  libglpk-dev                    # reference LP solver (tests, benchmarks, lpctl lp --solver glpk)
  coinor-libclp-dev              # reference LP solver (tests, benchmarks, lpctl lp --solver clp)
  libgtest-dev                   # tests
  libbenchmark-dev               # benchmarks
  valgrind                       #   valgrind/callgrind.h: bench/profile_sample, profile_horizon
  slurmctld                      # the slurm_sweep test: a real single-node Slurm cluster
  slurmd                         #   (tests/slurm/slurm-sweep.sh starts and stops its daemons)
  slurm-client                   #   sbatch, squeue, scontrol, sinfo
  munge                          #   Slurm's authentication daemon
  clang-14                       # CI's fuzz build (libFuzzer targets, tests/fuzz)
  libclang-rt-14-dev             # libFuzzer and the sanitizer runtimes for clang
  chromium                       # the report page test: headless render of index.html
  python3-dev                    # the Python module lpctl (python/): Debian's Python 3.11 headers
  pybind11-dev                   #   its C++ bindings (find_package(pybind11 CONFIG))
  python3-numpy                  #   results and LP data as NumPy arrays
  python3-pytest                 #   its tests (python/tests, run by CTest)
  python3-scipy                  #   tests (sparse matrices) and the benchmark against linprog(highs)
  python3-matplotlib             #   the examples' figures (examples/python)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages already installed"
  exit 0
fi

sudo=()
if [ "$(id -u)" -ne 0 ]; then sudo=(sudo); fi
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update
"${sudo[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
