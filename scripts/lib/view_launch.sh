# Sourced by the screenshot scripts: view_launch NAME MISSION WORK starts `forehand view` against
# the mission launched into WORK/run and sets `address` (the page's URL with its token) and
# `wall0` (the launch's wall-clock epoch); exits naming NAME if the viewer does not start.
view_launch() {
  local name=$1 mission=$2 work=$3
  for _ in $(seq 300); do [ -s "$work/run/launch.json" ] && break; sleep 0.1; done
  build/bin/forehand view "$mission" --port 0 > "$work/view.txt" 2>&1 &
  for _ in $(seq 100); do grep -q "serving" "$work/view.txt" 2> /dev/null && break; sleep 0.1; done
  address=$(sed -n 's/.* at \(http[^ ]*\)$/\1/p' "$work/view.txt")
  [ -n "$address" ] || { echo "$name: the viewer did not start: $(cat "$work/view.txt")" >&2; exit 1; }
  wall0=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["wall0"])' "$work/run/launch.json")
}
