<!-- Underwater search for static targets (thesis ch. 4): one UUV, the ROC (or camera)
     sensor, and mrobot planning with information payouts.
     roslaunch launch/search.launch env:=gradient planner:=qlearning seed:=3 rviz:=true -->
<launch>
  <arg name="env" default="snr3" doc="snr3 | snr1 | gradient | zoned | random[:SEED] | path to a map .yaml/.csv"/>
  <arg name="planner" default="qlearning" doc="qlearning | greedy | boustrophedon"/>
  <arg name="seed" default="1" doc="targets, sensor draws and planner RNG"/>
  <arg name="sensor" default="roc" doc="roc (ROC-model draws) | camera (rendered seabed + AprilTag detector)"/>
  <arg name="config" default="$(dirname)/../config/search/search_defaults.yaml" doc="mission YAML (search_planner::MissionConfig)"/>
  <arg name="overlay" default="" doc="optional second YAML laid over config"/>
  <arg name="uuv_config" default="$(dirname)/../config/search/uuv1.yaml"/>
  <arg name="rate" default="20" doc="sim time runs this many times faster than real time (a ceiling with lockstep)"/>
  <arg name="lockstep" default="true" doc="the sim clock waits for mrobot's planning ticks (plans sent at the same sim time at any rate)"/>
  <arg name="record" default="false" doc="true: record the mission to a bag (see bag, record_topics)"/>
  <arg name="bag" default="mrobot/search.bag" doc="record:=true writes here; a relative path is relative to ROS_HOME (~/.ros), where the recorder runs"/>
  <arg name="rviz" default="false" doc="true: open rviz with the mission's view (its config in rviz/)"/>
  <arg name="autostart" default="true" doc="false: the mission waits for a goal on /mrobot/mission_control"/>

  <!-- what record:=true writes: everything replay and bag_report need, no /clock (replay makes
       its own); the camera stream only in camera mode -->
  <arg name="record_topics" default="$(eval '/tf /tf_static /rosout mrobot/status uuv1/odom uuv1/ground_truth/odom uuv1/ground_truth/path uuv1/waypoints uuv1/waypoint_reached search/detections search/belief search/payout search/plan search/truth' + (' uuv1/camera/image_raw' if sensor == 'camera' else ''))" doc="what record:=true records (a space-separated topic list)"/>
  <arg name="clock" default="true" doc="false: another launch (a second team) runs the one sim clock"/>
  <param name="/use_sim_time" value="true"/>
  <node if="$(arg clock)" pkg="vehicle_sims" type="sim_clock_node" name="sim_clock">
    <param name="rate" value="$(arg rate)"/>
    <param name="step_s" value="0.05"/>
    <rosparam if="$(arg lockstep)" param="lockstep_clients">[mrobot]</rosparam>
    <!-- sim time starts once the recorder records every topic: the bag holds the whole mission -->
    <param if="$(arg record)" name="hold_for_recorder" value="recorder"/>
    <param if="$(arg record)" name="hold_for_topics" value="$(arg record_topics)"/>
  </node>
  <group ns="uuv1">
    <node pkg="vehicle_sims" type="vehicle_sim_node" name="sim" required="true">
      <rosparam command="load" file="$(arg uuv_config)"/>
    </node>
  </group>

  <node if="$(eval sensor == 'roc')" pkg="world_sims" type="search_sensor_node" name="search_sensor">
    <param name="config" value="$(arg config)"/>
    <param name="overlay" value="$(arg overlay)"/>
    <param name="env" value="$(arg env)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="uuv" value="uuv1"/>
    <param name="default_acceptance_radius_m" value="3.0"/>
  </node>
  <include if="$(eval sensor == 'camera')" file="$(dirname)/search_camera.launch">
    <arg name="config" value="$(arg config)"/>
    <arg name="overlay" value="$(arg overlay)"/>
    <arg name="env" value="$(arg env)"/>
    <arg name="seed" value="$(arg seed)"/>
  </include>

  <node pkg="mrobot" type="mrobot_node" name="mrobot" required="false" output="screen" clear_params="true">
    <param name="mission" value="search"/>
    <param name="autostart" value="$(arg autostart)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <param name="config" value="$(arg config)"/>
    <param name="overlay" value="$(arg overlay)"/>
    <param name="env" value="$(arg env)"/>
    <param name="planner" value="$(arg planner)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="vehicle" value="uuv1"/>
    <param name="depth_m" value="10.0"/>
    <param name="acceptance_radius_m" value="3.0"/>
  </node>

  <node if="$(arg record)" pkg="mrobot" type="record_mission" name="recorder" cwd="ROS_HOME"
        args="$(arg record_topics)">
    <env name="MROBOT_BAG" value="$(arg bag)"/>  <!-- one argument, whatever the path holds -->
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(dirname)/../rviz/search.rviz"/>
</launch>
