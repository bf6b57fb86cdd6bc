# The two commands of the README. Both install what is missing first (scripts/setup.sh).
#   make render   render the bundled scenes into out/
#   make test     lint (ruff) and run the test suite
.PHONY: render test setup setup-test lint format bench

render: setup
	.venv/bin/a4wgpu render

# The suite on two workers, each test file whole on one (its module fixtures, such as the
# graded class, set up once): 84 s against 132 s in one process on two cores.
test: setup-test
	.venv/bin/ruff check .
	.venv/bin/ruff format --check .
	.venv/bin/python -m pytest -q -n 2 --dist loadfile

setup:
	@./scripts/setup.sh

setup-test:
	@./scripts/setup.sh --test

format: setup-test
	.venv/bin/ruff format .
	.venv/bin/ruff check --fix .

bench: setup
	.venv/bin/python benchmarks/frame_times.py
	.venv/bin/python benchmarks/pipeline_build.py
