{x: 1}: 2
# Thesis batch 6, density group (MISSION.md; reference/thesis-code.md section 3.1).
# nelson shuttles along y = -75 between x = -250 and 420; abe, ben, cal and deb shuttle
# north-south through the lane x 60..110, y -270..90, outbound at their own speed and back at 1.3 m/s.
# The density group adds the DensityCount behavior.
# Every vessel avoids with AvdColregs (pwt 300, completed 70, max_util_cpa 30, min_util_cpa 10,
# pwt_inner 20, pwt_outer 60); the contacts avoid nelson only and ignore each other.
# Shoreside: comms range 500, collision ranges 70 / 15 / 5, only ownship-contact pairs counted.
#
# Fixed representative draws (forehand batch draws them per run): nelson 2.3 m/s, start heading 93;
# contact speeds 1.6 / 1.8 / 1.5 / 4.5 m/s (the thesis's last vspeeds.txt) and x offsets
# 67 / 97 / 61 / 91 (its test_mission draws).
#   forehand run missions/thesis/batch6_density.yaml
name: batch6_density
id: batch6-density
duration: 11000
seed: 6
warp: 15
shoreside_port: 7600
shoreside:
  comms: {comms_range: 500, critical_range: 30, stale_time: 5}
  collisions: {encounter_range: 70, near_miss_range: 15, collision_range: 5, ignore_groups: contacts}

