# Kinova Jaco 2 without its wrist: the 3-DOF translation robot of thesis chapter 1 (Fig. 1.1).
#
# Kinematics: Kinova's Jaco 2 standard DH table (D1 0.2755, D2 0.410, D3 0.2073, e2 0.0098), each
#   joint's frame then Rz(theta) Tz(d) Tx(a) Rx(alpha). Joint positions q are Kinova's angles;
#   Kinova's relation to the DH angles is theta1 = -q1, theta2 = q2 - 90 deg,
#   theta3 = q3 + 90 deg. The end effector is the wrist centre, D3 along joint 3's link.
# Limits: Kinova's ranges for joints 2 and 3 (47 to 313 and 19 to 341 deg); joint 1 turns freely.
# Speeds, torques, masses: Kinova's Jaco 2 specification (36 deg/s on the large actuators, peak
#   torques of the KA-75+ actuators, link masses of Kinova's description with the wrist's mass
#   lumped at the wrist centre). Capsule radii: Kinova's drawings, to the nearest 5 mm (a guess).
# No acceleration limits: the drive follows a change of command at once. Kinova publishes none,
#   and at 36 deg/s the stress sweep found no reaction that pushed a held joint past its limit.
name: jaco3
description: Kinova Jaco 2, joints 1-3, wrist centre as end effector
task_space: translation
kinematics: dh
joints:
  - name: joint_1
    dh: {d: 0.2755, a: 0.0, alpha: 90 deg}
    sign: -1
    offset: 0
    continuous: true
    speed_limit: 0.6283185307179586
    torque_limit: 40
  - name: joint_2
    dh: {d: 0.0, a: 0.410, alpha: 180 deg}
    offset: -90 deg
    limits: {lower: 47 deg, upper: 313 deg}
    speed_limit: 0.6283185307179586
    torque_limit: 80
  - name: joint_3
    dh: {d: -0.0098, a: 0.0, alpha: 90 deg}
    offset: 90 deg
    limits: {lower: 19 deg, upper: 341 deg}
    speed_limit: 0.6283185307179586
    torque_limit: 40
tool: {xyz: [0, 0, -0.2073]}
links:
  - name: shoulder
    mass: 0.7477
    com: [0, 0, 0.16]
    inertia: [0.0015, 0.0015, 0.0008]
    capsules:
      - {from: [0, 0, 0.1], to: [0, 0, 0.2755], radius: 0.045}
  - name: arm
    mass: 0.99
    com: [0.205, 0, 0]
    inertia: [0.0012, 0.0142, 0.0142]
    capsules:
      - {from: [0, 0, 0], to: [0.410, 0, 0], radius: 0.04}
  - name: forearm
    mass: 1.5
    com: [0, 0.14, -0.0098]
    inertia: [0.0075, 0.0008, 0.0075]
    capsules:
      - {from: [0, 0, -0.0098], to: [0, 0.2073, -0.0098], radius: 0.035}
collision_points:
  spacing: 0.035
singularities:
  # the arm stretched: links 2 and 3 aligned at q3 = 180 deg
  - {name: stretched, kind: joint_value, joint: 3, values: [180 deg], tolerance: 5 deg}
  # the wrist centre on the base axis (in the plane of joints 1 and 2, taking out e2)
  - {name: base_axis, kind: point_plane, joint: 1, link: 3, point: [0, 0.2073, -0.0098], tolerance: 0.04}
