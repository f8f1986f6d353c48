# expect: 9:16: robot.grasp_frame: frame 'tcp' is not in arm7.urdf; links: iiwa_link_0, iiwa_link_1, iiwa_link_2, iiwa_link_3, iiwa_link_4, iiwa_link_5, iiwa_link_6, iiwa_link_7, camera_optical_frame, grasp_frame, wsg_finger_left, wsg_finger_right
# expect: 10:17: robot.camera_frame: frame 'camera_color_optical_frame' is not in arm7.urdf; links: iiwa_link_0, iiwa_link_1, iiwa_link_2, iiwa_link_3, iiwa_link_4, iiwa_link_5, iiwa_link_6, iiwa_link_7, camera_optical_frame, grasp_frame, wsg_finger_left, wsg_finger_right
# The grasp and camera frames the cell names must be frames of its URDF.
kind: cell
name: missing_frames
robot:
  urdf: ../cells/urdf/arm7.urdf
  home: [0, 0, 0, 0, 0, 0, 0]
  grasp_frame: tcp
  camera_frame: camera_color_optical_frame
  arm_joints: [iiwa_joint_1, iiwa_joint_2, iiwa_joint_3, iiwa_joint_4,
               iiwa_joint_5, iiwa_joint_6, iiwa_joint_7]
  finger_joints: [wsg_finger_left_joint, wsg_finger_right_joint]
  hand_links: [wsg_finger_left, wsg_finger_right]
  pad_links: [wsg_finger_left, wsg_finger_right]
  acceleration_limits: [3.0, 3.0, 3.5, 3.5, 4.0, 5.0, 5.0]
