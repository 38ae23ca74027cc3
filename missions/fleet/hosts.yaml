# One vessel per computer: the shoreside and three vessels, each group on its own machine, joined
# by Cyclone DDS over unicast peers (missions/fleet/README.md, "one vessel per computer").
# Replace the addresses with your machines'; every machine runs the same file:
#   shore$  forehand launch missions/fleet/hosts.yaml --only shoreside --wall0 T --out runs/shore
#   alder$  forehand launch missions/fleet/hosts.yaml --only alder     --wall0 T --out runs/alder
#   ...with one T for all (date -d '+30 sec' +%s on one host), then on the shore host:
#   forehand deploy --vessel all missions/fleet/hosts.yaml
# tests/integration/multihost.sh runs it in four network namespaces with these addresses.
name: hosts
id: hosts
duration: 900
warp: 10
shoreside_port: 7730
dds_peers: 10.77.0.1,10.77.0.2,10.77.0.3,10.77.0.4   # shoreside, alder, birch, cedar
shoreside:
  comms: {comms_range: 400, critical_range: 30, stale_time: 5}
  collisions: {encounter_range: 50, near_miss_range: 10, collision_range: 5}
vessels:
  - name: alder
    type: kayak
    group: red
    port: 7731
    start: {x: -150, y: 0, heading: 90, speed: 0}
    helm:
      start_deployed: false
      behaviors:
        - {type: waypoint, name: shuttle, mode: SURVEYING, points: [[150, 0], [-150, 0]], speed: 2.0,
           capture_radius: 10, slip_radius: 20, lead: 8, capture_line: true, repeat: forever}
        - {type: return, name: home, mode: RETURNING, speed: 2.0}
        - {type: station_keep, name: station, mode: STATION-KEEPING}
  - name: birch
    type: kayak
    group: blue
    port: 7732
    start: {x: 0, y: -150, heading: 0, speed: 0}
    helm:
      start_deployed: false
      behaviors:
        - {type: waypoint, name: shuttle, mode: SURVEYING, points: [[0, 150], [0, -150]], speed: 2.0,
           capture_radius: 10, slip_radius: 20, lead: 8, capture_line: true, repeat: forever}
        - {type: return, name: home, mode: RETURNING, speed: 2.0}
        - {type: station_keep, name: station, mode: STATION-KEEPING}
  - name: cedar
    type: kayak
    group: green
    port: 7733
    start: {x: 100, y: 100, heading: 225, speed: 0}
    helm:
      start_deployed: false
      behaviors:
        - {type: waypoint, name: shuttle, mode: SURVEYING, points: [[-100, -100], [100, 100]], speed: 2.0,
           capture_radius: 10, slip_radius: 20, lead: 8, capture_line: true, repeat: forever}
        - {type: return, name: home, mode: RETURNING, speed: 2.0}
        - {type: station_keep, name: station, mode: STATION-KEEPING}
