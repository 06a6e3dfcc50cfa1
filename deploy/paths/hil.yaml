# The HIL reference path of Wang, Wang & Shen (Drones 2022), Table 2: eight waypoints planned with
# QGroundControl over an experimental airfield. WP 8 repeats WP 1, so the path is closed: a periodic
# cubic B-spline with the seven distinct waypoints as control points, and the VTP loops.
# Converted to local ENU about WP 1 (WGS-84, exact through ECEF; common/path/geodesy.hpp).
#
# v_d: the paper gives no cruise speed for the HIL test, only its speed limits 10 <= u_v <= 18 m/s
# (section 5.3). The training speed 19 m/s (Table 1) lies outside that box and would break Assumption 1
# (v_min < v_d < v_max), so the HIL test flies v_d = 15 m/s: the same 5 m/s above the lower limit as in
# training (19 - 14), 3 m/s below the upper one -- an asymmetric box, the paper's subject.
#
# Geometry (checked by tests/common/path/test_path_file.cpp): length 2913 m, a figure of eight whose
# tightest turn is |kappa| = 0.0183 1/m (R = 54.7 m) near s = 2494 m. Assumption 1 holds with margin:
#   v_d = 15, box 10 < u_v < 18, |u_w| < 0.6:  max |v_d kappa| = 0.274 rad/s (margin 0.33 rad/s)
#   v_d = 19, box 14 < u_v < 24, |u_w| < 0.6:  max |v_d kappa| = 0.348 rad/s (margin 0.25 rad/s)
name: hil
description: Table 2 of the paper, closed figure of eight, WGS-84 waypoints
frame: wgs84
closed: true
v_d: 15.0
waypoints:
  # [latitude, longitude] in degrees
  - [34.0245, 113.7068]  # WP 1 (ENU origin)
  - [34.0288, 113.7032]  # WP 2
  - [34.0240, 113.7012]  # WP 3
  - [34.0198, 113.7040]  # WP 4
  - [34.0282, 113.7096]  # WP 5
  - [34.0247, 113.7114]  # WP 6
  - [34.0212, 113.7106]  # WP 7
  - [34.0245, 113.7068]  # WP 8 = WP 1: closes the path
