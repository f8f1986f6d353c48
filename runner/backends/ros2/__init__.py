"""The `ros2` backend: a ROS 2 cell over Cyclone DDS (no rclpy), the simulator served as one, and
the `replay` backend re-running control against a ros2 run's bag.

One concept per module: messages (the ROS 2 IDL types), byte_payload (fast uint8 sequences),
participant (DDS on loopback by default), conversions (messages <-> runner.api observations),
input_stream (latest sample + watchdog), loop_clock (wall clock, late ticks), command_limits
(what is checked before a command is sent), bag_recorder (the run's traffic as a ROS 2 bag),
bag_conversion (that bag as a rerun recording), bag_timeline (that bag as the replay reads it),
command_deviation (replayed commands against recorded ones), ros2_backend (the Backend),
replay_backend (the Backend over a bag), sim_driver (the simulator served over the same topics),
plugin (the entry points).
"""
