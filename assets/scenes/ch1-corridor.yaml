# Thesis chapter 1, Fig. 1.6 and 1.7: the 3-DOF Jaco passes between two cylinders while a
# sphere protects its elbow; the target lies beyond the corridor.
#
# What the text fixes: the 3-DOF Jaco, two cylinders to pass between, a sphere at the elbow,
# the sliding algorithm passing "without being slowed down and no vibrations", the virtual
# spring-damper oscillating, slowing and getting stuck between the cylinders.
# What is guessed (Fig. 1.6 gives no dimensions): cylinders of radius 3 cm standing 20 cm apart
# (centre to centre, leaving 3.5 cm each side of the 3.5 cm wrist), 47 cm ahead of the base; the
# sphere (radius 4 cm) ahead of and above the elbow, where reaching forward brings it; the start
# pose, the target 8 cm past the corridor, and the constant command used by the tests
# (tests/engine/sim/simulation_test.cc), slightly off the corridor's axis so that the wrist meets a
# cylinder and must slide along it.
name: ch1-corridor
description: 3-DOF Jaco between two cylinders, elbow guarded by a sphere (thesis Fig. 1.6)
robot: jaco3
start: [3.141592653589793, 4.0, 1.1]
control_rate: 500
limitations:
  activation: fixed
  activation_distance: 0.02
  activation_angle: 0.05
obstacles:
  - {name: left_cylinder, shape: cylinder, radius: 0.03, length: 0.6, pose: {xyz: [0.47, 0.1, 0.3]}}
  - {name: right_cylinder, shape: cylinder, radius: 0.03, length: 0.6, pose: {xyz: [0.47, -0.1, 0.3]}}
  - {name: elbow_guard, shape: sphere, radius: 0.03, pose: {xyz: [0.38, 0.0, 0.62]}}
task:
  - {name: beyond, position: [0.56, 0.0, 0.36], tolerance: 0.03}
