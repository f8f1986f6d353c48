"""The embedded simulator: the plant the controllers are judged against (never imports `skills`).

One module per physical part:

- `contact_patch`  a soft pad's circular patch: radius (2.24), pressure (2.23), penetration (B.1)
- `bristle_field`  per-element dry friction with elastic stiction + viscous beta_A dA v
- `in_hand_object` the held object: 3 in-plane DOF, gravity and grasp-frame accelerations, drops
- `object_truth`   the object's true parameters from its `sim:` block (`truth_from_config`)
- `gripper`        WSG-50: 50 Hz velocity interface, 5 mm/s dead band, force loop, stall force
- `tactile_sensor` both fingertip sensors: 500 Hz, noise, drifting bias, finger frames
- `arm`            the cell URDF through Pinocchio: joint tracking, grasp-frame motion
- `camera`         RGB-D by a homography warp per visible face, z-buffer, noise
- `scene`          products on fixtures: picked when the fingers close, placed on release
- `simulator`      the parts on one seeded fixed-step clock
- `sim_backend`    `SimBackend`, the `runner.backends.Backend` of it all (`SimBackend.from_cell`)
"""
