# Sourced (from the repository root) by the scripts that launch a mission for a figure: builds the
# apps, then re-runs the calling script with its arguments in a network namespace of its own, with
# multicast routed over lo (PLATFORM.md), so its udpm traffic meets no other launch.
if [ "${FOREHAND_IN_NETNS:-}" != 1 ]; then
  scripts/setup.sh apps > /dev/null
  exec unshare -rn env FOREHAND_IN_NETNS=1 bash "$0" "$@"
fi
ip link set lo up
ip route add 224.0.0.0/4 dev lo
