#!/bin/sh
# Open MPI's launch agent for test hosts (network namespaces), in place of ssh:
#   mpirun --mca plm_rsh_agent launch_scripts/lib/netns_mpi_agent.sh --host ADDR1,ADDR2 ...
# Open MPI calls it as `agent HOST COMMAND...` to start its daemon on HOST; this runs COMMAND in
# the namespace of HOST, looked up in the file $BILATERAL_NETNS_HOSTS (lines "ADDRESS NAMESPACE").
# Needs root (ip netns exec). A host that is not in the file is an error, never a fallback.
host="$1"
shift
[ -n "${BILATERAL_NETNS_HOSTS:-}" ] && [ -r "$BILATERAL_NETNS_HOSTS" ] || {
  echo "netns_mpi_agent: set BILATERAL_NETNS_HOSTS to a file of 'ADDRESS NAMESPACE' lines" >&2
  exit 2
}
ns=$(awk -v h="$host" '$1 == h {print $2; exit}' "$BILATERAL_NETNS_HOSTS")
[ -n "$ns" ] || { echo "netns_mpi_agent: host '$host' is not in $BILATERAL_NETNS_HOSTS" >&2; exit 2; }
exec ip netns exec "$ns" /bin/sh -c "$*"
