<?xml version="1.0"?>
<!-- The stand-in arm (cells/urdf/arm7.urdf) with a typo: joint 4 hangs from "iiwa_link3"; otherwise
     the stand-in: seven revolute arm joints, two prismatic fingers, grasp and camera frames. -->
<robot name="arm7">
  <link name="iiwa_link_0"/>
  <link name="iiwa_link_1"/>
  <joint name="iiwa_joint_1" type="revolute"><parent link="iiwa_link_0"/><child link="iiwa_link_1"/><origin xyz="0 0 0.1"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" velocity="1.5" effort="100"/></joint>
  <link name="iiwa_link_2"/>
  <joint name="iiwa_joint_2" type="revolute"><parent link="iiwa_link_1"/><child link="iiwa_link_2"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" velocity="1.5" effort="100"/></joint>
  <link name="iiwa_link_3"/>
  <joint name="iiwa_joint_3" type="revolute"><parent link="iiwa_link_2"/><child link="iiwa_link_3"/><origin xyz="0 0 0.1"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" velocity="1.5" effort="100"/></joint>
  <link name="iiwa_link_4"/>
  <joint name="iiwa_joint_4" type="revolute"><parent link="iiwa_link3"/><child link="iiwa_link_4"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" velocity="1.5" effort="100"/></joint>
  <link name="iiwa_link_5"/>
  <joint name="iiwa_joint_5" type="revolute"><parent link="iiwa_link_4"/><child link="iiwa_link_5"/><origin xyz="0 0 0.1"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" velocity="1.5" effort="100"/></joint>
  <link name="iiwa_link_6"/>
  <joint name="iiwa_joint_6" type="revolute"><parent link="iiwa_link_5"/><child link="iiwa_link_6"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" velocity="1.5" effort="100"/></joint>
  <link name="iiwa_link_7"/>
  <joint name="iiwa_joint_7" type="revolute"><parent link="iiwa_link_6"/><child link="iiwa_link_7"/><origin xyz="0 0 0.1"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" velocity="1.5" effort="100"/></joint>
  <link name="wsg_finger_left"/>
  <joint name="wsg_finger_left_joint" type="prismatic"><parent link="iiwa_link_7"/><child link="wsg_finger_left"/><axis xyz="0 1 0"/><limit lower="0" upper="0.055" velocity="0.42" effort="80"/></joint>
  <link name="wsg_finger_right"/>
  <joint name="wsg_finger_right_joint" type="prismatic"><parent link="iiwa_link_7"/><child link="wsg_finger_right"/><axis xyz="0 -1 0"/><limit lower="0" upper="0.055" velocity="0.42" effort="80"/></joint>
  <link name="grasp_frame"/>
  <joint name="grasp_frame_joint" type="fixed"><parent link="iiwa_link_7"/><child link="grasp_frame"/><origin xyz="0 0 0.134" rpy="-1.5707963 -1.5707963 0"/></joint>
  <link name="camera_optical_frame"/>
  <joint name="camera_joint" type="fixed"><parent link="iiwa_link_7"/><child link="camera_optical_frame"/><origin xyz="-0.06 0 0.06"/></joint>
</robot>
