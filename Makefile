# The two commands of the README: `make run` and `make test`. Both set up the
# workspace first (tools/bootstrap.sh, idempotent).
.PHONY: setup run test bench clean

setup:
	@tools/bootstrap.sh

run: setup
	@tools/in-env uam run fig12_acc

test: setup
	@tools/in-env python -m pytest

clean:
	rm -rf build install log .venv
