<?xml version="1.0"?>
<!-- spatula-pr2: a PR2-like robot written for spatula.

     Kinematics (joint origins, axes and limits) are those of the Willow Garage PR2 as its
     URDF gives them; the geometry is simple primitives sized like the real robot's parts,
     and the masses are rough. Frames: x forward, z up; base_footprint on the floor.

     Arms: l_/r_ shoulder_pan, shoulder_lift, upper_arm_roll, elbow_flex, forearm_roll,
     wrist_flex, wrist_roll; tool frames l_gripper_tool_frame and r_gripper_tool_frame,
     0.18 m in front of the palm, between the fingers. Head: head_pan_joint,
     head_tilt_joint; camera: wide_stereo_optical_frame (z forward, x right, y down). -->
<robot name="spatula-pr2">
  <material name="grey"><color rgba="0.55 0.55 0.58 1"/></material>
  <material name="dark"><color rgba="0.15 0.15 0.17 1"/></material>
  <material name="red"><color rgba="0.75 0.12 0.1 1"/></material>
  <link name="base_footprint">
  </link>
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.089"/>
      <mass value="116.0"/>
      <inertia ixx="4.84203" ixy="0" ixz="0" iyy="4.84203" iyz="0" izz="8.16833"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.089" rpy="0 0 0"/>
      <geometry><box size="0.65 0.65 0.28"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.089" rpy="0 0 0"/>
      <geometry><box size="0.65 0.65 0.28"/></geometry>
    </collision>
  </link>
  <joint name="base_footprint_joint" type="fixed">
    <parent link="base_footprint"/>
    <child link="base_link"/>
    <origin xyz="0 0 0.051" rpy="0 0 0"/>
  </joint>
  <link name="torso_lift_link">
    <inertial>
      <origin xyz="-0.09 0 -0.28"/>
      <mass value="36.4"/>
      <inertia ixx="2.52495" ixy="0" ixz="0" iyy="2.24467" iyz="0" izz="0.690387"/>
    </inertial>
    <visual>
      <origin xyz="-0.09 0 -0.28" rpy="0 0 0"/>
      <geometry><box size="0.26 0.4 0.82"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.09 0 -0.28" rpy="0 0 0"/>
      <geometry><box size="0.26 0.4 0.82"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.02 0 0.0" rpy="0 0 0"/>
      <geometry><box size="0.16 0.56 0.12"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.02 0 0.0" rpy="0 0 0"/>
      <geometry><box size="0.16 0.56 0.12"/></geometry>
    </collision>
  </link>
  <joint name="torso_lift_joint" type="prismatic">
    <parent link="base_link"/>
    <child link="torso_lift_link"/>
    <origin xyz="-0.05 0 0.739675" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.0" upper="0.33" effort="10000" velocity="0.013"/>
  </joint>
  <link name="head_pan_link">
    <inertial>
      <origin xyz="0 0 -0.05"/>
      <mass value="1.6"/>
      <inertia ixx="0.00233333" ixy="0" ixz="0" iyy="0.00233333" iyz="0" izz="0.002"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.1"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="head_pan_joint" type="revolute">
    <parent link="torso_lift_link"/>
    <child link="head_pan_link"/>
    <origin xyz="-0.01707 0.0 0.38145" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.007" upper="3.007" effort="2.645" velocity="6"/>
  </joint>
  <link name="head_tilt_link">
    <inertial>
      <origin xyz="0.02 0 0.04"/>
      <mass value="2.0"/>
      <inertia ixx="0.0194667" ixy="0" ixz="0" iyy="0.00666667" iyz="0" izz="0.0213333"/>
    </inertial>
    <visual>
      <origin xyz="0.02 0 0.04" rpy="0 0 0"/>
      <geometry><box size="0.16 0.32 0.12"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.02 0 0.04" rpy="0 0 0"/>
      <geometry><box size="0.16 0.32 0.12"/></geometry>
    </collision>
  </link>
  <joint name="head_tilt_joint" type="revolute">
    <parent link="head_pan_link"/>
    <child link="head_tilt_link"/>
    <origin xyz="0.068 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.471238" upper="1.39626" effort="18" velocity="5"/>
  </joint>
  <link name="head_plate_frame">
  </link>
  <joint name="head_plate_frame_joint" type="fixed">
    <parent link="head_tilt_link"/>
    <child link="head_plate_frame"/>
    <origin xyz="0.0232 0 0.0645" rpy="0 0 0"/>
  </joint>
  <link name="sensor_mount_link">
  </link>
  <joint name="sensor_mount_frame_joint" type="fixed">
    <parent link="head_plate_frame"/>
    <child link="sensor_mount_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="double_stereo_link">
  </link>
  <joint name="double_stereo_frame_joint" type="fixed">
    <parent link="sensor_mount_link"/>
    <child link="double_stereo_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="wide_stereo_link">
  </link>
  <joint name="wide_stereo_frame_joint" type="fixed">
    <parent link="double_stereo_link"/>
    <child link="wide_stereo_link"/>
    <origin xyz="0.045 0.03 0.0501" rpy="0 0 0"/>
  </joint>
  <link name="wide_stereo_optical_frame">
  </link>
  <joint name="wide_stereo_optical_frame_joint" type="fixed">
    <parent link="wide_stereo_link"/>
    <child link="wide_stereo_optical_frame"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 -1.5707963267948966"/>
  </joint>
  <link name="narrow_stereo_link">
  </link>
  <joint name="narrow_stereo_frame_joint" type="fixed">
    <parent link="double_stereo_link"/>
    <child link="narrow_stereo_link"/>
    <origin xyz="0.045 0.06 0.0501" rpy="0 0 0"/>
  </joint>
  <link name="narrow_stereo_optical_frame">
  </link>
  <joint name="narrow_stereo_optical_frame_joint" type="fixed">
    <parent link="narrow_stereo_link"/>
    <child link="narrow_stereo_optical_frame"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 -1.5707963267948966"/>
  </joint>
  <link name="high_def_frame">
  </link>
  <joint name="high_def_frame_joint" type="fixed">
    <parent link="sensor_mount_link"/>
    <child link="high_def_frame"/>
    <origin xyz="0.046457 -0.110 0.054600" rpy="0 0 0"/>
  </joint>
  <link name="high_def_optical_frame">
  </link>
  <joint name="high_def_optical_frame_joint" type="fixed">
    <parent link="high_def_frame"/>
    <child link="high_def_optical_frame"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 -1.5707963267948966"/>
  </joint>
  <link name="r_shoulder_pan_link">
    <inertial>
      <origin xyz="0 0 -0.12"/>
      <mass value="25.8"/>
      <inertia ixx="0.28466" ixy="0" ixz="0" iyy="0.28466" iyz="0" izz="0.129"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <geometry><cylinder radius="0.1" length="0.32"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <geometry><cylinder radius="0.1" length="0.32"/></geometry>
    </collision>
  </link>
  <joint name="r_shoulder_pan_joint" type="revolute">
    <parent link="torso_lift_link"/>
    <child link="r_shoulder_pan_link"/>
    <origin xyz="0.0 -0.188 0.0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.2853981634" upper="0.714601836603" effort="30" velocity="2.088"/>
  </joint>
  <link name="r_shoulder_lift_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="2.7"/>
      <inertia ixx="0.0087" ixy="0" ixz="0" iyy="0.0087" iyz="0" izz="0.0087"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.09"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.09"/></geometry>
    </collision>
  </link>
  <joint name="r_shoulder_lift_joint" type="revolute">
    <parent link="r_shoulder_pan_link"/>
    <child link="r_shoulder_lift_link"/>
    <origin xyz="0.1 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5236" upper="1.3963" effort="30" velocity="2.082"/>
  </joint>
  <link name="r_upper_arm_roll_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="r_upper_arm_roll_joint" type="revolute">
    <parent link="r_shoulder_lift_link"/>
    <child link="r_upper_arm_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.9" upper="0.8" effort="30" velocity="3.27"/>
  </joint>
  <link name="r_upper_arm_link">
    <inertial>
      <origin xyz="0.2 0 0"/>
      <mass value="6.0"/>
      <inertia ixx="0.013" ixy="0" ixz="0" iyy="0.04" iyz="0" izz="0.04"/>
    </inertial>
    <visual>
      <origin xyz="0.2 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.065" length="0.26"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.2 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.065" length="0.26"/></geometry>
    </collision>
  </link>
  <joint name="r_upper_arm_joint" type="fixed">
    <parent link="r_upper_arm_roll_link"/>
    <child link="r_upper_arm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="r_elbow_flex_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1.9"/>
      <inertia ixx="0.0027" ixy="0" ixz="0" iyy="0.0027" iyz="0" izz="0.0027"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
    </collision>
  </link>
  <joint name="r_elbow_flex_joint" type="revolute">
    <parent link="r_upper_arm_link"/>
    <child link="r_elbow_flex_link"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.3213" upper="0.0" effort="30" velocity="3.3"/>
  </joint>
  <link name="r_forearm_roll_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="r_forearm_roll_joint" type="continuous">
    <parent link="r_elbow_flex_link"/>
    <child link="r_forearm_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
  </joint>
  <link name="r_forearm_link">
    <inertial>
      <origin xyz="0.16 0 0"/>
      <mass value="2.7"/>
      <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.012"/>
    </inertial>
    <visual>
      <origin xyz="0.16 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.05" length="0.22"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.16 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.05" length="0.22"/></geometry>
    </collision>
  </link>
  <joint name="r_forearm_joint" type="fixed">
    <parent link="r_forearm_roll_link"/>
    <child link="r_forearm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="r_wrist_flex_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0004" iyz="0" izz="0.0004"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.04"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.04"/></geometry>
    </collision>
  </link>
  <joint name="r_wrist_flex_joint" type="revolute">
    <parent link="r_forearm_link"/>
    <child link="r_wrist_flex_link"/>
    <origin xyz="0.321 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.18" upper="0.0" effort="10" velocity="3.078"/>
  </joint>
  <link name="r_wrist_roll_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="r_wrist_roll_joint" type="continuous">
    <parent link="r_wrist_flex_link"/>
    <child link="r_wrist_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
  </joint>
  <link name="r_gripper_palm_link">
    <inertial>
      <origin xyz="0.05 0 0"/>
      <mass value="0.58"/>
      <inertia ixx="0.000430167" ixy="0" ixz="0" iyy="0.000604167" iyz="0" izz="0.000792667"/>
    </inertial>
    <visual>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.08 0.05"/></geometry>
      <material name="red"/>
    </visual>
    <collision>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.08 0.05"/></geometry>
    </collision>
  </link>
  <joint name="r_gripper_palm_joint" type="fixed">
    <parent link="r_wrist_roll_link"/>
    <child link="r_gripper_palm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="r_gripper_tool_frame">
  </link>
  <joint name="r_gripper_tool_joint" type="fixed">
    <parent link="r_gripper_palm_link"/>
    <child link="r_gripper_tool_frame"/>
    <origin xyz="0.18 0 0" rpy="0 0 0"/>
  </joint>
  <link name="r_gripper_l_finger_link">
    <inertial>
      <origin xyz="0.045 0.008 0"/>
      <mass value="0.17"/>
      <inertia ixx="9.29333e-06" ixy="0" ixz="0" iyy="0.000120417" iyz="0" izz="0.000118377"/>
    </inertial>
    <visual>
      <origin xyz="0.045 0.008 0" rpy="0 0 0"/>
      <geometry><box size="0.09 0.016 0.02"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0.045 0.008 0" rpy="0 0 0"/>
      <geometry><box size="0.09 0.016 0.02"/></geometry>
    </collision>
  </link>
  <joint name="r_gripper_l_finger_joint" type="revolute">
    <parent link="r_gripper_palm_link"/>
    <child link="r_gripper_l_finger_link"/>
    <origin xyz="0.07691 0.01 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.0" upper="0.548" effort="1000.0" velocity="0.5"/>
  </joint>
  <link name="r_gripper_r_finger_link">
    <inertial>
      <origin xyz="0.045 -0.008 0"/>
      <mass value="0.17"/>
      <inertia ixx="9.29333e-06" ixy="0" ixz="0" iyy="0.000120417" iyz="0" izz="0.000118377"/>
    </inertial>
    <visual>
      <origin xyz="0.045 -0.008 0" rpy="0 0 0"/>
      <geometry><box size="0.09 0.016 0.02"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0.045 -0.008 0" rpy="0 0 0"/>
      <geometry><box size="0.09 0.016 0.02"/></geometry>
    </collision>
  </link>
  <joint name="r_gripper_r_finger_joint" type="revolute">
    <parent link="r_gripper_palm_link"/>
    <child link="r_gripper_r_finger_link"/>
    <origin xyz="0.07691 -0.01 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0.0" upper="0.548" effort="1000.0" velocity="0.5"/>
    <mimic joint="r_gripper_l_finger_joint" multiplier="1" offset="0"/>
  </joint>
  <link name="r_gripper_l_finger_tip_link">
    <inertial>
      <origin xyz="0.02 0 0"/>
      <mass value="0.04"/>
      <inertia ixx="1.81333e-06" ixy="0" ixz="0" iyy="6.66667e-06" iyz="0" izz="5.81333e-06"/>
    </inertial>
    <visual>
      <origin xyz="0.02 -0.004 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.012 0.02"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0.02 -0.004 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.012 0.02"/></geometry>
    </collision>
  </link>
  <joint name="r_gripper_l_finger_tip_joint" type="revolute">
    <parent link="r_gripper_l_finger_link"/>
    <child link="r_gripper_l_finger_tip_link"/>
    <origin xyz="0.09137 0.00495 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0.0" upper="0.548" effort="1000.0" velocity="0.5"/>
    <mimic joint="r_gripper_l_finger_joint" multiplier="1" offset="0"/>
  </joint>
  <link name="r_gripper_r_finger_tip_link">
    <inertial>
      <origin xyz="0.02 0 0"/>
      <mass value="0.04"/>
      <inertia ixx="1.81333e-06" ixy="0" ixz="0" iyy="6.66667e-06" iyz="0" izz="5.81333e-06"/>
    </inertial>
    <visual>
      <origin xyz="0.02 0.004 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.012 0.02"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0.02 0.004 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.012 0.02"/></geometry>
    </collision>
  </link>
  <joint name="r_gripper_r_finger_tip_joint" type="revolute">
    <parent link="r_gripper_r_finger_link"/>
    <child link="r_gripper_r_finger_tip_link"/>
    <origin xyz="0.09137 -0.00495 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.0" upper="0.548" effort="1000.0" velocity="0.5"/>
    <mimic joint="r_gripper_l_finger_joint" multiplier="1" offset="0"/>
  </joint>
  <link name="l_shoulder_pan_link">
    <inertial>
      <origin xyz="0 0 -0.12"/>
      <mass value="25.8"/>
      <inertia ixx="0.28466" ixy="0" ixz="0" iyy="0.28466" iyz="0" izz="0.129"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <geometry><cylinder radius="0.1" length="0.32"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <geometry><cylinder radius="0.1" length="0.32"/></geometry>
    </collision>
  </link>
  <joint name="l_shoulder_pan_joint" type="revolute">
    <parent link="torso_lift_link"/>
    <child link="l_shoulder_pan_link"/>
    <origin xyz="0.0 0.188 0.0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.714601836603" upper="2.2853981634" effort="30" velocity="2.088"/>
  </joint>
  <link name="l_shoulder_lift_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="2.7"/>
      <inertia ixx="0.0087" ixy="0" ixz="0" iyy="0.0087" iyz="0" izz="0.0087"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.09"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.09"/></geometry>
    </collision>
  </link>
  <joint name="l_shoulder_lift_joint" type="revolute">
    <parent link="l_shoulder_pan_link"/>
    <child link="l_shoulder_lift_link"/>
    <origin xyz="0.1 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5236" upper="1.3963" effort="30" velocity="2.082"/>
  </joint>
  <link name="l_upper_arm_roll_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="l_upper_arm_roll_joint" type="revolute">
    <parent link="l_shoulder_lift_link"/>
    <child link="l_upper_arm_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="3.9" effort="30" velocity="3.27"/>
  </joint>
  <link name="l_upper_arm_link">
    <inertial>
      <origin xyz="0.2 0 0"/>
      <mass value="6.0"/>
      <inertia ixx="0.013" ixy="0" ixz="0" iyy="0.04" iyz="0" izz="0.04"/>
    </inertial>
    <visual>
      <origin xyz="0.2 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.065" length="0.26"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.2 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.065" length="0.26"/></geometry>
    </collision>
  </link>
  <joint name="l_upper_arm_joint" type="fixed">
    <parent link="l_upper_arm_roll_link"/>
    <child link="l_upper_arm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="l_elbow_flex_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1.9"/>
      <inertia ixx="0.0027" ixy="0" ixz="0" iyy="0.0027" iyz="0" izz="0.0027"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
    </collision>
  </link>
  <joint name="l_elbow_flex_joint" type="revolute">
    <parent link="l_upper_arm_link"/>
    <child link="l_elbow_flex_link"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.3213" upper="0.0" effort="30" velocity="3.3"/>
  </joint>
  <link name="l_forearm_roll_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="l_forearm_roll_joint" type="continuous">
    <parent link="l_elbow_flex_link"/>
    <child link="l_forearm_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
  </joint>
  <link name="l_forearm_link">
    <inertial>
      <origin xyz="0.16 0 0"/>
      <mass value="2.7"/>
      <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.012"/>
    </inertial>
    <visual>
      <origin xyz="0.16 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.05" length="0.22"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.16 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.05" length="0.22"/></geometry>
    </collision>
  </link>
  <joint name="l_forearm_joint" type="fixed">
    <parent link="l_forearm_roll_link"/>
    <child link="l_forearm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="l_wrist_flex_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0004" iyz="0" izz="0.0004"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.04"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.04"/></geometry>
    </collision>
  </link>
  <joint name="l_wrist_flex_joint" type="revolute">
    <parent link="l_forearm_link"/>
    <child link="l_wrist_flex_link"/>
    <origin xyz="0.321 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.18" upper="0.0" effort="10" velocity="3.078"/>
  </joint>
  <link name="l_wrist_roll_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="l_wrist_roll_joint" type="continuous">
    <parent link="l_wrist_flex_link"/>
    <child link="l_wrist_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
  </joint>
  <link name="l_gripper_palm_link">
    <inertial>
      <origin xyz="0.05 0 0"/>
      <mass value="0.58"/>
      <inertia ixx="0.000430167" ixy="0" ixz="0" iyy="0.000604167" iyz="0" izz="0.000792667"/>
    </inertial>
    <visual>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.08 0.05"/></geometry>
      <material name="red"/>
    </visual>
    <collision>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.08 0.05"/></geometry>
    </collision>
  </link>
  <joint name="l_gripper_palm_joint" type="fixed">
    <parent link="l_wrist_roll_link"/>
    <child link="l_gripper_palm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="l_gripper_tool_frame">
  </link>
  <joint name="l_gripper_tool_joint" type="fixed">
    <parent link="l_gripper_palm_link"/>
    <child link="l_gripper_tool_frame"/>
    <origin xyz="0.18 0 0" rpy="0 0 0"/>
  </joint>
  <link name="l_gripper_l_finger_link">
    <inertial>
      <origin xyz="0.045 0.008 0"/>
      <mass value="0.17"/>
      <inertia ixx="9.29333e-06" ixy="0" ixz="0" iyy="0.000120417" iyz="0" izz="0.000118377"/>
    </inertial>
    <visual>
      <origin xyz="0.045 0.008 0" rpy="0 0 0"/>
      <geometry><box size="0.09 0.016 0.02"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0.045 0.008 0" rpy="0 0 0"/>
      <geometry><box size="0.09 0.016 0.02"/></geometry>
    </collision>
  </link>
  <joint name="l_gripper_l_finger_joint" type="revolute">
    <parent link="l_gripper_palm_link"/>
    <child link="l_gripper_l_finger_link"/>
    <origin xyz="0.07691 0.01 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.0" upper="0.548" effort="1000.0" velocity="0.5"/>
  </joint>
  <link name="l_gripper_r_finger_link">
    <inertial>
      <origin xyz="0.045 -0.008 0"/>
      <mass value="0.17"/>
      <inertia ixx="9.29333e-06" ixy="0" ixz="0" iyy="0.000120417" iyz="0" izz="0.000118377"/>
    </inertial>
    <visual>
      <origin xyz="0.045 -0.008 0" rpy="0 0 0"/>
      <geometry><box size="0.09 0.016 0.02"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0.045 -0.008 0" rpy="0 0 0"/>
      <geometry><box size="0.09 0.016 0.02"/></geometry>
    </collision>
  </link>
  <joint name="l_gripper_r_finger_joint" type="revolute">
    <parent link="l_gripper_palm_link"/>
    <child link="l_gripper_r_finger_link"/>
    <origin xyz="0.07691 -0.01 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0.0" upper="0.548" effort="1000.0" velocity="0.5"/>
    <mimic joint="l_gripper_l_finger_joint" multiplier="1" offset="0"/>
  </joint>
  <link name="l_gripper_l_finger_tip_link">
    <inertial>
      <origin xyz="0.02 0 0"/>
      <mass value="0.04"/>
      <inertia ixx="1.81333e-06" ixy="0" ixz="0" iyy="6.66667e-06" iyz="0" izz="5.81333e-06"/>
    </inertial>
    <visual>
      <origin xyz="0.02 -0.004 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.012 0.02"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0.02 -0.004 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.012 0.02"/></geometry>
    </collision>
  </link>
  <joint name="l_gripper_l_finger_tip_joint" type="revolute">
    <parent link="l_gripper_l_finger_link"/>
    <child link="l_gripper_l_finger_tip_link"/>
    <origin xyz="0.09137 0.00495 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0.0" upper="0.548" effort="1000.0" velocity="0.5"/>
    <mimic joint="l_gripper_l_finger_joint" multiplier="1" offset="0"/>
  </joint>
  <link name="l_gripper_r_finger_tip_link">
    <inertial>
      <origin xyz="0.02 0 0"/>
      <mass value="0.04"/>
      <inertia ixx="1.81333e-06" ixy="0" ixz="0" iyy="6.66667e-06" iyz="0" izz="5.81333e-06"/>
    </inertial>
    <visual>
      <origin xyz="0.02 0.004 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.012 0.02"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0.02 0.004 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.012 0.02"/></geometry>
    </collision>
  </link>
  <joint name="l_gripper_r_finger_tip_joint" type="revolute">
    <parent link="l_gripper_r_finger_link"/>
    <child link="l_gripper_r_finger_tip_link"/>
    <origin xyz="0.09137 -0.00495 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.0" upper="0.548" effort="1000.0" velocity="0.5"/>
    <mimic joint="l_gripper_l_finger_joint" multiplier="1" offset="0"/>
  </joint>
</robot>
