# The default game controller mapping, for common pads (Xbox, PlayStation, Switch Pro layouts;
# the names are SDL's, so "a" is the bottom face button whatever its label). Schema: README.md.
#
# Frames: the twist is world-aligned (W, the robot's base). The mapping assumes the user faces
# along the world's +y with +x to their right and +z up: stick right moves right (+vx), stick
# forward moves away from the user (+vy; SDL's y axes point down, hence the -1), right trigger up.
# The right stick rotates about the axes the left stick moves along.
max_linear_speed: 0.15      # at full deflection and speed scale 1 [m/s]
max_angular_speed: 0.6      # [rad/s]
dead_zone: 0.2              # sticks: radial, on each stick's (x, y) norm [-]
trigger_dead_zone: 0.1      # triggers, on [0, 1] [-]
expo: 0.3                   # (1 - expo) m + expo m^3: finer control near the centre [-]
initial_space: both         # translation, rotation or both
speed_scale: {step: 1.25, min: 0.1, max: 2.0}   # slower / faster presses divide / multiply
twist:
  vx: [{axis: leftx, scale: 1}]
  vy: [{axis: lefty, scale: -1}]
  vz: [{axis: righttrigger, scale: 1}, {axis: lefttrigger, scale: -1}]
  wx: [{axis: rightx, scale: 1}]
  wy: [{axis: righty, scale: -1}]
  # +wz: counter-clockwise seen from above
  wz: [{button: rightshoulder, scale: 1}, {button: leftshoulder, scale: -1}]
actions:                    # fire once per press
  toggle_space: y           # translation -> rotation -> both -> translation
  next_mode: x              # the next filter mode
  reset: back               # reset the scene
  pause: start
  slower: dpdown
  faster: dpup
# A 6-axis joystick (a 3Dconnexion SpaceMouse seen as a joystick), summed with the pad. Its axes
# 0..5 are x, y, z, rx, ry, rz in the device's HID frame (x right, y toward the user, z down),
# turned here into the world frame above; a device with other signs needs a file of its own.
six_axis:
  dead_zone: 0.1            # per axis [-]
  expo: 0.3
  twist:
    vx: [{axis: 0, scale: 1}]
    vy: [{axis: 1, scale: -1}]
    vz: [{axis: 2, scale: -1}]
    wx: [{axis: 3, scale: 1}]
    wy: [{axis: 4, scale: -1}]
    wz: [{axis: 5, scale: -1}]
