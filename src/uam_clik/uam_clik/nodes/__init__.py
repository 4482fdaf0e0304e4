"""rclpy nodes of uam_clik: parameters, topics and timing only."""
