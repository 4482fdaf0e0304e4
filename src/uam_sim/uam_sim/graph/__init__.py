"""Running the node graph: executables, domain ids, processes (no rclpy imports)."""
