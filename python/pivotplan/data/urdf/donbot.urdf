<?xml version="1.0"?>
<!--
  pivotplan's default robot: a Donbot-like mobile manipulator written for this project.
  - Omnidirectional base as three joints: map -> odom_x_link (prismatic x) -> odom_y_link
    (prismatic y) -> base_footprint (continuous yaw).
  - A UR5 arm on top of the base, 0.63 m above the floor. Its joint frames are the standard
    DH frames of the UR5 (public figures: d1 0.089159, a2 -0.425, a3 -0.39225, d4 0.10915,
    d5 0.09465, d6 0.0823, alpha 90/0/0/90/-90/0 deg): joint i+1's origin is
    Tz(d_i) Tx(a_i) Rx(alpha_i), so tool0 is the DH flange frame. The shoulder offset (0.13585)
    and elbow offset (0.1197, leaving 0.01615 for the forearm) only place the collision
    primitives along the joint axes.
  - A WSG-50-like parallel gripper (opening 0 .. 0.11 m) with sensorized fingers; the finger
    joints are not planning joints (pivotplan freezes them at half the opening).
  - tool_frame: between the finger pads, z along the approach direction, x along the closing
    axis (the normal of the pads): the axis of pivotplan's virtual pivot joint.
  Collision geometry is primitives (boxes, cylinders, spheres) that cover the links.
-->
<robot name="donbot">
  <link name="map"/>
  <link name="odom_x_link"/>
  <link name="odom_y_link"/>
  <link name="base_footprint"/>

  <joint name="odom_x_joint" type="prismatic">
    <parent link="map"/>
    <child link="odom_x_link"/>
    <axis xyz="1 0 0"/>
    <limit lower="-20" upper="20" velocity="0.5" effort="1000"/>
  </joint>
  <joint name="odom_y_joint" type="prismatic">
    <parent link="odom_x_link"/>
    <child link="odom_y_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-20" upper="20" velocity="0.5" effort="1000"/>
  </joint>
  <joint name="odom_z_joint" type="continuous">
    <parent link="odom_y_link"/>
    <child link="base_footprint"/>
    <axis xyz="0 0 1"/>
    <limit velocity="0.8" effort="1000"/>
  </joint>

  <link name="base_link">
    <collision>
      <!-- 2 cm ground clearance: the wheels, not modelled, carry the body above the floor -->
      <origin xyz="0 0 0.31" rpy="0 0 0"/>
      <geometry><box size="0.80 0.56 0.58"/></geometry>
    </collision>
  </link>
  <joint name="base_footprint_joint" type="fixed">
    <parent link="base_footprint"/>
    <child link="base_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <link name="arm_mount_link">
    <collision>
      <origin xyz="0 0 -0.015" rpy="0 0 0"/>
      <geometry><box size="0.20 0.20 0.03"/></geometry>
    </collision>
  </link>
  <joint name="arm_mount_joint" type="fixed">
    <parent link="base_link"/>
    <child link="arm_mount_link"/>
    <origin xyz="0.25 0 0.63" rpy="0 0 0"/>
  </joint>

  <!-- UR5: ur_base_link is DH frame 0, rotated so that at q = 0 the arm points forward. -->
  <link name="ur_base_link"/>
  <joint name="ur_base_joint" type="fixed">
    <parent link="arm_mount_link"/>
    <child link="ur_base_link"/>
    <origin xyz="0 0 0" rpy="0 0 3.141592653589793"/>
  </joint>

  <link name="shoulder_link">
    <collision>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.15"/></geometry>
    </collision>
  </link>
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="ur_base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.15" effort="150"/>
  </joint>

  <link name="upper_arm_link">
    <collision>
      <origin xyz="0 0 0.07" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.14"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.2125 0 0.13585" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.055" length="0.30"/></geometry>
    </collision>
  </link>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0 0.089159" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.15" effort="150"/>
  </joint>

  <link name="forearm_link">
    <collision>
      <origin xyz="0 0 0.076" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.20"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.2 0 0.01615" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.045" length="0.28"/></geometry>
    </collision>
  </link>
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="-0.425 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" velocity="3.15" effort="150"/>
  </joint>

  <link name="wrist_1_link">
    <collision>
      <origin xyz="0 0 0.065" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.13"/></geometry>
    </collision>
  </link>
  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist_1_link"/>
    <origin xyz="-0.39225 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.2" effort="28"/>
  </joint>

  <link name="wrist_2_link">
    <collision>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.11"/></geometry>
    </collision>
  </link>
  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/>
    <child link="wrist_2_link"/>
    <origin xyz="0 0 0.10915" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.2" effort="28"/>
  </joint>

  <link name="wrist_3_link">
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.06"/></geometry>
    </collision>
  </link>
  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/>
    <child link="wrist_3_link"/>
    <origin xyz="0 0 0.09465" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.2" effort="28"/>
  </joint>

  <link name="tool0"/>
  <joint name="tool0_joint" type="fixed">
    <parent link="wrist_3_link"/>
    <child link="tool0"/>
    <origin xyz="0 0 0.0823" rpy="0 0 0"/>
  </joint>

  <!-- WSG-50-like gripper: body 0.146 x 0.05 x 0.072 m, closing along x. -->
  <link name="gripper_base_link">
    <collision>
      <origin xyz="0 0 0.036" rpy="0 0 0"/>
      <geometry><box size="0.146 0.05 0.072"/></geometry>
    </collision>
  </link>
  <joint name="gripper_mount_joint" type="fixed">
    <parent link="tool0"/>
    <child link="gripper_base_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <!-- Finger link frames sit on the inner pad surface at the body's top face. -->
  <link name="gripper_left_finger_link">
    <collision>
      <origin xyz="0.004 0 0.065" rpy="0 0 0"/>
      <geometry><box size="0.008 0.03 0.13"/></geometry>
    </collision>
  </link>
  <joint name="gripper_left_finger_joint" type="prismatic">
    <parent link="gripper_base_link"/>
    <child link="gripper_left_finger_link"/>
    <origin xyz="0 0 0.072" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.055" velocity="0.2" effort="80"/>
  </joint>
  <link name="gripper_right_finger_link">
    <collision>
      <origin xyz="-0.004 0 0.065" rpy="0 0 0"/>
      <geometry><box size="0.008 0.03 0.13"/></geometry>
    </collision>
  </link>
  <joint name="gripper_right_finger_joint" type="prismatic">
    <parent link="gripper_base_link"/>
    <child link="gripper_right_finger_link"/>
    <origin xyz="0 0 0.072" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="0.055" velocity="0.2" effort="80"/>
  </joint>

  <!-- Grasp point: between the pad centres, 0.02 m short of the fingertips. -->
  <link name="tool_frame"/>
  <joint name="tool_frame_joint" type="fixed">
    <parent link="gripper_base_link"/>
    <child link="tool_frame"/>
    <origin xyz="0 0 0.182" rpy="0 0 0"/>
  </joint>
</robot>
