#!/bin/sh
# Runs a command inside a private network namespace with multicast routed to
# loopback, so that test runs can never hear each other or anything else.
# Falls back to the host (LCM with ttl=0 stays on the host) where unshare is
# not allowed, or when SWARMSIM_NO_NETNS is set.
if [ -z "${SWARMSIM_NO_NETNS:-}" ] && unshare -n true 2>/dev/null; then
  exec unshare -n sh -c 'ip link set lo up && ip link set lo multicast on &&
                         ip route add 224.0.0.0/4 dev lo && exec "$@"' sh "$@"
fi
exec "$@"
