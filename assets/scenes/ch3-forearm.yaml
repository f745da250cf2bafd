# The partial task of ch3-partial while a person's forearm (a capsule) sweeps across the
# workspace and back: a moving obstacle, which the limitations meet with its relative velocity
# (the thesis's future work). The forearm's size and path are guesses.
# What the text fixes: a UR5 (Gazebo, universal_robot properties), three zones reached in order
# from the start pose, the way passing near the wrist singularity theta5 = 0 "where the end
# effector's link is aligned with the first link of the wrist", obstacles on a table.
# What is guessed (Fig. 3.7 gives no dimensions): the table (top 4 cm below the base), a crate
# and a bottle standing on it, the zone positions and radii (4 cm). The start holds the tool
# nearly horizontal along +y with the arm swung 0.6 rad past theta1 = pi: the way to the first
# zone swings the arm through theta1 = pi, where a tool along y means theta5 = 0, so a
# translation command drives the wrist into its singularity (Fig. 3.9).
name: ch3-forearm
description: UR5 partial task while a person's forearm sweeps across the workspace (moving obstacle)
robot: ur5
start: [3.742, -1.3, 1.7, -0.4, 0.6, 0.0]
control_rate: 500
limitations:
  activation: fixed
  activation_distance: 0.03
  activation_angle: 0.05
  geometry: capsules
obstacles:
  - {name: table, shape: box, size: [1.2, 1.4, 0.05], pose: {xyz: [0.35, 0.0, -0.065]}}
  - {name: crate, shape: box, size: [0.12, 0.12, 0.26], pose: {xyz: [0.36, 0.17, 0.09]}}
  - {name: bottle, shape: cylinder, radius: 0.04, length: 0.26, pose: {xyz: [0.56, -0.17, 0.09]}}
  - name: forearm
    shape: capsule
    radius: 0.045
    length: 0.28
    pose: {xyz: [0.9, 0.25, 0.32], rpy: [1.5707963, 0, 0]}
    path:
      loop: true
      keyframes:
        - {t: 0.0, xyz: [0.9, 0.25, 0.32]}
        - {t: 1.5, xyz: [0.9, 0.25, 0.32]}
        - {t: 5.5, xyz: [0.05, 0.25, 0.32]}
        - {t: 9.5, xyz: [0.9, 0.25, 0.32]}
task:
  - {name: zone_1, position: [0.43, -0.08, 0.28], tolerance: 0.04}
