# Footprint of a floating target in the water plane, in the header's frame (`map`, ENU).
std_msgs/Header header
geometry_msgs/Point[3] corners  # [m] three consecutive corners c0, c1, c2 of the rectangle;
                                #     c0->c1 is the length side, c1->c2 the width side
geometry_msgs/Pose pose         # centre [m] and orientation (yaw about +z, length axis = +x)
float64 length_m                # [m] |c1 - c0|
float64 width_m                 # [m] |c2 - c1|
float64 height_m                # [m] freeboard above the waterline (from config or estimate)
float64 draft_m                 # [m] depth below the waterline
