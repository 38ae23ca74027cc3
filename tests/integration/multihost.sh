#!/usr/bin/env bash
# The fleet across hosts: four network namespaces ("hosts" shoreside, alder, birch, cedar, each with
# its own address, loopback multicast for its LCM bus) joined by veth pairs on a bridge, inside one
# more namespace, so nothing leaves. Each host runs one group of missions/fleet/hosts.yaml with
# `forehand launch --only GROUP`, all with one --wall0; DDS finds the others by the mission's
# unicast dds_peers on eth0 (dds_interface). From the shoreside host: deploy, status, return reach
# every vessel. Cedar's link is cut (ip link set ... down) for 30 mission seconds and restored: the
# others carry on, comms reports cedar stale then fresh, cedar rejoins with the same processes, and
# every log is whole. Prints the skew, detection and rejoin delays and the messages lost, from the logs.
source "$(dirname "$0")/lib.sh"
in_own_netns "$@"
W=5          # warp: 30 mission s of cut = 6 s of wall time
D=150        # mission seconds
CUT=55       # mission time of the cut; restored 30 mission s later
hosts=(shoreside alder birch cedar)
sed 's/^dds_peers: .*/&\ndds_interface: eth0/' "$SRC/missions/fleet/hosts.yaml" > "$WORK/hosts.yaml"
M="$WORK/hosts.yaml"

# The "network": a bridge in this namespace, one veth pair per host namespace (held by a sleep).
ip link add fh-br0 type bridge
ip link set fh-br0 up
holders=()
for i in "${!hosts[@]}"; do
  unshare -n sleep 600 &
  holders[i]=$!
done
in_host() { local i=$1; shift; nsenter -t "${holders[i]}" -n "$@"; }
launchers=()
cleanup_holders() {  # a failed test stops its launches (each stops its apps) and the namespace holders
  for p in "${launchers[@]}"; do kill -TERM "$p" 2> /dev/null || true; done
  for p in "${launchers[@]}"; do wait "$p" 2> /dev/null || true; done
  for p in "${holders[@]}"; do kill "$p" 2> /dev/null || true; done
}
trap 'cleanup_holders; if [ "${FOREHAND_KEEP_WORK:-}" = 1 ]; then echo "work directory kept: $WORK" >&2; else rm -rf "$WORK"; fi' EXIT
netns_ready() { [ "$(readlink "/proc/$1/ns/net")" != "$(readlink /proc/self/ns/net)" ]; }
for i in "${!hosts[@]}"; do
  wait_until 10 "host namespace $i" netns_ready "${holders[i]}"
  ip link add "fh-v$i" type veth peer name eth0 netns "${holders[i]}"
  ip link set "fh-v$i" master fh-br0 up
  in_host "$i" sh -c "ip link set lo up && ip addr add 10.77.0.$((i + 1))/24 dev eth0 && ip link set eth0 up && ip route add 224.0.0.0/4 dev lo" ||
    fail "cannot set up host ${hosts[i]}"
done

# One epoch for every host: mission time 0 is 4 s from now (each launch listens 1.5 s first).
wall0=$(python3 -c 'import time; print(f"{time.time() + 4:.6f}")')
wait_mission() {  # wait_mission T: until mission time T
  python3 -c "import time; time.sleep(max(0.0, $wall0 + $1 / $W - time.time()))"
}
for i in "${!hosts[@]}"; do
  in_host "$i" "$BIN/forehand" launch "$M" --only "${hosts[i]}" --wall0 "$wall0" --warp "$W" --duration "$D" --out "$WORK/${hosts[i]}" -q \
    > "$WORK/launch_${hosts[i]}.txt" 2>&1 &
  launchers[i]=$!
done
launched() { [ -s "$WORK/$1/launch.json" ]; }
for h in "${hosts[@]}"; do wait_until 30 "$h's launch.json" launched "$h"; done
for h in "${hosts[@]}"; do
  [ "$(json "$WORK/$h/launch.json" "'%.6f' % j['wall0']")" = "$wall0" ] || fail "$h's launch.json has another epoch"
