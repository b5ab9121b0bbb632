#!/usr/bin/env bash
# bench_security.sh [--samples N]: the cost of DDS Security on the control loop, one run each in
# one go: bench_latency (state -> cmd_vel through setpoint_selector and position_controller, and
# the time to discovery) unsecured, with authentication and access control, and with encrypted
# payloads, on a throw-away keystore (keystore.sh init --bench) deleted afterwards. Prints the
# three JSON lines of bench_latency. docs/performance.md, "DDS Security".
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
bin="${BILATERAL_BIN:-$here/../install/bin}"
samples=2000
while [ $# -gt 0 ]; do
  case "$1" in
    --samples) samples="${2:?--samples needs a number}"; shift ;;
    -h|--help) sed -n '2,6p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "bench_security.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
  shift
done
ks="$(mktemp -d)"
trap 'rm -rf "$ks"' EXIT
BILATERAL_BIN="$bin" "$here/keystore.sh" init "$ks/ks" --bench > /dev/null
"$bin/bench_latency" --samples "$samples" | tail -1
"$bin/bench_latency" --samples "$samples" --secure "$ks/ks" | tail -1
"$bin/bench_latency" --samples "$samples" --secure "$ks/ks" --secure-encrypt | tail -1
