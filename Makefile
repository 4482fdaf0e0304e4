# The two commands of the README: `make run` and `make test`. Both set up the
# workspace first (tools/bootstrap.sh, idempotent).
.PHONY: setup run test bench clean

setup:
	@tools/bootstrap.sh

run: setup
	@tools/in-env uam run fig12_acc

# Lint, mypy on the ROS-free modules, the unit tests (no ROS importable), then the graph tests.
test: setup
	@tools/in-env ruff check src tests bench
	@tools/in-env mypy
	@tools/in-env python -m pytest tests/unit
	@tools/in-env python -m pytest tests/graph

clean:
	rm -rf build install log .venv
