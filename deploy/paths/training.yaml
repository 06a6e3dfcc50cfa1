# The policy-learning path of Wang, Wang & Shen (Drones 2022), section 5.2 / Figure 2a: "five waypoints",
# a third-order (cubic) B-spline. The paper does not list the waypoints; these are our choice:
# a gentle S in local ENU metres -- a right turn, then a left turn of the same shape (the path is
# point-symmetric about (1200, 0)) -- so training sees both curvature signs and nearly straight legs.
# Open path: clamped cubic B-spline through the first and last waypoint; training episodes start at
# random VTP positions along it.
#
# Geometry (checked by tests/common/path/test_path_file.cpp): length 3229 m, tightest turns
# |kappa| = 0.00428 1/m (R = 233 m) at s = 1111 m and s = 2118 m. Assumption 1 at Table 1's values
# (v_d = 19 m/s, 14 < u_v < 24, |u_w| < 0.6 rad/s): max |v_d kappa| = 0.081 rad/s, a margin of
# 0.52 rad/s. The HIL path (hil.yaml) turns about four times tighter (the paper: "larger curvature changes").
name: training
description: Gentle S for policy learning (five waypoints, our choice; the paper does not list them)
frame: enu
closed: false
v_d: 19.0
waypoints:
  # [x east, y north] in metres
  - [0.0, 0.0]
  - [1000.0, 800.0]
  - [1200.0, 0.0]
  - [1400.0, -800.0]
  - [2400.0, 0.0]
