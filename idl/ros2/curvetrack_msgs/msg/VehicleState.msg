# /NS/state — the estimator's vehicle state. QoS: reliable, keep_last 10.
# Field for field idl/VehicleState.idl (tests/idl/ros2_interfaces.py checks it).

uint8 STATUS_OK=0            # the estimate is usable
uint8 STATUS_DEGRADED=1      # usable, with less information (e.g. GNSS dropout)
uint8 STATUS_INITIALIZING=2  # no estimate yet (no fix): the fields are zeros
uint8 STATUS_FAILED=3        # the estimate is not usable

std_msgs/Header header  # stamp = time the estimate is valid at; frame_id "enu"
float64 x               # east [m]
float64 y               # north [m]
float64 psi             # heading (yaw), from +x counter-clockwise [rad]
float64 v               # airspeed [m/s]
float64 psi_rate        # heading rate [rad/s]
float64 wind_x          # estimated wind east [m/s] (0 if not estimated)
float64 wind_y          # estimated wind north [m/s]
float64 course          # ground-velocity direction, from +x counter-clockwise [rad]
float64 ground_speed    # [m/s]
float64[49] covariance  # row-major 7x7 over (x, y, psi, v, psi_rate, wind_x, wind_y)
uint8 status            # STATUS_*
