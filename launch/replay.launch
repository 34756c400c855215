<!-- Replays a recorded mission bag with its clock into rviz.
     roslaunch launch/replay.launch bag:=$PWD/results/search/search.bag mission:=search -->
<launch>
  <arg name="bag" doc="absolute path of the bag to play"/>
  <arg name="mission" default="survey" doc="survey | search | tracking: picks rviz/MISSION.rviz"/>
  <arg name="rviz_config" default="$(dirname)/../rviz/$(arg mission).rviz"/>
  <arg name="rate" default="1.0" doc="playback speed factor"/>
  <arg name="rviz" default="true"/>
  <param name="use_sim_time" value="true"/>
  <node pkg="rosbag" type="play" name="player" required="true"
        args="--clock --rate $(arg rate) $(arg bag)"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(arg rviz_config)"/>
</launch>
