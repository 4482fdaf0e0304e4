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

# Lint, mypy on the ROS-free modules, the unit tests (no ROS importable; spread over the cores a
# file per worker, so a file's module fixtures run once), then mypy on the nodes, the launcher, the
# container and the command line, and the graph tests (one at a time: each runs a graph of
# processes that takes the cores, and several check timing); each lists its slowest tests (the budget).
test: setup
	@tools/in-env ruff check src tests bench
	@tools/in-env mypy
	@tools/in-env python -m pytest tests/unit -n auto --dist loadfile --durations=20
	@tools/in-env mypy $(GRAPH_TYPED)
	@tools/in-env python -m pytest tests/graph --durations=20

clean:
	rm -rf build install log .venv
