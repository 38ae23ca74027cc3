# The thesis's five-vessel geometry as a live mission (../shared/MISSION.md, batch 5/6 legs):
# ownship nelson shuttles west <-> east along y = -75 across a traffic lane (x 60..110) in
# which abe, ben, cal and deb shuttle north <-> south. Speeds are fixed representative draws
# (randomisation comes with the batch runner). No COLREGS avoidance yet: this is the fleet
# demo of the shoreside group, comms and collision detection.
#   forehand launch missions/fleet/five.yaml --warp 10      then      forehand deploy missions/fleet/five.yaml
name: five
id: five
duration: 1800
warp: 10
shoreside_port: 7700
shoreside:
  comms: {comms_range: 500, critical_range: 30, stale_time: 5}
  collisions: {encounter_range: 70, near_miss_range: 15, collision_range: 5, ignore_groups: contacts}
  viewer: {}   # forehand-viewer: the launch prints its address (127.0.0.1:8480 or the next free port)
vessels:
  - name: nelson
    type: ship
    group: ownship
    port: 7701
    start: {x: -250, y: -75, heading: 90, speed: 0}
    helm:
      start_deployed: false
      behaviors:
        - {type: waypoint, name: shuttle, mode: SURVEYING, points: [[420, -75], [-250, -75]], speed: 2.3,
           capture_radius: 10, slip_radius: 20, lead: 8, capture_line: true, repeat: forever}
        - {type: return, name: home, mode: RETURNING, speed: 2.3}
        - {type: station_keep, name: station, mode: STATION-KEEPING}
  - name: abe
    type: kayak
    group: contacts
    port: 7702
    start: {x: 70, y: 80, heading: 180, speed: 0}
    helm:
      start_deployed: false
      behaviors:
        - {type: waypoint, name: shuttle, mode: SURVEYING, points: [[70, -280], [70, 80]], speed: 1.7,
           capture_radius: 10, slip_radius: 20, lead: 8, capture_line: true, repeat: forever}
        - {type: return, name: home, mode: RETURNING, speed: 1.7}
        - {type: station_keep, name: station, mode: STATION-KEEPING}
  - name: ben
    type: kayak
    group: contacts
    port: 7703
    start: {x: 100, y: 80, heading: 180, speed: 0}
    helm:
      start_deployed: false
      behaviors:
        - {type: waypoint, name: shuttle, mode: SURVEYING, points: [[100, -280], [100, 80]], speed: 3.1,
           capture_radius: 10, slip_radius: 20, lead: 8, capture_line: true, repeat: forever}
        - {type: return, name: home, mode: RETURNING, speed: 3.1}
        - {type: station_keep, name: station, mode: STATION-KEEPING}
  - name: cal
    type: kayak
    group: contacts
    port: 7704
    start: {x: 70, y: -260, heading: 0, speed: 0}
    helm:
      start_deployed: false
      behaviors:
        - {type: waypoint, name: shuttle, mode: SURVEYING, points: [[70, 80], [70, -260]], speed: 2.6,
           capture_radius: 10, slip_radius: 20, lead: 8, capture_line: true, repeat: forever}
        - {type: return, name: home, mode: RETURNING, speed: 2.6}
        - {type: station_keep, name: station, mode: STATION-KEEPING}
  - name: deb
    type: kayak
    group: contacts
    port: 7705
    start: {x: 100, y: -260, heading: 0, speed: 0}
    helm:
      start_deployed: false
      behaviors:
        - {type: waypoint, name: shuttle, mode: SURVEYING, points: [[100, 80], [100, -260]], speed: 1.3,
           capture_radius: 10, slip_radius: 20, lead: 8, capture_line: true, repeat: forever}
        - {type: return, name: home, mode: RETURNING, speed: 1.3}
        - {type: station_keep, name: station, mode: STATION-KEEPING}
