# Thesis chapter 1, Fig. 1.5: the 3-DOF Jaco's task, way points among physical limitations.
#
# What the text fixes: the 3-DOF Jaco; polyhedra that are physical limitations (protected);
# four small cylinders that are unprotected (no limitation: users avoid them themselves, but a
# contact counts); way points to cross in order.
# What is guessed (Fig. 1.5 gives no dimensions): a table under the workspace (top at z = 0), a
# block and a wedge (a convex hull) lying under the straight ways between way points so that the
# wrist must slide over them, the four cylinders (radius 8 mm, 30 cm tall) standing about 9 cm
# to the side of the ways, and the four way points (3 cm tolerance).
name: ch1-waypoints
description: 3-DOF Jaco, four way points among polyhedra and thin unprotected cylinders (thesis Fig. 1.5)
robot: jaco3
start: [3.141592653589793, 4.0, 1.1]
control_rate: 500
limitations:
  activation: fixed
  activation_distance: 0.02
  activation_angle: 0.05
obstacles:
  - {name: table, shape: box, size: [1.2, 1.4, 0.04], pose: {xyz: [0.3, 0.0, -0.02]}}
  - {name: block, shape: box, size: [0.12, 0.08, 0.24], pose: {xyz: [0.42, 0.13, 0.12]}}
  - name: wedge
    shape: hull
    points: [[-0.07, -0.06, 0.0], [0.07, -0.06, 0.0], [-0.07, 0.06, 0.0], [0.07, 0.06, 0.0],
             [-0.07, 0.0, 0.21], [0.07, 0.0, 0.21]]
    pose: {xyz: [0.42, -0.17, 0.0], rpy: [0, 0, 0.5]}
  - {name: post_1, shape: cylinder, radius: 0.008, length: 0.3, pose: {xyz: [0.32, 0.16, 0.15]}, protected: false}
  - {name: post_2, shape: cylinder, radius: 0.008, length: 0.3, pose: {xyz: [0.565, 0.115, 0.15]}, protected: false}
  - {name: post_3, shape: cylinder, radius: 0.008, length: 0.3, pose: {xyz: [0.5, -0.24, 0.15]}, protected: false}
  - {name: post_4, shape: cylinder, radius: 0.008, length: 0.3, pose: {xyz: [0.22, -0.24, 0.15]}, protected: false}
task:
  - {name: way_point_1, position: [0.45, 0.25, 0.25], tolerance: 0.03}
  - {name: way_point_2, position: [0.5, -0.05, 0.18], tolerance: 0.03}
  - {name: way_point_3, position: [0.35, -0.3, 0.3], tolerance: 0.03}
  - {name: way_point_4, position: [0.25, -0.1, 0.5], tolerance: 0.03}
