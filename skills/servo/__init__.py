"""3D-point visual servoing of the eye-in-hand camera (section 4.3.1), in small pure pieces.

keypoint_matcher (ORB, ratio test, RANSAC homography) → point_lifting (pixels + depth → 3D)
→ rigid_fit (RANSAC rigid transform between the views, the outlier gate and the pose)
→ interaction_matrix (L of 3D points, the twist of (4.7)) → frame_velocity (DLS joint rates)
→ point_servo (one camera frame in, one twist out) → servo_run (the runs on a backend).
"""
