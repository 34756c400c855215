<launch>
  <!-- One simulated vehicle: roslaunch vehicle_sims vehicle.launch name:=uuv1 config:=/path/uuv.yaml -->
  <arg name="name"/>
  <arg name="config"/>
  <group ns="$(arg name)">
    <node pkg="vehicle_sims" type="vehicle_sim_node" name="sim" output="screen" required="true">
      <rosparam command="load" file="$(arg config)"/>
      <param name="name" value="$(arg name)"/>
    </node>
  </group>
</launch>
