<!-- Sensor mode `camera` of the search mission (included by search.launch sensor:=camera):
     a simulated downward camera renders the seabed with tag36h11 AprilTags at the hidden
     targets, and the AprilTag detector turns each look's image into a CellDetection.
     For a real camera, drop camera_seabed_sim and remap the detector's `image` input. -->
<launch>
  <arg name="config" default="" doc="mission YAML (unused here; the grid comes from camera_search.yaml)"/>
  <arg name="overlay" default=""/>
  <arg name="env" default="snr3"/>
  <arg name="seed" default="1" doc="the mission's random seed (the same seed gives the same result in ROS and batch)"/>
  <arg name="image" default="uuv1/camera/image_raw"/>
  <!-- the downward camera: x along the optical axis (down), then the REP 103 optical frame -->
  <node pkg="tf2_ros" type="static_transform_publisher" name="uuv1_camera_tf"
        args="0 0 -0.3 0 1.5707963267948966 0 uuv1/base_link uuv1/camera"/>
  <node pkg="tf2_ros" type="static_transform_publisher" name="uuv1_camera_optical_tf"
        args="0 0 0 -1.5707963267948966 0 -1.5707963267948966 uuv1/camera uuv1/camera_optical"/>
  <node pkg="world_sims" type="camera_seabed_sim_node" name="camera_seabed_sim">
    <rosparam command="load" file="$(find search_planner)/config/camera_search.yaml"/>
    <param name="snr_env" value="$(arg env)"/>
    <param name="seed" value="$(arg seed)"/>
  </node>
  <node pkg="search_planner" type="apriltag_detector_node" name="apriltag_detector">
    <rosparam command="load" file="$(find search_planner)/config/camera_search.yaml"/>
    <param name="snr_env" value="$(arg env)"/>
    <param name="seed" value="$(arg seed)"/>
    <remap from="image" to="$(arg image)"/>
  </node>
</launch>
