# Universal Robots UR5 (CB-series), the 6-DOF arm of thesis chapter 3.
#
# Kinematics: UR's published standard Denavit-Hartenberg table, each joint's frame then
#   Rz(theta) Tz(d) Tx(a) Rx(alpha), theta = q. The end effector is the tool flange, the end of
#   the published chain (d6 = 0.0823).
# Link frames: link i has its origin on joint i's axis, z along it (the DH frame i-1 turned by
#   theta_i). Geometry, centres of mass and inertias are given in these frames.
# Masses and centres of mass: UR's published dynamics parameters (CoMs converted from DH frame i to
#   link frame i). Inertias: the cylinder approximations of ROS's universal_robot package, which
#   the thesis's Gazebo model used; UR publishes none for the CB-series UR5.
# Torque limits: universal_robot (150, 150, 150, 28, 28, 28 N m). Speed limits: pi rad/s.
# Acceleration limits: the drive's, not the arm's (UR's MoveIt configuration notes that the robot
#   limits torques only; speedj takes an acceleration). 50 rad/s^2 on every joint: the largest of
#   50, 100 and 200 with which the big joints' reactions did not push a held 28 N m wrist past
#   its limit in the stress sweep's worst episodes (at 100, 1.4 mrad in one).
# Capsules: the physical links around the DH lines, with the shoulder (0.13585 m) and elbow
#   (-0.1197 m) lateral offsets that the DH table folds into d4; radii are measured from UR's
#   drawings to the nearest 5 mm (a guess within about 5 mm).
name: ur5
description: Universal Robots UR5, tool flange as end effector
task_space: twist
kinematics: dh
joints:
  - name: shoulder_pan
    dh: {d: 0.089159, a: 0.0, alpha: 1.5707963267948966}
    limits: {lower: -6.283185307179586, upper: 6.283185307179586}
    speed_limit: 3.141592653589793
    torque_limit: 150
    acceleration_limit: 50
  - name: shoulder_lift
    dh: {d: 0.0, a: -0.425, alpha: 0.0}
    limits: {lower: -6.283185307179586, upper: 6.283185307179586}
    speed_limit: 3.141592653589793
    torque_limit: 150
    acceleration_limit: 50
  - name: elbow
    # UR allows +-2 pi, but past +-pi the forearm runs into the upper arm.
    dh: {d: 0.0, a: -0.39225, alpha: 0.0}
    limits: {lower: -3.141592653589793, upper: 3.141592653589793}
    speed_limit: 3.141592653589793
    torque_limit: 150
    acceleration_limit: 50
  - name: wrist_1
    dh: {d: 0.10915, a: 0.0, alpha: 1.5707963267948966}
    limits: {lower: -6.283185307179586, upper: 6.283185307179586}
    speed_limit: 3.141592653589793
    torque_limit: 28
    acceleration_limit: 50
  - name: wrist_2
    dh: {d: 0.09465, a: 0.0, alpha: -1.5707963267948966}
    limits: {lower: -6.283185307179586, upper: 6.283185307179586}
    speed_limit: 3.141592653589793
    torque_limit: 28
    acceleration_limit: 50
  - name: wrist_3
    dh: {d: 0.0823, a: 0.0, alpha: 0.0}
    limits: {lower: -6.283185307179586, upper: 6.283185307179586}
    speed_limit: 3.141592653589793
    torque_limit: 28
    acceleration_limit: 50
links:
  - name: shoulder
    mass: 3.7
    com: [0.0, -0.00193, 0.063549]
    inertia: [0.010267495893, 0.010267495893, 0.00666]
    capsules:
      - {from: [0, 0, 0.03], to: [0, 0, 0.089159], radius: 0.06}
      - {from: [0, 0, 0.089159], to: [0, -0.13585, 0.089159], radius: 0.06}
  - name: upper_arm
    mass: 8.393
    com: [-0.2125, 0.0, 0.11336]
    inertia: [0.22689067591, 0.22689067591, 0.0151074]
    capsules:
      - {from: [0, 0, 0.13585], to: [-0.425, 0, 0.13585], radius: 0.06}
  - name: forearm
    mass: 2.275
    com: [-0.24225, 0.0, 0.0265]
    inertia: [0.049443313556, 0.049443313556, 0.004095]
    capsules:
      - {from: [0, 0, 0.13585], to: [0, 0, 0.01615], radius: 0.05}
      - {from: [0, 0, 0.01615], to: [-0.39225, 0, 0.01615], radius: 0.045}
  - name: wrist_1
    mass: 1.219
    com: [0.0, -0.01634, 0.10735]
    inertia: [0.111172755531, 0.111172755531, 0.21942]
    capsules:
      - {from: [0, 0, 0.01615], to: [0, 0, 0.10915], radius: 0.045}
  - name: wrist_2
    mass: 1.219
    com: [0.0, 0.01634, 0.09285]
    inertia: [0.111172755531, 0.111172755531, 0.21942]
    capsules:
      - {from: [0, 0, 0.0], to: [0, 0, 0.09465], radius: 0.045}
  - name: wrist_3
    mass: 0.1879
    com: [0.0, 0.0, 0.081141]
    inertia: [0.0171364731454, 0.0171364731454, 0.033822]
    capsules:
      - {from: [0, 0, 0.0], to: [0, 0, 0.0823], radius: 0.04}
collision_points:
  # spheres along every capsule, no farther apart than the smallest radius, so they cover the links
  spacing: 0.04
singularities:
  # wrist: the axes of joints 4 and 6 align (thesis eq. 3.2)
  - {name: wrist, kind: joint_value, joint: 5, values: [0.0, pi, -pi], tolerance: 0.15}
  # elbow: the arm stretched
  - {name: elbow, kind: joint_value, joint: 3, values: [0.0], tolerance: 0.1}
  # shoulder: the wrist point (joint 6 on its axis) in the plane of the axes of joints 1 and 2,
  # i.e. on the axis of joint 1 once the arm's lateral offset is taken out
  - {name: shoulder, kind: point_plane, joint: 1, link: 6, point: [0, 0, 0], tolerance: 0.05}
