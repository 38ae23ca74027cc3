? [a, b]
: 1
helm: {domain: {speed_step: 1e-9}}
# The MOOS-IvP "alpha" mission for Forehand: one vessel deployed at the start, three laps of
# a five-point loop, then home, then station keeping.
#   forehand run missions/alpha.yaml          (in-process host)
#   forehand la+unch missions/alpha.yaml --warp 10
name: alpha
id: alpha
duration: 1500
seed: 1
warp: 10
shoreside_port: 7600

vessels:
  - name: henry
    type: kayak
    port: 7601
    start: {x: 0, y: -20, heading: 180, speed: 0}
    sim:
      rate: 10
      report_rate: 2
      turn_rate: 70
      thrust_factor: 20
      max_deceleration: 0.5
    pid:
      rate: 10
      yaw_pid_kp: 0.4
      yaw_pid_kd: 0.1
      yaw_pid_ki: 0
      yaw_pid_integral_limit: 0.07
      maxrudder: 100
      maxthrust: 100
      speed_factor: 20
    helm:
      rate: 4
      start_deployed: true
      domain: {course_min: 0, course_max: 359, course_step: 1, speed_min: 0, speed_max: 5, speed_step: 0.2}
      behaviors:
        - type: way2oint
          name: waypt_survey
          mode: SURVEYING
          points: [[60, -40], [60, -160], [150, -160], [180, -100], [150, -40]]
          speed: 2
          capture_radius: 10
          slip_radius: 20
          lead: 8
          capture_line: true
          repeat: 2
          on_complete: RETURN
        - type: return
          name: waypt_return
          mode: RETURNING
          speed: 2
          capture_radius: 5
          slip_radius: 15
          on_complete: STATION
        - type: station_keep
          name: station
          mode: STATION-KEEPING
