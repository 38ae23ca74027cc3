# Thesis batch 5: as batch 4 with legs x -200 <-> 370, 11000 s, ranges 70/15/5, range_limit 70,
# DensityCount pwt 200 / 70 / 120, AvdColregs 300 / 70 / 30 / 10 / 20 / 60.
# Run i of every group draws the same values (common random numbers); see missions/experiments/README.md.
#   forehand batch missions/experiments/batch5.yaml --jobs 2
mission: ../thesis/batch5_density.yaml
seed: 5
ownship: nelson
control: control
draws:
  # nelson: one transit speed for the whole run, used by its waypoint behavior and as the
  # DensityCount behavior's planned transit speed (removed with the behavior in the control group).
  nelson_speed:
    uniform: [1, 5]
    round: 0.1
    at: [vessels.nelson.helm.behaviors.waypt_shuttle.speed, vessels.nelson.helm.behaviors.density_count.transit_speed]
  nelson_heading: {uniform: [80, 100], round: 1, at: vessels.nelson.start.heading}
  # Each contact: start drawn in a 20 x 20 m box (its start position and the waypoint it returns
  # to), destination in the box at the other end of the lane, outbound speed U(1, 5).
  abe_start_x: {uniform: [60, 80], round: 0.1, at: [vessels.abe.start.x, vessels.abe.helm.behaviors.waypt_shuttle.points.1.0]}
  abe_start_y: {uniform: [70, 90], round: 0.1, at: [vessels.abe.start.y, vessels.abe.helm.behaviors.waypt_shuttle.points.1.1]}
  abe_dest_x: {uniform: [60, 80], round: 0.1, at: vessels.abe.helm.behaviors.waypt_shuttle.points.0.0}
  abe_dest_y: {uniform: [-290, -270], round: 0.1, at: vessels.abe.helm.behaviors.waypt_shuttle.points.0.1}
  abe_speed: {uniform: [1, 5], round: 0.1, at: [vessels.abe.helm.behaviors.waypt_shuttle.speed, vessels.abe.helm.behaviors.waypt_shuttle.leg_speeds.0]}
  ben_start_x: {uniform: [90, 110], round: 0.1, at: [vessels.ben.start.x, vessels.ben.helm.behaviors.waypt_shuttle.points.1.0]}
  ben_start_y: {uniform: [70, 90], round: 0.1, at: [vessels.ben.start.y, vessels.ben.helm.behaviors.waypt_shuttle.points.1.1]}
  ben_dest_x: {uniform: [90, 110], round: 0.1, at: vessels.ben.helm.behaviors.waypt_shuttle.points.0.0}
  ben_dest_y: {uniform: [-290, -270], round: 0.1, at: vessels.ben.helm.behaviors.waypt_shuttle.points.0.1}
  ben_speed: {uniform: [1, 5], round: 0.1, at: [vessels.ben.helm.behaviors.waypt_shuttle.speed, vessels.ben.helm.behaviors.waypt_shuttle.leg_speeds.0]}
  cal_start_x: {uniform: [60, 80], round: 0.1, at: [vessels.cal.start.x, vessels.cal.helm.behaviors.waypt_shuttle.points.1.0]}
  cal_start_y: {uniform: [-270, -250], round: 0.1, at: [vessels.cal.start.y, vessels.cal.helm.behaviors.waypt_shuttle.points.1.1]}
  cal_dest_x: {uniform: [60, 80], round: 0.1, at: vessels.cal.helm.behaviors.waypt_shuttle.points.0.0}
  cal_dest_y: {uniform: [70, 90], round: 0.1, at: vessels.cal.helm.behaviors.waypt_shuttle.points.0.1}
  cal_speed: {uniform: [1, 5], round: 0.1, at: [vessels.cal.helm.behaviors.waypt_shuttle.speed, vessels.cal.helm.behaviors.waypt_shuttle.leg_speeds.0]}
  deb_start_x: {uniform: [90, 110], round: 0.1, at: [vessels.deb.start.x, vessels.deb.helm.behaviors.waypt_shuttle.points.1.0]}
  deb_start_y: {uniform: [-270, -250], round: 0.1, at: [vessels.deb.start.y, vessels.deb.helm.behaviors.waypt_shuttle.points.1.1]}
  deb_dest_x: {uniform: [90, 110], round: 0.1, at: vessels.deb.helm.behaviors.waypt_shuttle.points.0.0}
  deb_dest_y: {uniform: [70, 90], round: 0.1, at: vessels.deb.helm.behaviors.waypt_shuttle.points.0.1}
  deb_speed: {uniform: [1, 5], round: 0.1, at: [vessels.deb.helm.behaviors.waypt_shuttle.speed, vessels.deb.helm.behaviors.waypt_shuttle.leg_speeds.0]}
groups:
  control: {runs: 42, unset: [vessels.nelson.helm.behaviors.density_count]}
  density: {runs: 42}
