<?xml version="1.0"?>
<robot name="nico">
  <link name="torso">
    <inertial><mass value="0.05"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 -0.1" rpy="0 0 0"/><geometry><box size="0.1 0.18 0.24"/></geometry><material name="torso_mat"><color rgba="0.82 0.82 0.8 1"/></material></visual>
    <collision><origin xyz="0 0 -0.1" rpy="0 0 0"/><geometry><box size="0.1 0.18 0.24"/></geometry></collision>
  </link>
  <link name="neck_yaw_link">
    <inertial><mass value="0.05"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="neck_yaw" type="revolute">
    <parent link="torso"/><child link="neck_yaw_link"/>
    <origin xyz="0 0 0.02" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.221730" upper="1.221730" effort="5" velocity="3"/>
  </joint>
  <link name="neck_pitch_link">
    <inertial><mass value="0.05"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="neck_pitch" type="revolute">
    <parent link="neck_yaw_link"/><child link="neck_pitch_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-0.523599" upper="0.785398" effort="5" velocity="3"/>
  </joint>
  <link name="neck_link">
    <inertial><mass value="0.05"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.02" rpy="0 0 0"/><geometry><cylinder radius="0.03" length="0.04"/></geometry><material name="neck_link_mat"><color rgba="0.82 0.82 0.8 1"/></material></visual>
    <collision><origin xyz="0 0 0.02" rpy="0 0 0"/><geometry><cylinder radius="0.03" length="0.04"/></geometry></collision>
  </link>
  <joint name="neck_roll" type="revolute">
    <parent link="neck_pitch_link"/><child link="neck_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-0.523599" upper="0.523599" effort="5" velocity="3"/>
  </joint>
  <link name="head">
    <inertial><mass value="0.05"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="-0.005 0 0.05" rpy="0 0 0"/><geometry><sphere radius="0.073"/></geometry><material name="head_mat"><color rgba="0.82 0.82 0.8 1"/></material></visual>
    <collision><origin xyz="-0.005 0 0.05" rpy="0 0 0"/><geometry><sphere radius="0.073"/></geometry></collision>
  </link>
  <joint name="head_pitch" type="revolute">
    <parent link="neck_link"/><child link="head"/>
    <origin xyz="0 0 0.04" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-0.349066" upper="0.523599" effort="5" velocity="3"/>
  </joint>
  <link name="eye_bar">
    <inertial><mass value="0.05"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="eye_pitch" type="revolute">
    <parent link="head"/><child link="eye_bar"/>
    <origin xyz="0.07 0 0.05" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-0.523599" upper="0.523599" effort="5" velocity="3"/>
  </joint>
  <link name="left_eye">
    <inertial><mass value="0.05"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.012"/></geometry><material name="left_eye_mat"><color rgba="0.95 0.95 0.95 1"/></material></visual>
  </link>
  <joint name="left_eye_yaw" type="revolute">
    <parent link="eye_bar"/><child link="left_eye"/>
    <origin xyz="0 0.02 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-0.610865" upper="0.610865" effort="5" velocity="3"/>
  </joint>
  <link name="right_eye">
    <inertial><mass value="0.05"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.012"/></geometry><material name="right_eye_mat"><color rgba="0.95 0.95 0.95 1"/></material></visual>
  </link>
  <joint name="right_eye_yaw" type="revolute">
    <parent link="eye_bar"/><child link="right_eye"/>
    <origin xyz="0 -0.02 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-0.610865" upper="0.610865" effort="5" velocity="3"/>
  </joint>
  <link name="right_shoulder_link">
    <inertial><mass value="0.05"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="right_shoulder_flexion" type="revolute">
    <parent link="torso"/><child link="right_shoulder_link"/>
    <origin xyz="0 -0.1 0" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-0.698132" upper="2.967060" effort="5" velocity="3"/>
  </joint>
  <link name="right_abduction_link">
    <inertial><mass value="0.05"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="right_shoulder_abduction" type="revolute">
    <parent link="right_shoulder_link"/><child link="right_abduction_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="-1 0 0"/>
    <limit lower="-0.785398" upper="2.617994" effort="5" velocity="3"/>
  </joint>
  <link name="right_upper_arm">
    <inertial><mass value="0.05"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 -0.0735" rpy="0 0 0"/><geometry><cylinder radius="0.022" length="0.147"/></geometry><material name="right_upper_arm_mat"><color rgba="0.82 0.82 0.8 1"/></material></visual>
    <collision><origin xyz="0 0 -0.0735" rpy="0 0 0"/><geometry><cylinder radius="0.022" length="0.147"/></geometry></collision>
  </link>
  <joint name="right_humeral_rotation" type="revolute">
    <parent link="right_abduction_link"/><child link="right_upper_arm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.221730" upper="1.570796" effort="5" velocity="3"/>
  </joint>
  <link name="right_forearm">
    <inertial><mass value="0.05"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 -0.0535" rpy="0 0 0"/><geometry><cylinder radius="0.018" length="0.107"/></geometry><material name="right_forearm_mat"><color rgba="0.82 0.82 0.8 1"/></material></visual>
    <collision><origin xyz="0 0 -0.0535" rpy="0 0 0"/><geometry><cylinder radius="0.018" length="0.107"/></geometry></collision>
  </link>
  <joint name="right_elbow_flexion" type="revolute">
    <parent link="right_upper_arm"/><child link="right_forearm"/>
    <origin xyz="0 0 -0.147" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="0.000000" upper="2.530727" effort="5" velocity="3"/>
  </joint>
  <link name="right_wrist_link">
    <inertial><mass value="0.05"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="right_wrist_flexion" type="revolute">
    <parent link="right_forearm"/><child link="right_wrist_link"/>
    <origin xyz="0 0 -0.107" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-1.221730" upper="1.221730" effort="5" velocity="3"/>
  </joint>
  <link name="right_hand">
    <inertial><mass value="0.05"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 -0.045" rpy="0 0 0"/><geometry><sphere radius="0.025"/></geometry><material name="right_hand_mat"><color rgba="1 1 0 1"/></material></visual>
    <collision><origin xyz="0 0 -0.045" rpy="0 0 0"/><geometry><sphere radius="0.025"/></geometry></collision>
  </link>
  <joint name="right_wrist_deviation" type="revolute">
    <parent link="right_wrist_link"/><child link="right_hand"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="-1 0 0"/>
    <limit lower="-0.436332" upper="0.523599" effort="5" velocity="3"/>
  </joint>
  <link name="right_hand_marker">
    <inertial><mass value="0.05"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="right_hand_marker_joint" type="fixed">
    <parent link="right_hand"/><child link="right_hand_marker"/>
    <origin xyz="0 0 -0.045" rpy="0 0 0"/>
  </joint>
  <link name="left_shoulder_link">
    <inertial><mass value="0.05"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="left_shoulder_flexion" type="revolute">
    <parent link="torso"/><child link="left_shoulder_link"/>
    <origin xyz="0 0.1 0" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-0.698132" upper="2.967060" effort="5" velocity="3"/>
  </joint>
  <link name="left_abduction_link">
    <inertial><mass value="0.05"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="left_shoulder_abduction" type="revolute">
    <parent link="left_shoulder_link"/><child link="left_abduction_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-0.785398" upper="2.617994" effort="5" velocity="3"/>
  </joint>
  <link name="left_upper_arm">
    <inertial><mass value="0.05"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 -0.0735" rpy="0 0 0"/><geometry><cylinder radius="0.022" length="0.147"/></geometry><material name="left_upper_arm_mat"><color rgba="0.82 0.82 0.8 1"/></material></visual>
    <collision><origin xyz="0 0 -0.0735" rpy="0 0 0"/><geometry><cylinder radius="0.022" length="0.147"/></geometry></collision>
  </link>
  <joint name="left_humeral_rotation" type="revolute">
    <parent link="left_abduction_link"/><child link="left_upper_arm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 -1"/>
    <limit lower="-1.221730" upper="1.570796" effort="5" velocity="3"/>
  </joint>
  <link name="left_forearm">
    <inertial><mass value="0.05"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 -0.0535" rpy="0 0 0"/><geometry><cylinder radius="0.018" length="0.107"/></geometry><material name="left_forearm_mat"><color rgba="0.82 0.82 0.8 1"/></material></visual>
    <collision><origin xyz="0 0 -0.0535" rpy="0 0 0"/><geometry><cylinder radius="0.018" length="0.107"/></geometry></collision>
  </link>
  <joint name="left_elbow_flexion" type="revolute">
    <parent link="left_upper_arm"/><child link="left_forearm"/>
    <origin xyz="0 0 -0.147" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="0.000000" upper="2.530727" effort="5" velocity="3"/>
  </joint>
  <link name="left_wrist_link">
    <inertial><mass value="0.05"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="left_wrist_flexion" type="revolute">
    <parent link="left_forearm"/><child link="left_wrist_link"/>
    <origin xyz="0 0 -0.107" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-1.221730" upper="1.221730" effort="5" velocity="3"/>
  </joint>
  <link name="left_hand">
    <inertial><mass value="0.05"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 -0.045" rpy="0 0 0"/><geometry><sphere radius="0.025"/></geometry><material name="left_hand_mat"><color rgba="0.55 0 1 1"/></material></visual>
    <collision><origin xyz="0 0 -0.045" rpy="0 0 0"/><geometry><sphere radius="0.025"/></geometry></collision>
  </link>
  <joint name="left_wrist_deviation" type="revolute">
    <parent link="left_wrist_link"/><child link="left_hand"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-0.436332" upper="0.523599" effort="5" velocity="3"/>
  </joint>
  <link name="left_hand_marker">
    <inertial><mass value="0.05"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="left_hand_marker_joint" type="fixed">
    <parent link="left_hand"/><child link="left_hand_marker"/>
    <origin xyz="0 0 -0.045" rpy="0 0 0"/>
  </joint>
</robot>
