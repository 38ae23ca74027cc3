# The textbook waypoint loop (alpha's five points): deployed by the script at 5 s, henry goes round
# once at 2 m/s and returns home, where it keeps station.
#   forehand run missions/moos/waypoint_loop.yaml
#   forehand plot RUN_DIR henry:NAV.heading henry:NAV.speed -o loop.svg
name: waypoint_loop
id: moos-waypoint-loop
duration: 400
seed: 1
warp: 10
shoreside_port: 7664
script:
  - {at: 5, vessel: henry, command: DEPLOY}

vessels:
  - name: henry
    type: kayak
    port: 7665
    start: {x: 0, y: -20, heading: 180, speed: 0}
    apps: [sim, pid, helm, bridge]
    sim: {rate: 10, turn_rate: 70, thrust_factor: 20, max_deceleration: 0.5}
    pid: {rate: 10, yaw_pid_kp: 0.4, yaw_pid_kd: 0.1, yaw_pid_ki: 0, speed_factor: 20}
    helm:
      rate: 4
      domain: {course_min: 0, course_max: 359, course_step: 1, speed_min: 0, speed_max: 5, speed_step: 0.2}
      behaviors:
        - type: waypoint
          name: loop
          mode: SURVEYING
          points: [[60, -40], [60, -160], [150, -160], [180, -100], [150, -40]]
          speed: 2
          capture_radius: 10
          slip_radius: 20
          lead: 8
          on_complete: RETURN
        - {type: return, name: home, mode: RETURNING, speed: 2, capture_radius: 5, slip_radius: 15, on_complete: STATION}
        - {type: station_keep, name: station, mode: STATION-KEEPING}
