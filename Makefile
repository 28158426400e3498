# reportgen: `make report` and `make test` do all set-up on a fresh machine (Python and pip only).
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
PIP    := $(BIN)/python -m pip --disable-pip-version-check

.PHONY: report test lint format golden docs bench browser clean

# the runtime alone for `make report`; the test and lint tools on top for everything else
$(VENV)/.installed: pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PIP) install --quiet --upgrade pip
	$(PIP) install --quiet -e .
	touch $@

$(VENV)/.installed-dev: $(VENV)/.installed
	$(PIP) install --quiet -e '.[dev]'
	touch $@

report: $(VENV)/.installed
	$(BIN)/reportgen build configs/seed_report.yaml -o build/seed_report

lint: $(VENV)/.installed-dev
	$(BIN)/ruff check reportgen tests benchmarks configs
	$(BIN)/ruff format --check reportgen tests benchmarks configs

test: $(VENV)/.installed-dev lint
	$(BIN)/python -m pytest -n 2 -q

format: $(VENV)/.installed-dev
	$(BIN)/ruff format reportgen tests benchmarks configs
	$(BIN)/ruff check --fix reportgen tests benchmarks configs

# Regenerate the golden reports under tests/golden/ after an intended change of output.
golden: $(VENV)/.installed-dev
	$(BIN)/python tests/golden/regenerate.py

# Regenerate docs/study-format.md from the study model (a test checks it is current).
docs: $(VENV)/.installed
	$(BIN)/python -c "from reportgen.study.reference import reference_markdown as r; open('docs/study-format.md', 'w').write(r())"

bench: $(VENV)/.installed-dev
	$(BIN)/python benchmarks/bench_sdof_solver.py
	$(BIN)/python benchmarks/bench_response_spectrum.py
	$(BIN)/python benchmarks/bench_shear_building.py

# Chromium for the browser test (skipped, with its reason, when no browser is installed): Debian's package.
browser:
	apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium

clean:
	rm -rf build .pytest_cache .ruff_cache
