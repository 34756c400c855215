# One waypoint for a vehicle, in the header's frame (normally `map`, ENU, REP 103/105).
std_msgs/Header header
string vehicle                 # name of the vehicle that should fly/drive/swim it (e.g. "uuv1")
uint32 index                   # position of this waypoint in its mission list (0-based)
geometry_msgs/Point position   # [m] ENU; z is altitude (UAV, >0) or -depth (UUV, <0)
float64 acceptance_radius_m    # [m] the waypoint counts as reached inside this radius (3D)
float64 speed_mps              # [m/s] commanded speed; <= 0 means the vehicle's cruise speed
bool photo                     # true: the UAV takes and publishes a picture when it reaches it
