# The two commands of the README: `make run` and `make test`. Both set up the
# workspace first (tools/bootstrap.sh, idempotent).
.PHONY: setup run test bench clean

setup:
	@tools/bootstrap.sh

run: setup
	@tools/in-env uam run fig12_acc

# The modules that import rclpy or the ament index, type-checked in the graph stage (mypy.ini).
GRAPH_TYPED = $(wildcard src/uam_sim/uam_sim/nodes/*.py src/uam_clik/uam_clik/nodes/*.py \
	src/uam_bringup/uam_bringup/running/*.py src/uam_bringup/uam_bringup/cli/*.py)

# Lint; mypy on the ROS-free modules while the numba kernels compile into the disk cache, each once
# (tools/compile_kernels.py: the batched engine's beside the others, on the two cores); the unit
# tests (no ROS importable; spread over the cores a file per worker, so a file's module fixtures run
# once); then mypy on the nodes, the launcher, the container and the command line, and the graph
# tests (one at a time: each runs a graph of processes that takes the cores, and several check
# timing); each lists its slowest tests (the budget).
test: setup
	@tools/in-env ruff check src tests bench tools
	@tools/in-env python tools/compile_kernels.py batch & batch=$$!; \
	tools/in-env python tools/compile_kernels.py planar spatial & others=$$!; \
	tools/in-env mypy; typed=$$?; wait $$batch; engine=$$?; wait $$others; rest=$$?; \
	[ $$typed -eq 0 ] && [ $$engine -eq 0 ] && [ $$rest -eq 0 ]
	@tools/in-env python -m pytest tests/unit -n auto --dist loadfile --durations=20
	@tools/in-env mypy $(GRAPH_TYPED)
	@tools/in-env python -m pytest tests/graph --durations=20

clean:
	rm -rf build install log .venv