done

# From the shoreside host: deploy reaches every vessel over DDS, and status lists them all moving.
in_host 0 "$BIN/forehand" deploy --vessel all "$M" --timeout 20 > "$WORK/deploy.txt" 2>&1 || fail "deploy: $(cat "$WORK/deploy.txt")"
grep -q "3/3 acknowledged" "$WORK/deploy.txt" || fail "deploy: $(cat "$WORK/deploy.txt")"
surveying() {
  in_host 0 "$BIN/forehand" status "$M" > "$WORK/status.txt" 2>&1 || return 1
  for v in alder birch cedar; do grep -Eq "^$v +ACTIVE:SURVEYING" "$WORK/status.txt" || return 1; done
}
wait_until 60 "status on the shoreside host listing all three surveying" surveying
cp "$WORK/status.txt" "$WORK/status_before.txt"
cedar_pids=$(json "$WORK/cedar/launch.json" '" ".join(str(p["pid"]) for p in j["processes"])')

# Cut cedar's link for 30 mission seconds.
# Mission times of the cut and the restore from the shell's own clock ($EPOCHREALTIME, no process
# to start), taken right before and after each ip command; the cut is the mean of the two.
at_mission() { python3 -c "print(f'{(($1 + $2) / 2 - $wall0) * $W:.3f}')"; }
wait_mission "$CUT"
t_a=$EPOCHREALTIME
ip link set fh-v3 down
t_b=$EPOCHREALTIME
cut_at=$(at_mission "$t_a" "$t_b")
stale_seen() { in_host 0 "$BIN/forehand" status "$M" > "$WORK/status_cut.txt" 2>&1; grep -q "stale vessel: cedar" "$WORK/status_cut.txt"; }
wait_until 20 "the shoreside reporting cedar stale" stale_seen
wait_mission "$(python3 -c "print($cut_at + 30)")"
t_a=$EPOCHREALTIME
ip link set fh-v3 up
t_b=$EPOCHREALTIME
restored_at=$(at_mission "$t_a" "$t_b")
fresh() { in_host 0 "$BIN/forehand" status "$M" > "$WORK/status_after.txt" 2>&1; grep -Eq "^cedar +ACTIVE:SURVEYING" "$WORK/status_after.txt" && ! grep -q "stale vessel: cedar" "$WORK/status_after.txt"; }
wait_until 30 "the shoreside reporting cedar fresh again" fresh
for p in $cedar_pids; do alive "$p" || fail "cedar's process $p did not survive the cut"; done

# Return from the shoreside host reaches every vessel, cedar too (rejoined without a restart).
in_host 0 "$BIN/forehand" return --vessel all "$M" --timeout 20 > "$WORK/return.txt" 2>&1 || fail "return: $(cat "$WORK/return.txt")"
grep -q "3/3 acknowledged" "$WORK/return.txt" || fail "return: $(cat "$WORK/return.txt")"
for i in "${!hosts[@]}"; do
  wait "${launchers[i]}" || fail "${hosts[i]}'s launch failed: $(cat "$WORK/launch_${hosts[i]}.txt")"
done
for v in alder birch cedar; do
  json "$WORK/$v/summary.json" "' '.join(m[1] for m in j['vessels']['$v']['modes'])" | grep -q "ACTIVE:RETURNING" || fail "$v never returned"
done

# The figures, from the logs.
for h in "${hosts[@]}"; do
  "$BIN/forehand" log csv "$WORK/$h/logs/$h.lcmlog" NODE_REPORT$([ "$h" = shoreside ] || echo _LOCAL) > "$WORK/$h.reports.csv" ||
    fail "cannot read $h's log"
done
"$BIN/forehand" log csv "$WORK/shoreside/logs/shoreside.lcmlog" APPCAST > "$WORK/appcast.csv" || fail "cannot read the shoreside's APPCAST"
python3 "$SRC/tests/integration/multihost_figures.py" "$WORK" "$wall0" "$W" "$cut_at" "$restored_at" "$D" || fail "the logs do not hold up"
echo "multihost: ok"
