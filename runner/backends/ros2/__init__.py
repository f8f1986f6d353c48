"""The `ros2` backend: a ROS 2 cell over Cyclone DDS (no rclpy), and the simulator served as one.

One concept per module: messages (the ROS 2 IDL types), byte_payload (fast uint8 sequences),
participant (DDS on loopback by default), conversions (messages <-> runner.api observations),
input_stream (latest sample + watchdog), loop_clock (wall clock, late ticks), bag_recorder
(the run's traffic as a ROS 2 bag), ros2_backend (the Backend), sim_driver (the simulator
served over the same topics), plugin (the entry point).
"""
