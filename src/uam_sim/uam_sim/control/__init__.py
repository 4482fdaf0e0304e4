"""Controllers of the UAV itself: the PID hover controller."""
