# Estimate of the tracked target's planar state in `map` (ENU).
std_msgs/Header header
geometry_msgs/Point position    # [m] weighted-mean position (z unused = 0)
geometry_msgs/Vector3 velocity  # [m/s]
float64 speed_mps               # [m/s] running-average speed (Eq. 5.1)
float64 heading_rad             # [rad] running-average heading, ENU (0 = east, CCW positive)
float64[16] covariance          # row-major 4x4 covariance of (x [m], y [m], vx [m/s], vy [m/s])
uint32 num_measurements         # how many range measurements have been fused so far
