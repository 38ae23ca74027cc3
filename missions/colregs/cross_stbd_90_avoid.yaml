# COLREGS suite: crossing from starboard, 90 deg, every vessel avoiding.
# Generated from tests/scenarios/support/colregs_suite.cpp (see missions/colregs/README.md).
#   forehand run missions/colregs/cross_stbd_90_avoid.yaml
name: colregs_cross_stbd_90_avoid
duration: 420
shoreside:
  comms: {comms_range: 1000, critical_range: 30, stale_time: 5}
  collisions: {encounter_range: 70, near_miss_range: 15, collision_range: 5}
vessels:
  - name: own
    port: 7801
    group: own
    start: {x: 0, y: -200, heading: 0, speed: 2}
    helm:
      start_deployed: true
      startup_delay: 0
      behaviors:
        - {type: waypoint, name: transit, mode: SURVEYING, points: [[0, 300]], speed: 2, capture_radius: 10, slip_radius: 20, lead: 8, capture_line: true}
        - {type: avd_colregs, name: avdcol_, mode: SURVEYING, pwt: 300, completed_dist: 70, max_util_cpa_dist: 30, min_util_cpa_dist: 10, pwt_inner_dist: 20, pwt_outer_dist: 60}
  - name: tgt1
    port: 7802
    group: tgt1
    start: {x: 200, y: 3.67394e-14, heading: 270, speed: 2}
    helm:
      start_deployed: true
      startup_delay: 0
      behaviors:
        - {type: waypoint, name: transit, mode: SURVEYING, points: [[-600, -1.10218e-13]], speed: 2, capture_radius: 10, slip_radius: 20, lead: 8, capture_line: true}
        - {type: avd_colregs, name: avdcol_, mode: SURVEYING, pwt: 300, completed_dist: 70, max_util_cpa_dist: 30, min_util_cpa_dist: 10, pwt_inner_dist: 20, pwt_outer_dist: 60}
