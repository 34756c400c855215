<!--
  Multi-domain survey mission (thesis ch. 3): sim clock, UAV/USV/UUV simulators, the UAV nadir
  camera simulator, the CNA range channel (the world's acoustic link USV -> UUV) and
  mrobot_node (mission:=survey), optional bag and rviz.
    roslaunch launch/survey.launch target:=barge|usv|planing_craft|coaster record:=false rate:=10
        [channel:=ideal|acoustic] [usv_mode:=adaptive|station|circle|none] [error_model:=ellipse|ekf]
        [planner:=greedy|horizon] [constrained:=false|true] [lockstep:=true|false]
  lockstep (default): the sim clock waits for the mission's events, the camera's frames and the
  range deliveries, and commands go to the simulators by service, so the result does not depend
  on the rate (the rate is a ceiling). lockstep:=false: free-running clock, commands on topics.
  Configs: config/survey/mission.yaml + target_<target>.yaml (mission and ground truth),
           config/survey/<env>_{uav,usv,uuv}.yaml (vehicle simulators), env = tank | open_water |
           open_water_hull,
           config/survey/channel_acoustic.yaml with channel:=acoustic.
-->
<launch>
  <arg name="target" default="barge"/>
  <arg name="record" default="false" doc="true: record the mission to a bag (see bag, record_topics)"/>
  <arg name="rate" default="10"/>
  <arg name="bag" default="mrobot/survey.bag" doc="record:=true writes here; a relative path is relative to ROS_HOME (~/.ros), where the recorder runs"/>
  <arg name="rviz" default="false" doc="true: open rviz with the mission's view (its config in rviz/)"/>
  <arg name="autostart" default="true" doc="false: the mission waits for a goal on /mrobot/mission_control"/>
  <arg name="image_transport" default="raw" doc="how mrobot takes the camera images: raw | compressed (JPEG, as over a radio link)"/>
  <arg name="usv_mode" default="adaptive"/>
  <arg name="error_model" default="ellipse"/>
  <arg name="planner" default="greedy"/>        <!-- greedy: Algorithm 1; horizon: covariance trace over a horizon -->
  <arg name="constrained" default="false"/>     <!-- true: hard constraints + look-ahead variant -->
  <arg name="channel" default="ideal"/>         <!-- ideal | acoustic (dropouts and delays) -->
  <arg name="start_delay_s" default="0.0"/>
  <arg name="lockstep" default="true" doc="the sim clock waits for the mission (result independent of the rate)"/>
  <arg name="vehicle_step_s" default="0.05" doc="[s] the simulators' step_s (config/survey/*_{uav,usv,uuv}.yaml)"/>
  <arg name="clock_step_s" default="0.1" doc="[s] sim clock tick under lockstep (mrobot's update_period_s, config/survey/mission.yaml)"/>
  <arg name="overlay" default="" doc="optional YAML laid over the mission config (mrobot's parameters)"/>
  <arg name="respawn_sims" default="false"/>  <!-- tests: a killed simulator comes back -->
  <arg name="cfg" default="$(dirname)/../config/survey"/>
  <arg name="env" default="$(eval 'open_water_hull' if arg('target') == 'coaster' else ('open_water' if arg('target') == 'planing_craft' else 'tank'))"/>

  <!-- what record:=true writes: everything replay and bag_report need, no /clock (replay makes
       its own) and no raw camera stream (the photos are on /survey/photos) -->
  <arg name="record_topics" default="/tf /tf_static /rosout mrobot/status survey/footprint survey/markers survey/photos survey/plan/uav survey/plan/usv survey/plan/uuv uav/odom uav/ground_truth/odom uav/ground_truth/path uav/waypoint uav/waypoint_reached usv/cmd_heading usv/odom usv/ground_truth/odom usv/ground_truth/path usv/waypoint usv/waypoint_reached uuv/odom uuv/ground_truth/odom uuv/ground_truth/path survey/cna_ping uuv/range_fix uuv/waypoint uuv/waypoint_reached" doc="what record:=true records (a space-separated topic list)"/>

  <arg name="clock" default="true" doc="false: another launch (a second team) runs the one sim clock"/>
  <param name="/use_sim_time" value="true"/>

  <node if="$(arg clock)" pkg="vehicle_sims" type="sim_clock_node" name="sim_clock">
    <param name="rate" value="$(arg rate)"/>
    <!-- under lockstep every time that matters (an event of the mission, a camera frame, a range
         delivery) is a hold the clock stops at, and each simulator publishes every state of its
         own step grid: ticks of the mission's event period, fewer wake-ups for every node; the
         first tick at the simulators' first step, where the mission has always started -->
    <param name="step_s" value="$(eval max(arg('vehicle_step_s'), arg('clock_step_s')) if arg('lockstep') else 0.02)"/>
    <param if="$(arg lockstep)" name="first_tick_s" value="$(arg vehicle_step_s)"/>
    <!-- sim time starts once the recorder records every topic: the bag holds the whole mission -->
    <param if="$(arg record)" name="hold_for_recorder" value="survey_bag"/>
    <param if="$(arg record)" name="hold_for_topics" value="$(arg record_topics)"/>
    <rosparam if="$(arg lockstep)" param="lockstep_clients">[mrobot, uav_camera_sim]</rosparam>
  </node>

  <group ns="uav">
    <node pkg="vehicle_sims" type="vehicle_sim_node" name="sim" respawn="$(arg respawn_sims)" respawn_delay="1">
      <rosparam file="$(arg cfg)/$(arg env)_uav.yaml" command="load"/>
      <param name="lockstep" value="$(arg lockstep)"/>
    </node>
  </group>
  <group ns="usv">
    <node pkg="vehicle_sims" type="vehicle_sim_node" name="sim" respawn="$(arg respawn_sims)" respawn_delay="1">
      <rosparam file="$(arg cfg)/$(arg env)_usv.yaml" command="load"/>
      <param name="lockstep" value="$(arg lockstep)"/>
    </node>
  </group>
  <group ns="uuv">
    <node pkg="vehicle_sims" type="vehicle_sim_node" name="sim" respawn="$(arg respawn_sims)" respawn_delay="1">
      <rosparam file="$(arg cfg)/$(arg env)_uuv.yaml" command="load"/>
      <param name="lockstep" value="$(arg lockstep)"/>
    </node>
  </group>

  <!-- the UAV's gimbal-stabilised nadir camera: camera x along the optical axis (down), then
       the REP 103 optical frame (z along the axis, x image right, y image down) -->
  <node pkg="tf2_ros" type="static_transform_publisher" name="uav_camera_tf"
        args="0 0 -0.1 0 1.5707963267948966 0 uav/base_link uav/camera"/>
  <node pkg="tf2_ros" type="static_transform_publisher" name="uav_camera_optical_tf"
        args="0 0 0 -1.5707963267948966 0 -1.5707963267948966 uav/camera uav/camera_optical"/>

  <node pkg="vehicle_sims" type="uav_camera_sim_node" name="uav_camera_sim">
    <rosparam file="$(arg cfg)/mission.yaml" command="load"/>
    <rosparam file="$(arg cfg)/target_$(arg target).yaml" command="load"/>
    <param name="rate_hz" value="2.0"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <param name="hold_client" value="uav_camera_sim"/>
    <param name="vehicle_step_s" value="$(arg vehicle_step_s)"/>
  </node>

  <!-- Stands in for the world: reads the true USV/UUV poses, answers mrobot's pings with the
       ranges the UUV receives (vehicle_sims::SurveyRangeChannel, same code as the batch). -->
  <node pkg="world_sims" type="survey_range_channel_node" name="survey_range_channel">
    <rosparam file="$(arg cfg)/mission.yaml" command="load"/>
    <rosparam file="$(arg cfg)/target_$(arg target).yaml" command="load"/>
    <rosparam if="$(eval arg('channel') == 'acoustic')" file="$(arg cfg)/channel_acoustic.yaml" command="load"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <param name="vehicle_step_s" value="$(arg vehicle_step_s)"/>
  </node>

  <node pkg="mrobot" type="mrobot_node" name="mrobot" output="screen">
    <param name="mission" value="survey"/>
    <param name="autostart" value="$(arg autostart)"/>
    <rosparam file="$(arg cfg)/mission.yaml" command="load"/>
    <rosparam file="$(arg cfg)/target_$(arg target).yaml" command="load"/>
    <param name="usv_mode" value="$(arg usv_mode)"/>
    <param name="cna/error_model" value="$(arg error_model)"/>
    <param name="cna/planner" value="$(arg planner)"/>
    <param name="cna/hard_constraints" value="$(arg constrained)"/>
    <param name="cna/lookahead" value="$(arg constrained)"/>
    <param name="cna/cumulative_penalties" value="$(arg constrained)"/>
    <param name="start_delay_s" value="$(arg start_delay_s)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <param name="hold_client" value="mrobot"/>
    <param name="camera_client" value="uav_camera_sim"/>
    <param name="image_transport" value="$(arg image_transport)"/>
    <param name="vehicle_step_s" value="$(arg vehicle_step_s)"/>
    <rosparam if="$(eval overlay != '')" file="$(arg overlay)" command="load"/>
  </node>

  <node if="$(arg record)" pkg="mrobot" type="record_mission" name="survey_bag" cwd="ROS_HOME"
        args="$(arg record_topics)">
    <env name="MROBOT_BAG" value="$(arg bag)"/>  <!-- one argument, whatever the path holds -->
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(dirname)/../rviz/$(eval 'survey' if arg('env') == 'tank' else 'survey_open_water').rviz"/>
</launch>
