<?xml version="1.0"?>
<!--
  Universal Robots UR5 (CB-series): the same arm as ur5.yaml, written as URDF.

  Every number is that of ur5.yaml, whose sources are:
  - Kinematics: UR's published standard Denavit-Hartenberg table
      d = (0.089159, 0, 0, 0.10915, 0.09465, 0.0823) m, a = (0, -0.425, -0.39225, 0, 0, 0) m,
      alpha = (pi/2, 0, 0, pi/2, -pi/2, 0) rad.
    Link i's URDF frame is ur5.yaml's (and glissade's) link frame i: DH frame i-1 turned by
    theta_i, its z on joint i's axis. Joint i's origin is therefore the fixed part of DH row i-1,
    Tz(d) Tx(a) Rx(alpha): xyz = "a 0 d", rpy = "alpha 0 0" (identity for joint 1), every axis
    is z, and the fixed joint to tool0 carries row 6 (d6 = 0.0823): the tool flange.
  - Limits: +-2 pi on every joint (UR's range), except the elbow at +-pi (past that the forearm
    runs into the upper arm). Speed limits: pi rad/s. Torque limits (effort): ROS's
    universal_robot package (150, 150, 150, 28, 28, 28 N m).
  - Masses and centres of mass: UR's published dynamics parameters, in link frame i.
    Inertias: the cylinder approximations of universal_robot (UR publishes none for the UR5).
  - Collision: one cylinder along each of ur5.yaml's capsules (same axis segment and radius),
    so that glissade turns them back into exactly those capsules. The radii are measured from
    UR's drawings to the nearest 5 mm.
  - No singularities: URDF has no place for them (ur5.yaml lists the wrist, elbow and shoulder
    singularities; a URDF robot relies on the Jacobian-conditioning margin instead).
-->
<robot name="ur5">
  <link name="base_link"/>

  <joint name="shoulder_pan" type="revolute">
    <parent link="base_link"/>
    <child link="shoulder"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="150"/>
  </joint>
  <link name="shoulder">
    <inertial>
      <origin xyz="0.0 -0.00193 0.063549" rpy="0 0 0"/>
      <mass value="3.7"/>
      <inertia ixx="0.010267495893" iyy="0.010267495893" izz="0.00666" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.0595795" rpy="0 0 0"/>
      <geometry><cylinder length="0.059159" radius="0.06"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.067925 0.089159" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder length="0.13585" radius="0.06"/></geometry>
    </collision>
  </link>

  <joint name="shoulder_lift" type="revolute">
    <parent link="shoulder"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0.089159" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="150"/>
  </joint>
  <link name="upper_arm">
    <inertial>
      <origin xyz="-0.2125 0.0 0.11336" rpy="0 0 0"/>
      <mass value="8.393"/>
      <inertia ixx="0.22689067591" iyy="0.22689067591" izz="0.0151074" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <collision>
      <origin xyz="-0.2125 0 0.13585" rpy="0 -1.5707963267948966 0"/>
      <geometry><cylinder length="0.425" radius="0.06"/></geometry>
    </collision>
  </link>

  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="-0.425 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" velocity="3.141592653589793" effort="150"/>
  </joint>
  <link name="forearm">
    <inertial>
      <origin xyz="-0.24225 0.0 0.0265" rpy="0 0 0"/>
      <mass value="2.275"/>
      <inertia ixx="0.049443313556" iyy="0.049443313556" izz="0.004095" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.076" rpy="3.141592653589793 0 0"/>
      <geometry><cylinder length="0.1197" radius="0.05"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.196125 0 0.01615" rpy="0 -1.5707963267948966 0"/>
      <geometry><cylinder length="0.39225" radius="0.045"/></geometry>
    </collision>
  </link>

  <joint name="wrist_1" type="revolute">
    <parent link="forearm"/>
    <child link="wrist_1"/>
    <origin xyz="-0.39225 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="28"/>
  </joint>
  <link name="wrist_1">
    <inertial>
      <origin xyz="0.0 -0.01634 0.10735" rpy="0 0 0"/>
      <mass value="1.219"/>
      <inertia ixx="0.111172755531" iyy="0.111172755531" izz="0.21942" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.06265" rpy="0 0 0"/>
      <geometry><cylinder length="0.093" radius="0.045"/></geometry>
    </collision>
  </link>

  <joint name="wrist_2" type="revolute">
    <parent link="wrist_1"/>
    <child link="wrist_2"/>
    <origin xyz="0 0 0.10915" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="28"/>
  </joint>
  <link name="wrist_2">
    <inertial>
      <origin xyz="0.0 0.01634 0.09285" rpy="0 0 0"/>
      <mass value="1.219"/>
      <inertia ixx="0.111172755531" iyy="0.111172755531" izz="0.21942" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.047325" rpy="0 0 0"/>
      <geometry><cylinder length="0.09465" radius="0.045"/></geometry>
    </collision>
  </link>

  <joint name="wrist_3" type="revolute">
    <parent link="wrist_2"/>
    <child link="wrist_3"/>
    <origin xyz="0 0 0.09465" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="28"/>
  </joint>
  <link name="wrist_3">
    <inertial>
      <origin xyz="0.0 0.0 0.081141" rpy="0 0 0"/>
      <mass value="0.1879"/>
      <inertia ixx="0.0171364731454" iyy="0.0171364731454" izz="0.033822" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.04115" rpy="0 0 0"/>
      <geometry><cylinder length="0.0823" radius="0.04"/></geometry>
    </collision>
  </link>

  <!-- the tool flange: the end of the DH chain (d6) -->
  <joint name="tool0_fixed" type="fixed">
    <parent link="wrist_3"/>
    <child link="tool0"/>
    <origin xyz="0 0 0.0823" rpy="0 0 0"/>
  </joint>
  <link name="tool0"/>
</robot>
