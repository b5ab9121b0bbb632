#!/usr/bin/env bash
# One-command setup: installs exactly the Debian 12 packages the project needs (no recommends,
# slim OpenCV), then builds the colcon workspace. Idempotent: when every package is present it
# skips apt entirely, and colcon rebuilds only what changed.
#   launch_scripts/setup.sh [--no-build] [--skip-apt]
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  # build
  build-essential cmake pkg-config python3
  colcon python3-colcon-cmake python3-colcon-test-result python3-colcon-defaults
  python3-colcon-metadata python3-colcon-package-selection python3-colcon-output
  python3-colcon-parallel-executor python3-colcon-library-path python3-colcon-bash
  python3-colcon-recursive-crawl python3-colcon-package-information
  # a ROS 2 user's colcon: packages identified by package.xml (CI builds this way too)
  python3-colcon-ros python3-catkin-pkg
  # the formatting check (.clang-format)
  clang-format
  # DDS
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  # DDS Security: the keystore (launch_scripts/keystore.sh) and the enclave checks (libssl)
  openssl libssl-dev
  # libraries
  libeigen3-dev libyaml-cpp-dev libgtest-dev libgmock-dev libbenchmark-dev
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev libopencv-highgui-dev
  # interop tests (a foreign DDS peer)
  cyclonedds-dev cyclonedds-tools
  # benchmarks only (baseline A*)
  libboost-graph-dev
  # haptic armband firmware (ATmega328P)
  gcc-avr avr-libc simavr libsimavr-dev libelf-dev
  # network tests on test hosts (namespaces, veth, a bridge; packet loss by nftables)
  iproute2 nftables
  # Monte Carlo across processes and machines (mpirun -n N monte_carlo ...)
  libopenmpi-dev openmpi-bin
  # libFuzzer targets of the protocol parsers
  clang libclang-rt-14-dev
)

build=1
apt=1
for a in "$@"; do
  case "$a" in
    --no-build) build=0 ;;
    --skip-apt) apt=0 ;;
    -h|--help) sed -n '2,6p' "$0"; exit 0 ;;
    *) echo "setup.sh: unknown option '$a' (see --help)" >&2; exit 2 ;;
  esac
done

if [ "$apt" = 1 ]; then
  missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
  done
  if [ "${#missing[@]}" -gt 0 ]; then
    echo "setup: installing ${#missing[@]} Debian package(s): ${missing[*]}"
    SUDO=""
    [ "$(id -u)" -ne 0 ] && SUDO="sudo"
    export DEBIAN_FRONTEND=noninteractive
    $SUDO apt-get update -qq
    $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
  else
    echo "setup: all ${#PACKAGES[@]} Debian packages present"
  fi
fi

if [ "$build" = 1 ]; then
  echo "setup: colcon build (merged install in ./install)"
  # The build type of every package is in colcon.meta (read from this directory).
  colcon build --merge-install --event-handlers console_cohesion+
fi
