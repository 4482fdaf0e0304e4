"""The plant's model: kinematics, the Newton-Euler recursion, dynamics, the step."""
