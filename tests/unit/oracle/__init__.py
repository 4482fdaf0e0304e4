"""The test oracle: the model written a second, independent way (every body's Jacobian,
H as a sum over bodies), against which the chain recursion of uam_sim.models.planar is checked."""
