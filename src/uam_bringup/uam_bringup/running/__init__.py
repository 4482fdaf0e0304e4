"""Running scenarios: in one process (the runner) or through the node graph (the launcher, its
DDS domains, executables and the container of several nodes), and showing their progress."""
