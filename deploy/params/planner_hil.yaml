# curvetrack-planner: the HIL mission of Table 2 (closed path, 10 <= u_v <= 18).
planner:
  ros__parameters:
    path_file: ../paths/hil.yaml
    box: {v_min: 10.0, v_max: 18.0, w_max: 0.6}
