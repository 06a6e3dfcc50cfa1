# The HIL vehicle, one source of truth: the actuator box of the paper's HIL test (section 5.3,
# 10 <= u_v <= 18 m/s, |u_w| <= 0.6 rad/s) and the airframe flown on it. Given to the planner
# (which refuses a mission whose box this airframe cannot hold) and to the sim (which flies it),
# by deploy/launch/fly_fixed_wing.yaml and deploy/experiments/paper/run.py alike.
#
# The airframe: the Aerosonde of Beard & McLain (docs/aircraft.md) built lighter. The published
# 13.5 kg one trims no slower than 14.5 m/s, so its autopilot holds nothing below 16 m/s and
# every command in the bottom of the box would be flown faster than commanded. At 5 kg (inertia
# scaled with the mass) the slowest level trim is 8.85 m/s (alpha 0.29 rad at 10 m/s, under the
# autopilot's 0.38 rad stall limit): airspeed_min 9.5 m/s (1.07 x) holds the whole box.
/**:
  ros__parameters:
    box: {v_min: 10.0, v_max: 18.0, w_max: 0.6}
    fixed_wing:
      airspeed_min: 9.5     # [m/s] the autopilot raises slower commands to this (sim); a box below is refused (planner)
      airspeed_max: 30.0    # [m/s] and lowers faster ones to this
sim:
  ros__parameters:
    fixed_wing:
      mass: 5.0             # [kg]; inertia scales with it
      design_airspeed: 15.0 # [m/s] the trim the autopilot gains are designed at: the HIL path's v_d
