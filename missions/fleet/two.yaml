# The smallest fleet: two vessels on crossing shuttles, one shoreside.
#   forehand launch missions/fleet/two.yaml --warp 10      then      forehand deploy missions/fleet/two.yaml
name: two
id: two
duration: 900
warp: 10
shoreside_port: 7720
shoreside:
  comms: {comms_range: 300, critical_range: 30, stale_time: 5}
  collisions: {encounter_range: 50, near_miss_range: 10, collision_range: 5}
vessels:
  - name: alder
    type: kayak
    group: red
    port: 7721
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
    port: 7722
    start: {x: 0, y: -150, heading: 0, speed: 0}
    helm:
      start_deployed: false
      behaviors:
        - {type: waypoint, name: shuttle, mode: SURVEYING, points: [[0, 150], [0, -150]], speed: 2.0,
           capture_radius: 10, slip_radius: 20, lead: 8, capture_line: true, repeat: forever}
        - {type: return, name: home, mode: RETURNING, speed: 2.0}
        - {type: station_keep, name: station, mode: STATION-KEEPING}
