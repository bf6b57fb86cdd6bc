# The two commands of the README. Both install what is missing first (scripts/setup.sh).
#   make render   render the bundled scenes into out/
#   make test     lint (ruff) and run the test suite
.PHONY: render test setup setup-test lint format bench

render: setup
	.venv/bin/a4wgpu render

test: setup-test
	.venv/bin/ruff check .
	.venv/bin/ruff format --check .
	.venv/bin/python -m pytest -q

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
