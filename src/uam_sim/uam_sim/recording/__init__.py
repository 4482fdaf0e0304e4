"""Recording runs as rosbag2 MCAP bags (rosbags; no rclpy)."""
