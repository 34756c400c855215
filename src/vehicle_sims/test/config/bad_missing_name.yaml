type: uuv
initial_pose: {x: 0.0, y: 0.0, z: -2.0}
