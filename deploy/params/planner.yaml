# curvetrack-planner: the training mission (Table 1 box). Relative files: relative to this file.
planner:
  ros__parameters:
    path_file: ../paths/training.yaml
    v_d: 0.0            # 0: the path file's v_d (19 m/s)
    box: {v_min: 14.0, v_max: 24.0, w_max: 0.6}
    sample_spacing: 5.0
