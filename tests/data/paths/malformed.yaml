# Invalid YAML: the flow sequence on line 5 is never closed.
frame: enu
closed: false
v_d: 19.0
waypoints: [[0, 0], [100, 50], [200, 0]
