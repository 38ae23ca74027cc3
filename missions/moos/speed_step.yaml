# The textbook speed step: henry holds heading 90 at 4 m/s; the script pokes the speed to 1 m/s at
# 40 s and back to 4 m/s at 70 s. The sim's max_deceleration (0.5 m/s^2) sets the slow-down.
#   forehand run missions/moos/speed_step.yaml
#   forehand plot RUN_DIR henry:NAV.speed henry:DESIRED.speed -o speed.svg
name: speed_step
id: moos-speed-step
duration: 100
seed: 1
warp: 10
shoreside_port: 7662
script:
  - {at: 5, vessel: henry, command: DEPLOY}
  - {at: 40, vessel: henry, command: POKE, args: [helm.behaviors.const_spd.speed=1]}
  - {at: 70, vessel: henry, command: POKE, args: [helm.behaviors.const_spd.speed=4]}

vessels:
  - name: henry
    type: kayak
    port: 7663
    start: {x: 0, y: 0, heading: 90, speed: 0}
    apps: [sim, pid, helm, bridge]
    sim: {rate: 10, turn_rate: 70, thrust_factor: 20, max_deceleration: 0.5}
    pid: {rate: 10, yaw_pid_kp: 0.4, yaw_pid_kd: 0.1, yaw_pid_ki: 0, speed_factor: 20}
    helm:
      rate: 4
      domain: {course_min: 0, course_max: 359, course_step: 1, speed_min: 0, speed_max: 5, speed_step: 0.2}
      behaviors:
        - {type: constant_heading, name: const_hdg, mode: SURVEYING, heading: 90}
        - {type: constant_speed, name: const_spd, mode: SURVEYING, speed: 4}
