# Valid syntax, but a 40 m hairpin at v_d = 19 m/s needs far more than w_max = 0.6 rad/s.
frame: enu
closed: false
v_d: 19.0
waypoints:
  - [0.0, 0.0]
  - [300.0, 0.0]
  - [340.0, 20.0]
  - [300.0, 40.0]
  - [0.0, 40.0]
