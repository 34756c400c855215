<launch>
  <!-- /clock at `rate` x real time. Sets /use_sim_time for every node started after it. -->
  <arg name="rate" default="1.0"/>
  <arg name="step_s" default="0.01"/>
  <arg name="max_duration_s" default="0.0"/>
  <param name="/use_sim_time" value="true"/>
  <node pkg="vehicle_sims" type="sim_clock_node" name="sim_clock" output="screen">
    <param name="rate" value="$(arg rate)"/>
    <param name="step_s" value="$(arg step_s)"/>
    <param name="max_duration_s" value="$(arg max_duration_s)"/>
  </node>
</launch>
