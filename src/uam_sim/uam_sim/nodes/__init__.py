"""rclpy nodes of uam_sim: parameters, topics and timing only."""
