"""Closed-loop inverse kinematics for the aerial manipulator (paper Sec 3).

The controllers are plain numpy modules; `nodes` wraps them thinly as rclpy nodes.
"""
