"""The compiled batched engine of the campaigns (issue 28): the whole lock-step of a realization in one
compiled loop, a batch of realizations in parallel, the score streamed inside the loop.

One concept per module: `layout` (the slots of the streamed figures), `inputs` (a realization's
signals and constants, prepared in Python from the scenario), `kernel` (the compiled step loop and
the parallel batch), `scores` (the streamed figures as a Score and a Verdict), `engine` (run a batch
of scenarios: `run_batch`). ROS-free; the planar model only (plant.model: planar).
"""
