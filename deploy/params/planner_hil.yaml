# curvetrack-planner: the HIL mission of Table 2 (closed path, v_d 15 m/s from the path file). The
# box (10 <= u_v <= 18) and the airframe limits it is checked against: deploy/params/airframe_hil.yaml.
planner:
  ros__parameters:
    path_file: ../paths/hil.yaml