vessels:
  - name: nelson
    type: kayak
    group: own
    port: 7601
    start: {x: -250, y: -75, heading: 93, speed: 0}
    sim: {rate: 10, report_rate: 2, turn_rate: 70, thrust_factor: 20, max_deceleration: 0.5}
    pid: {rate: 10, yaw_pid_kp: 0.4, yaw_pid_kd: 0.1, yaw_pid_ki: 0, yaw_pid_integral_limit: 0.07,
          maxrudder: 100, maxthrust: 100, speed_factor: 20}
    density: {rate: 2, method: exact, step_size: 1, max_speed: 5, range_limit: 70, contact_max_age: 30}
    helm:
      rate: 4
      start_deployed: true
      domain: {course_min: 0, course_max: 359, course_step: 1, speed_min: 0, speed_max: 5, speed_step: 0.2}
      contacts: {contact_max_age: 60}
      behaviors:
        - {type: waypoint, name: waypt_shuttle, mode: SURVEYING, points: [[420, -75], [-250, -75]], speed: 2.3,
           capture_radius: 10, slip_radius: 20, lead: 8, capture_line: true, repeat: forever}
        - {type: density_count, name: density_count, pwt: 200, polygon: "60,90:110,90:110,-270:60,-270",
           transition_distance: 70, transition_period: 120, transit_speed: 2.3}
        - {type: avd_colregs, name: avdcol_, mode: SURVEYING, pwt: 300, completed_dist: 70, max_util_cpa_dist: 30,
           min_util_cpa_dist: 10, pwt_inner_dist: 20, pwt_outer_dist: 60}
  - name: abe
    type: kayak
    group: contacts
    apps: [sim, pid, helm, bridge]  # no pTrafficDensity on the contacts, as in the thesis
    port: 7602
    start: {x: 67, y: 80, heading: 180, speed: 0}
    sim: {rate: 10, report_rate: 2, turn_rate: 70, thrust_factor: 20, max_deceleration: 0.5}
    pid: {rate: 10, yaw_pid_kp: 0.4, yaw_pid_kd: 0.1, yaw_pid_ki: 0, yaw_pid_integral_limit: 0.07,
          maxrudder: 100, maxthrust: 100, speed_factor: 20}
    helm:
      rate: 4
      start_deployed: true
      contacts: {contact_max_age: 60}
      behaviors:
        - {type: waypoint, name: waypt_shuttle, mode: SURVEYING, points: [[67, -280], [67, 80]], speed: 1.6,
           leg_speeds: [1.6, 1.3], capture_radius: 10, slip_radius: 20, lead: 8, capture_line: true, repeat: forever}
        - {type: avd_colregs, name: avdcol_, mode: SURVEYING, pwt: 300, completed_dist: 70, max_util_cpa_dist: 30,
           min_util_cpa_dist: 10, pwt_inner_dist: 20, pwt_outer_dist: 60, match_group: own}
  - name: ben
    type: kayak
    group: contacts
    apps: [sim, pid, helm, bridge]  # no pTrafficDensity on the contacts, as in the thesis
    port: 7603
    start: {x: 97, y: 80, heading: 180, speed: 0}
    sim: {rate: 10, report_rate: 2, turn_rate: 70, thrust_factor: 20, max_deceleration: 0.5}
    pid: {rate: 10, yaw_pid_kp: 0.4, yaw_pid_kd: 0.1, yaw_pid_ki: 0, yaw_pid_integral_limit: 0.07,
          maxrudder: 100, maxthrust: 100, speed_factor: 20}
    helm:
      rate: 4
      start_deployed: true
      contacts: {contact_max_age: 60}
      behaviors:
        - {type: waypoint, name: waypt_shuttle, mode: SURVEYING, points: [[97, -280], [97, 80]], speed: 1.8,
           leg_speeds: [1.8, 1.3], capture_radius: 10, slip_radius: 20, lead: 8, capture_line: true, repeat: forever}
        - {type: avd_colregs, name: avdcol_, mode: SURVEYING, pwt: 300, completed_dist: 70, max_util_cpa_dist: 30,
           min_util_cpa_dist: 10, pwt_inner_dist: 20, pwt_outer_dist: 60, match_group: own}
  - name: cal
    type: kayak
    group: contacts
    apps: [sim, pid, helm, bridge]  # no pTrafficDensity on the contacts, as in the thesis
    port: 7604
    start: {x: 61, y: -260, heading: 0, speed: 0}
    sim: {rate: 10, report_rate: 2, turn_rate: 70, thrust_factor: 20, max_deceleration: 0.5}
    pid: {rate: 10, yaw_pid_kp: 0.4, yaw_pid_kd: 0.1, yaw_pid_ki: 0, yaw_pid_integral_limit: 0.07,
          maxrudder: 100, maxthrust: 100, speed_factor: 20}
    helm:
      rate: 4
      start_deployed: true
      contacts: {contact_max_age: 60}
      behaviors:
        - {type: waypoint, name: waypt_shuttle, mode: SURVEYING, points: [[61, 80], [61, -260]], speed: 1.5,
           leg_speeds: [1.5, 1.3], capture_radius: 10, slip_radius: 20, lead: 8, capture_line: true, repeat: forever}
        - {type: avd_colregs, name: avdcol_, mode: SURVEYING, pwt: 300, completed_dist: 70, max_util_cpa_dist: 30,
           min_util_cpa_dist: 10, pwt_inner_dist: 20, pwt_outer_dist: 60, match_group: own}
  - name: deb
    type: kayak
    group: contacts
    apps: [sim, pid, helm, bridge]  # no pTrafficDensity on the contacts, as in the thesis
    port: 7605
    start: {x: 91, y: -260, heading: 0, speed: 0}
    sim: {rate: 10, report_rate: 2, turn_rate: 70, thrust_factor: 20, max_deceleration: 0.5}
    pid: {rate: 10, yaw_pid_kp: 0.4, yaw_pid_kd: 0.1, yaw_pid_ki: 0, yaw_pid_integral_limit: 0.07,
          maxrudder: 100, maxthrust: 100, speed_factor: 20}
    helm:
      rate: 4
      start_deployed: true
      contacts: {contact_max_age: 60}
      behaviors:
        - {type: waypoint, name: waypt_shuttle, mode: SURVEYING, points: [[91, 80], [91, -260]], speed: 4.5,
           leg_speeds: [4.5, 1.3], capture_radius: 10, slip_radius: 20, lead: 8, capture_line: true, repeat: forever}
        - {type: avd_colregs, name: avdcol_, mode: SURVEYING, pwt: 300, completed_dist: 70, max_util_cpa_dist: 30,
           min_util_cpa_dist: 10, pwt_inner_dist: 20, pwt_outer_dist: 60, match_group: own}
