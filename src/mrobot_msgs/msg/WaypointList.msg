# An ordered list of waypoints (a trajectory) for one vehicle. The vehicle follows them in
# order; a new list replaces the old one.
std_msgs/Header header
string vehicle
mrobot_msgs/Waypoint[] waypoints
