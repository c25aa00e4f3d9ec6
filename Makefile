# Two entry points: `make run` (the main job on the simulated robot) and `make test`.
PY ?= python3.11
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
TESTSTAMP := $(VENV)/.installed-test

.PHONY: run test bench clean system-deps

$(BIN)/python:
	$(PY) -m venv $(VENV)
	$(BIN)/pip install -q --upgrade pip

# OSMesa renders MuJoCo pictures on a machine without a GPU; installed when missing and root.
system-deps:
	@if ! ldconfig -p | grep -q libOSMesa; then \
	  if [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null; then \
	    echo "installing libosmesa6 (offscreen rendering)"; \
	    (apt-get install -y -qq libosmesa6 >/dev/null 2>&1 || (apt-get update -qq && apt-get install -y -qq libosmesa6 >/dev/null)); \
	  else echo "warning: libOSMesa not found; pictures will be skipped (apt-get install libosmesa6)"; fi; \
	fi

$(STAMP): pyproject.toml | $(BIN)/python
	$(BIN)/pip install -q -e .
	touch $@

$(TESTSTAMP): pyproject.toml $(STAMP)
	$(BIN)/pip install -q -e '.[test]'
	touch $@

run: system-deps $(STAMP)
	$(BIN)/python -m services.demo

test: system-deps $(TESTSTAMP)
	$(BIN)/python -m pytest

bench: $(STAMP)
	$(BIN)/python -m services.cli bench all

clean:
	rm -rf $(VENV) build *.egg-info
