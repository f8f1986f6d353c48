<?xml version="1.0"?>
<!-- a 3-joint arm: enough for the config tests, which read joints and frame names only -->
<robot name="arm3">
  <link name="l0"/>
  <link name="l1"/>
  <joint name="j1" type="revolute"><parent link="l0"/><child link="l1"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
  <link name="l2"/>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
  <link name="l3"/>
  <joint name="j3" type="revolute"><parent link="l2"/><child link="l3"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
  <link name="grasp_frame"/>
  <joint name="grasp_joint" type="fixed"><parent link="l3"/><child link="grasp_frame"/></joint>
  <link name="camera_optical_frame"/>
  <joint name="camera_joint" type="fixed"><parent link="l3"/><child link="camera_optical_frame"/></joint>
</robot>
