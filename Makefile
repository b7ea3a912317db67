# Two targets a new user needs: `make demo` (set up + main job) and `make test` (set up + tests).
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed-stamp
OUT ?= out/demo

.PHONY: setup demo test test-slow bench lint clean warm

$(STAMP): pyproject.toml Makefile
	@$(PY) -m venv $(VENV) 2>/dev/null || { \
	  if [ "$$(id -u)" = 0 ]; then apt-get update -qq && apt-get install -y -qq python3-venv && $(PY) -m venv $(VENV); \
	  else echo "python3 -m venv failed: install python3-venv" >&2; exit 1; fi; }
	@# Video rendering uses OSMesa; without root the code falls back to Mesa EGL (truckride.render).
	@if [ "$$(id -u)" = 0 ]; then \
	  dpkg -s libosmesa6 >/dev/null 2>&1 || { apt-get update -qq && apt-get install -y -qq libosmesa6 >/dev/null; } \
	  || echo "note: libosmesa6 not installed; rendering will use EGL"; \
	else echo "note: not root, libosmesa6 not installed; rendering will use EGL"; fi
	$(BIN)/python -m pip install -q --upgrade pip
	$(BIN)/python -m pip install -q -e ".[dev,control,stats,parallel,gym]"
	@# numba kernels compiled once here (cached on disk), so the first drive does not compile them
	-$(BIN)/python -m truckride._warm --quiet
	@touch $(STAMP)

setup: $(STAMP)

# Compile the numba kernels again (after editing a kernel's source; `make setup` does it once).
warm: $(STAMP)
	$(BIN)/python -m truckride._warm

# The main job: the MuJoCo truck over an ISO 8608 class C road, ISO 2631 report, plots, video.
demo: $(STAMP)
	@mkdir -p $(OUT)
	$(BIN)/truckride drive --road C --speed 60 --duration 20 --seed 1 --out $(OUT) --video $(OUT)/drive.mp4

test: $(STAMP)
	$(BIN)/python -m pytest -q

test-slow: $(STAMP)
	$(BIN)/python -m pytest -q -m slow

bench: $(STAMP)
	@for b in benchmarks/bench_*.py; do echo "== $$b"; $(BIN)/python $$b || exit 1; done

lint: $(STAMP)
	$(BIN)/ruff check truckride tests benchmarks

clean:
	rm -rf $(VENV) out .pytest_cache
