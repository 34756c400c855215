name: uav
type: uav
initial_pose: {x: .nan, y: 0.0, z: 1.0}
