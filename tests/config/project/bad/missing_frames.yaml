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
