# Invalid: the frame is neither enu nor wgs84.
frame: utm
closed: false
v_d: 19.0
waypoints: [[0, 0], [100, 50], [200, 0], [300, 80]]
