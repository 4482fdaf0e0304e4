"""A run for other tools: as a bag of our messages, with the standard ROS 2 messages, as a
MATLAB file, as an animation, and the Foxglove layout that shows it."""
