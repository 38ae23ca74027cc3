# The thesis's ownship among recorded traffic: nelson of batch 4 (MISSION.md; missions/thesis/batch4.yaml)
# shuttles along y = -75 between x = -100 and 270 with its density app, DensityCount and AvdColregs,
# while the shoreside AIS app (forehand-ais) replays an AIS archive of ships crossing the lane
# x 60..110 as contacts. The contacts travel the comms relay like any vessel (comms range 500 m), so
# nelson's density app and AvdColregs act on them, and the collision detector counts them
# (ignore_groups: contacts, so only nelson-contact pairs count, as in the thesis).
# lane_traffic.csv is in the MarineCadastre archive format; its traffic is synthetic (written by
# scripts/ais_lane_traffic.py: see there why), read by exactly the path a real archive takes.
#   forehand run missions/ais/lane.yaml
#   forehand launch missions/ais/lane.yaml --warp 10
name: ais_lane
id: ais_lane
duration: 1800
seed: 13
warp: 10
shoreside_port: 7660
origin: {lat: 55.70, lon: 12.60}   # local (0, 0), MOOS LatOrigin / LongOrigin
traffic:
  file: lane_traffic.csv
  start: 2024-05-01T10:00:00Z      # recording time at mission time 0
  max_interpolation_gap: 120
  dead_reckon_limit: 60
  group: contacts
shoreside:
  comms: {comms_range: 500, critical_range: 30, stale_time: 5}
  collisions: {encounter_range: 50, near_miss_range: 10, collision_range: 5, ignore_groups: contacts}

vessels:
  - name: nelson
    type: kayak
    group: own
    port: 7661
    start: {x: -100, y: -75, heading: 93, speed: 0}
    sim: {rate: 10, report_rate: 2, turn_rate: 70, thrust_factor: 20, max_deceleration: 0.5}
    pid: {rate: 10, yaw_pid_kp: 0.4, yaw_pid_kd: 0.1, yaw_pid_ki: 0, yaw_pid_integral_limit: 0.07,
          maxrudder: 100, maxthrust: 100, speed_factor: 20}
    density: {rate: 2, method: exact, step_size: 1, max_speed: 5, range_limit: 45, contact_max_age: 30}
    helm:
      rate: 4
      start_deployed: true
      contacts: {contact_max_age: 60}
      domain: {course_min: 0, course_max: 359, course_step: 1, speed_min: 0, speed_max: 5, speed_step: 0.2}
      behaviors:
        - {type: waypoint, name: waypt_shuttle, mode: SURVEYING, points: [[270, -75], [-100, -75]], speed: 2.3,
           capture_radius: 10, slip_radius: 20, lead: 8, capture_line: true, repeat: forever}
        - {type: density_count, name: density_count, pwt: 200, polygon: "60,90:110,90:110,-270:60,-270",
           transition_distance: 35, transition_period: 60, transit_speed: 2.3}
        - {type: avd_colregs, name: avdcol_, mode: SURVEYING, pwt: 300, completed_dist: 45, max_util_cpa_dist: 20,
           min_util_cpa_dist: 10, pwt_inner_dist: 10, pwt_outer_dist: 35}
