<!-- Three UUVs tracking an evasive target (thesis ch. 5, Algorithm 3), and/or the fixed LBL
     array with the same sensor model and estimator, on one simulated target.
     roslaunch launch/tracking.launch trial:=1 solution:=both rviz:=true -->
<launch>
  <arg name="trial" default="1" doc="trial id of config/tracking/trials.yaml (0-37)"/>
  <arg name="solution" default="uuv" doc="uuv (3 mobile UUVs) | lbl (fixed beacons) | both (side by side)"/>
  <arg name="seed" default="1" doc="the mission's random seed (the same seed gives the same result in ROS and batch)"/>
  <arg name="trials_file" default="" doc="trials YAML (default: the shipped config/tracking/trials.yaml)"/>
  <arg name="max_duration_s" default="0" doc="stop the mission earlier than the trial's end (0 = trial's)"/>
  <arg name="rate" default="20" doc="sim time runs at most this many times faster than real time"/>
  <arg name="lockstep" default="true" doc="the sim clock waits for the mission's events (result independent of the rate)"/>
  <arg name="record" default="false" doc="true: record the mission to a bag (see bag, record_topics)"/>
  <arg name="bag" default="mrobot/tracking.bag" doc="record:=true writes here; a relative path is relative to ROS_HOME (~/.ros), where the recorder runs"/>
  <arg name="rviz" default="false" doc="true: open rviz with the mission's view (its config in rviz/)"/>
  <arg name="autostart" default="true" doc="false: the mission waits for a goal on /mrobot/mission_control"/>
  <arg name="uuv" value="$(eval solution in ('uuv', 'both'))"/>
  <arg name="lbl" value="$(eval solution in ('lbl', 'both'))"/>

  <!-- what record:=true writes: everything replay and bag_report need, no /clock (replay makes
       its own); names relative to the launch's namespace (/tf and /tf_static follow a group's
       remap); the particles and payout maps at the rate mrobot publishes them (on replans); the
       UUVs by tf, path and the team markers, not their odometry (the target's odometry stays:
       bag_report scores the estimate against it) -->
  <arg name="record_topics" default="$(eval '/tf /tf_static /rosout target/ground_truth/odom target/ground_truth/path tracking/scenario_start'
      + (' mrobot/status uuv1/ground_truth/path uuv2/ground_truth/path uuv3/ground_truth/path uuv1/waypoints uuv2/waypoints uuv3/waypoints uuv1/ranges tracking/estimate tracking/estimate_pose tracking/particles tracking/payout tracking/markers tracking/estimate_path' if uuv else '')
      + ((' mrobot_lbl/status lbl/ranges tracking_lbl/estimate tracking_lbl/estimate_pose tracking_lbl/estimate_path tracking_lbl/markers') if (lbl and uuv) else (' mrobot/status lbl/ranges tracking/estimate tracking/estimate_pose tracking/estimate_path tracking/markers' if lbl else '')))" doc="what record:=true records (a space-separated topic list)"/>
  <!-- Namespaces: every topic, service and the clock's lockstep barrier (sim_clock/hold) are
       relative, so the mission runs inside <group ns="team1"> (with /tf and /tf_static remapped
       to /team1/tf, /team1/tf_static for a tf tree of its own; a relative target would be
       resolved in each vehicle's group). /clock is global in ROS 1: with its own clock
       (clock:=true) a namespaced mission keeps lockstep; two missions side by side share one
       clock started outside them (clock:=false) and run free (lockstep:=false), since that
       clock's barrier lists one mission's clients (test/two_teams_tracking.test). -->
  <arg name="clock" default="true" doc="false: another launch (a second team) runs the one sim clock"/>
  <param name="/use_sim_time" value="true"/>
  <node if="$(arg clock)" pkg="vehicle_sims" type="sim_clock_node" name="sim_clock">
    <param name="rate" value="$(arg rate)"/>
    <!-- under lockstep every time that matters (an event of the mission, a ping, a delivery) is
         a hold the clock stops at, and the simulators step on their own 0.2 s grid: ticks of
         the mission's 1 s event period give the same result with a tenth of the wake-ups -->
    <param name="step_s" value="$(eval 1.0 if lockstep else 0.1)"/>
    <param name="first_tick_s" value="0.1"/>  <!-- the scenario starts at the vehicle step before it: t = 0 -->
    <!-- sim time starts once the recorder records every topic: the bag holds the whole mission -->
    <param if="$(arg record)" name="hold_for_recorder" value="recorder"/>
    <param if="$(arg record)" name="hold_for_topics" value="$(arg record_topics)"/>
    <!-- lockstep: the clock holds while the scenario is set up, at each ping / delivery of the
         channel, and at each event (plan, sample) of the mission, until that client is done -->
    <rosparam if="$(eval lockstep and solution == 'uuv')" param="lockstep_clients">[tracking_scenario, acoustic_channel, mrobot]</rosparam>
    <rosparam if="$(eval lockstep and solution == 'lbl')" param="lockstep_clients">[tracking_scenario, acoustic_channel_lbl, mrobot_lbl]</rosparam>
    <rosparam if="$(eval lockstep and solution == 'both')" param="lockstep_clients">[tracking_scenario, acoustic_channel, mrobot, acoustic_channel_lbl, mrobot_lbl]</rosparam>
  </node>
  <group ns="target">
    <node pkg="vehicle_sims" type="vehicle_sim_node" name="sim" required="true">
      <rosparam command="load" file="$(dirname)/../config/tracking/target_ros.yaml"/>
    </node>
  </group>
  <node pkg="world_sims" type="tracking_scenario_node" name="tracking_scenario">
    <param name="trial" value="$(arg trial)"/>
    <param name="solution" value="$(eval 'uuv' if uuv else 'lbl')"/>
    <param if="$(eval trials_file != '')" name="trials_file" value="$(arg trials_file)"/>
    <param name="max_duration_s" value="$(arg max_duration_s)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
  </node>

  <group if="$(arg uuv)">
    <group ns="uuv1"><node pkg="vehicle_sims" type="vehicle_sim_node" name="sim" required="true">
      <rosparam command="load" file="$(dirname)/../config/tracking/uuv_ros.yaml"/>
      <param name="name" value="uuv1"/><param name="seed" value="1"/></node></group>
    <group ns="uuv2"><node pkg="vehicle_sims" type="vehicle_sim_node" name="sim" required="true">
      <rosparam command="load" file="$(dirname)/../config/tracking/uuv_ros.yaml"/>
      <param name="name" value="uuv2"/><param name="seed" value="2"/></node></group>
    <group ns="uuv3"><node pkg="vehicle_sims" type="vehicle_sim_node" name="sim" required="true">
      <rosparam command="load" file="$(dirname)/../config/tracking/uuv_ros.yaml"/>
      <param name="name" value="uuv3"/><param name="seed" value="3"/></node></group>
    <node pkg="world_sims" type="acoustic_channel_node" name="acoustic_channel">
      <param name="trial" value="$(arg trial)"/>
      <param name="solution" value="uuv"/>
      <param if="$(eval trials_file != '')" name="trials_file" value="$(arg trials_file)"/>
      <param name="seed" value="$(arg seed)"/>
      <remap from="ranges" to="uuv1/ranges"/>
      <param name="lockstep" value="$(arg lockstep)"/>
      <param name="hold_client" value="acoustic_channel"/>
    </node>
    <node pkg="mrobot" type="mrobot_node" name="mrobot" output="screen" clear_params="true">
      <param name="mission" value="tracking"/>
      <param name="autostart" value="$(arg autostart)"/>
      <param name="trial" value="$(arg trial)"/>
      <param name="solution" value="uuv"/>
      <param name="seed" value="$(arg seed)"/>
      <param if="$(eval trials_file != '')" name="trials_file" value="$(arg trials_file)"/>
      <param name="max_duration_s" value="$(arg max_duration_s)"/>
      <remap from="ranges" to="uuv1/ranges"/>
      <param name="lockstep" value="$(arg lockstep)"/>
      <param name="hold_client" value="mrobot"/>
      <param name="channel_client" value="acoustic_channel"/>
    </node>
  </group>

  <group if="$(arg lbl)">
    <node pkg="world_sims" type="acoustic_channel_node" name="acoustic_channel_lbl">
      <param name="trial" value="$(arg trial)"/>
      <param name="solution" value="lbl"/>
      <param if="$(eval trials_file != '')" name="trials_file" value="$(arg trials_file)"/>
      <!-- the mission's seed, as in batch (the two channels are separate simulations) -->
      <param name="seed" value="$(arg seed)"/>
      <remap from="ranges" to="lbl/ranges"/>
      <param name="lockstep" value="$(arg lockstep)"/>
      <param name="hold_client" value="acoustic_channel_lbl"/>
    </node>
    <node pkg="mrobot" type="mrobot_node" name="mrobot_lbl" output="screen" clear_params="true">
      <param name="mission" value="tracking"/>
      <param name="autostart" value="$(arg autostart)"/>
      <param name="trial" value="$(arg trial)"/>
      <param name="solution" value="lbl"/>
      <param name="seed" value="$(arg seed)"/>
      <param if="$(eval trials_file != '')" name="trials_file" value="$(arg trials_file)"/>
      <param name="max_duration_s" value="$(arg max_duration_s)"/>
      <remap from="ranges" to="lbl/ranges"/>
      <!-- next to the 3-UUV mission its outputs go to tracking_lbl/*; alone, the LBL mission
           is the mission (mrobot/status, tracking/*), as bag_report and the checkers expect -->
      <remap if="$(arg uuv)" from="tracking/estimate" to="tracking_lbl/estimate"/>
      <remap if="$(arg uuv)" from="tracking/estimate_pose" to="tracking_lbl/estimate_pose"/>
      <remap if="$(arg uuv)" from="tracking/particles" to="tracking_lbl/particles"/>
      <remap if="$(arg uuv)" from="tracking/payout" to="tracking_lbl/payout"/>
      <remap if="$(arg uuv)" from="tracking/markers" to="tracking_lbl/markers"/>
      <remap if="$(arg uuv)" from="tracking/estimate_path" to="tracking_lbl/estimate_path"/>
      <remap unless="$(arg uuv)" from="~status" to="mrobot/status"/>
      <param name="lockstep" value="$(arg lockstep)"/>
      <param name="hold_client" value="mrobot_lbl"/>
      <param name="channel_client" value="acoustic_channel_lbl"/>
    </node>
  </group>

  <node if="$(arg record)" pkg="mrobot" type="record_mission" name="recorder" cwd="ROS_HOME"
        args="$(arg record_topics)">
    <env name="MROBOT_BAG" value="$(arg bag)"/>  <!-- one argument, whatever the path holds -->
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(dirname)/../rviz/tracking.rviz"/>
</launch>
