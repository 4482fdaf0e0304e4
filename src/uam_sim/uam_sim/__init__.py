"""Plant of the aerial manipulator (paper Sec 2 and 4).

The physics lives in plain numpy modules (`model`, `disturbances`, `sensors`,
`control`); `nodes` wraps them thinly as rclpy nodes.
"""
