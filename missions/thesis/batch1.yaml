# Thesis batch 1 (MISSION.md "Batches"), base mission of missions/experiments/batch1.yaml.
# Groups: control (6), density c=50 (10), density c=70 (4). Lane 300 m long (y -240..60), contact boxes 30 m inward (assumed).
# nelson shuttles along y = -75 between x = -100 and 270 at one transit speed; abe, ben, cal and
# deb shuttle north-south through the lane x 60..110, y -240..60. Run length 18000 s, collision
# ranges 50 / 10 / 5, comms range 120, density range_limit 50, DensityCount pwt 150,
# transition_distance 35, transition_period 60.
# The experiment file draws every random value (speeds, start heading, start and destination
# boxes); the values here are representative fixed draws so the mission also runs on its own.
# The control group removes the DensityCount behavior (the density app keeps running).
# No reactive avoidance in this batch (AvdColregs off).
# The contacts go out at their own speed and come back at 1.3 m/s (leg_speeds).
#   forehand run missions/thesis/batch1.yaml
name: batch1
id: batch1
duration: 18000
seed: 1
warp: 15
shoreside_port: 7600
shoreside:
  comms: {comms_range: 120, critical_range: 30, stale_time: 5}
  collisions: {encounter_range: 50, near_miss_range: 10, collision_range: 5, ignore_groups: contacts}

vessels:
  - name: nelson
    type: kayak
    group: own
    port: 7601
    start: {x: -100, y: -75, heading: 93, speed: 0}
    sim: {rate: 10, report_rate: 2, turn_rate: 70, thrust_factor: 20, max_deceleration: 0.5}
    pid: {rate: 10, yaw_pid_kp: 0.4, yaw_pid_kd: 0.1, yaw_pid_ki: 0, yaw_pid_integral_limit: 0.07,
          maxrudder: 100, maxthrust: 100, speed_factor: 20}
    density: {rate: 2, method: exact, step_size: 1, max_speed: 5, range_limit: 50, contact_max_age: 30}
    helm:
      rate: 4
      start_deployed: true
      domain: {course_min: 0, course_max: 359, course_step: 1, speed_min: 0, speed_max: 5, speed_step: 0.2}
      behaviors:
        - {type: waypoint, name: waypt_shuttle, mode: SURVEYING, points: [[270, -75], [-100, -75]], speed: 2.3,
           capture_radius: 10, slip_radius: 20, lead: 8, capture_line: true, repeat: forever}
        - {type: density_count, name: density_count, pwt: 150, polygon: "60,60:110,60:110,-240:60,-240",
           transition_distance: 35, transition_period: 60, transit_speed: 2.3}
  - name: abe
    type: kayak
    group: contacts
    apps: [sim, pid, helm, bridge]  # no pTrafficDensity on the contacts, as in the thesis
    port: 7602
    start: {x: 67, y: 50, heading: 180, speed: 0}
    sim: {rate: 10, report_rate: 2, turn_rate: 70, thrust_factor: 20, max_deceleration: 0.5}
    pid: {rate: 10, yaw_pid_kp: 0.4, yaw_pid_kd: 0.1, yaw_pid_ki: 0, yaw_pid_integral_limit: 0.07,
          maxrudder: 100, maxthrust: 100, speed_factor: 20}
    helm:
      rate: 4
      start_deployed: true
      behaviors:
        - {type: waypoint, name: waypt_shuttle, mode: SURVEYING, points: [[67, -250], [67, 50]], speed: 1.6,
           leg_speeds: [1.6, 1.3], capture_radius: 10, slip_radius: 20, lead: 8, capture_line: true, repeat: forever}
  - name: ben
    type: kayak
    group: contacts
    apps: [sim, pid, helm, bridge]  # no pTrafficDensity on the contacts, as in the thesis
    port: 7603
    start: {x: 97, y: 50, heading: 180, speed: 0}
    sim: {rate: 10, report_rate: 2, turn_rate: 70, thrust_factor: 20, max_deceleration: 0.5}
    pid: {rate: 10, yaw_pid_kp: 0.4, yaw_pid_kd: 0.1, yaw_pid_ki: 0, yaw_pid_integral_limit: 0.07,
          maxrudder: 100, maxthrust: 100, speed_factor: 20}
    helm:
      rate: 4
      start_deployed: true
      behaviors:
        - {type: waypoint, name: waypt_shuttle, mode: SURVEYING, points: [[97, -250], [97, 50]], speed: 1.8,
           leg_speeds: [1.8, 1.3], capture_radius: 10, slip_radius: 20, lead: 8, capture_line: true, repeat: forever}
  - name: cal
    type: kayak
    group: contacts
    apps: [sim, pid, helm, bridge]  # no pTrafficDensity on the contacts, as in the thesis
    port: 7604
    start: {x: 61, y: -230, heading: 0, speed: 0}
    sim: {rate: 10, report_rate: 2, turn_rate: 70, thrust_factor: 20, max_deceleration: 0.5}
    pid: {rate: 10, yaw_pid_kp: 0.4, yaw_pid_kd: 0.1, yaw_pid_ki: 0, yaw_pid_integral_limit: 0.07,
          maxrudder: 100, maxthrust: 100, speed_factor: 20}
    helm:
      rate: 4
      start_deployed: true
      behaviors:
        - {type: waypoint, name: waypt_shuttle, mode: SURVEYING, points: [[61, 50], [61, -230]], speed: 1.5,
           leg_speeds: [1.5, 1.3], capture_radius: 10, slip_radius: 20, lead: 8, capture_line: true, repeat: forever}
  - name: deb
    type: kayak
    group: contacts
    apps: [sim, pid, helm, bridge]  # no pTrafficDensity on the contacts, as in the thesis
    port: 7605
    start: {x: 91, y: -230, heading: 0, speed: 0}
    sim: {rate: 10, report_rate: 2, turn_rate: 70, thrust_factor: 20, max_deceleration: 0.5}
    pid: {rate: 10, yaw_pid_kp: 0.4, yaw_pid_kd: 0.1, yaw_pid_ki: 0, yaw_pid_integral_limit: 0.07,
          maxrudder: 100, maxthrust: 100, speed_factor: 20}
    helm:
      rate: 4
      start_deployed: true
      behaviors:
        - {type: waypoint, name: waypt_shuttle, mode: SURVEYING, points: [[91, 50], [91, -230]], speed: 4.5,
           leg_speeds: [4.5, 1.3], capture_radius: 10, slip_radius: 20, lead: 8, capture_line: true, repeat: forever}
