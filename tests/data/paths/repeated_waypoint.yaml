# Invalid: waypoints[2] repeats waypoints[1] (tests/common/path/test_path_file.cpp).
frame: enu
closed: false
v_d: 19.0
waypoints:
  - [0.0, 0.0]
  - [100.0, 50.0]
  - [100.0, 50.0]
  - [200.0, 0.0]
  - [300.0, 80.0]
