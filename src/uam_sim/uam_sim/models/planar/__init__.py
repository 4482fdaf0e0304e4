"""The planar model of the paper (plant.model: planar): a multicopter in the x-z plane carrying a
serial arm; kinematics, the Newton-Euler recursion, dynamics, the step."""
