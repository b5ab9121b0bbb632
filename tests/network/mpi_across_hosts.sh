#!/usr/bin/env bash
# Monte Carlo across two test hosts (launch_scripts/lib/test_hosts.sh: network namespaces,
# veth pairs, a bridge, no default route): mpirun on host 1 starts its daemon on host 2 through
# the netns launch agent (launch_scripts/lib/netns_mpi_agent.sh, in place of ssh), the ranks talk
# TCP across the bridge only (btl self,tcp and the launcher's own traffic on 10.77.0.0/24), and
# the table must equal, byte for byte, the one a single process computes (its CSV, and its JSON
# line but for trials_per_s and ranks). First checked: the ranks really ran on both hosts (each rank names its namespace).
# The same for the fleet sweep: two UAVs sharing the room in every trial (monte_carlo --uavs 2).
# Ends with one JSON line. Needs root, mpirun; exit 77 (skipped) without.
#   mpi_across_hosts.sh MONTE_CARLO [TRIALS]
set -uo pipefail
monte_carlo="$1" trials="${2:-200}"
here="$(cd "$(dirname "$0")" && pwd)"
source "$here/../../launch_scripts/lib/test_hosts.sh"
test_hosts_require_root
command -v mpirun >/dev/null || { echo "SKIPPED: mpirun (openmpi-bin) is not installed"; exit 77; }
test_hosts_trap
test_hosts_create 2
dir="$test_hosts_dir"
printf '10.77.0.1 %s\n10.77.0.2 %s\n' "${test_host[1]}" "${test_host[2]}" > "$dir/hosts"
export BILATERAL_NETNS_HOSTS="$dir/hosts"
mpi=(mpirun --allow-run-as-root --oversubscribe --host 10.77.0.1:2,10.77.0.2:2 -n 4
  --mca plm_rsh_agent "$here/../../launch_scripts/lib/netns_mpi_agent.sh"
  --mca btl self,tcp --mca btl_tcp_if_include 10.77.0.0/24 --mca oob_tcp_if_include 10.77.0.0/24)
# Where the ranks run: each prints the namespace it is in.
on_host 1 timeout 60 "${mpi[@]}" sh -c 'ip netns identify $$' > "$dir/where" 2> "$dir/where.err"
hosts_used=$(sort -u "$dir/where" | wc -l)
[ "$hosts_used" = 2 ] || { echo "the ranks did not run on both hosts:"; cat "$dir/where" "$dir/where.err"; exit 1; }
on_host 1 timeout 300 "${mpi[@]}" "$monte_carlo" --trials "$trials" --threads 1 --csv "$dir/ranks.csv" \
  > "$dir/ranks.json" 2> "$dir/ranks.err" || { echo "mpirun failed:"; tail -5 "$dir/ranks.err"; exit 1; }
"$monte_carlo" --trials "$trials" --threads 1 --csv "$dir/single.csv" > "$dir/single.json" 2> "$dir/single.err" ||
  { echo "monte_carlo failed:"; tail -5 "$dir/single.err"; exit 1; }
same_csv=0 same_json=0
cmp -s "$dir/ranks.csv" "$dir/single.csv" && same_csv=1
# The JSON line but its speed and rank count (the only keys that may differ).
table() { tail -n 1 "$1" | sed -E 's/"trials_per_s":[0-9.e+-]+,?//; s/"ranks":[0-9]+,?//'; }
[ "$(table "$dir/ranks.json")" = "$(table "$dir/single.json")" ] && same_json=1
rows=$(($(wc -l < "$dir/single.csv") - 1))
# The fleet sweep, 24 trials of two UAVs.
on_host 1 timeout 300 "${mpi[@]}" "$monte_carlo" --uavs 2 --trials 24 --threads 1 --csv "$dir/fleet_ranks.csv" \
  > "$dir/fleet_ranks.json" 2> "$dir/fleet_ranks.err" || { echo "mpirun (fleet) failed:"; tail -5 "$dir/fleet_ranks.err"; exit 1; }
"$monte_carlo" --uavs 2 --trials 24 --threads 1 --csv "$dir/fleet_single.csv" > "$dir/fleet_single.json" \
  2> "$dir/fleet_single.err" || { echo "monte_carlo (fleet) failed:"; tail -5 "$dir/fleet_single.err"; exit 1; }
fleet_csv=0 fleet_json=0
cmp -s "$dir/fleet_ranks.csv" "$dir/fleet_single.csv" && fleet_csv=1
[ "$(table "$dir/fleet_ranks.json")" = "$(table "$dir/fleet_single.json")" ] && fleet_json=1
fleet_rows=$(($(wc -l < "$dir/fleet_single.csv") - 1))
echo "{\"hosts\":$hosts_used,\"ranks\":4,\"trials\":$trials,\"csv_rows\":$rows,\"same_csv\":$same_csv,\"same_json\":$same_json,\"fleet\":{\"uavs\":2,\"trials\":24,\"csv_rows\":$fleet_rows,\"same_csv\":$fleet_csv,\"same_json\":$fleet_json}}"
[ "$same_csv" = 1 ] && [ "$same_json" = 1 ] && [ "$rows" -gt 0 ] && [ "$fleet_csv" = 1 ] && [ "$fleet_json" = 1 ] &&
  [ "$fleet_rows" = 48 ]
