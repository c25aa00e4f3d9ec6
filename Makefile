# Two entry points: `make run` (the main job on the simulated robot) and `make test`.
PY ?= python3.11
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
TESTSTAMP := $(VENV)/.installed-test

.PHONY: run test bench view clean system-deps test-deps image

$(BIN)/python: | system-deps
	$(PY) -m venv $(VENV)
	$(BIN)/pip install -q --upgrade pip

# Debian packages, installed when missing and root, each named with what it is for
# (tools/system-deps.sh): python3.11-venv, OSMesa, libgomp and libGL for `make run`; for `make test` also podman
# and its network stack (iptables included), debootstrap, Chromium, iproute2 and openssl.
system-deps:
	@PY=$(PY) bash tools/system-deps.sh run

test-deps:
	@PY=$(PY) bash tools/system-deps.sh test

$(STAMP): pyproject.toml | $(BIN)/python
	@t=$$(date +%s); $(BIN)/pip install -q -e '.[view]' 2>&1 | grep -v -e BuildBackendWarning -e '^ ' || true; \
	  $(BIN)/python -c 'import zenoqi.services, mujoco, zenoh' && echo "make: zenoqi installed into $(VENV) in $$(( $$(date +%s) - t )) s"
	@touch $@

$(TESTSTAMP): pyproject.toml $(STAMP)
	@t=$$(date +%s); $(BIN)/pip install -q -e '.[test]' 2>&1 | grep -v -e BuildBackendWarning -e '^ ' || true; \
	  $(BIN)/python -c 'import pytest' && echo "make: test tools installed into $(VENV) in $$(( $$(date +%s) - t )) s"
	@touch $@

run: system-deps $(STAMP)
	$(BIN)/python -m zenoqi.services.demo $(if $(VIEW),--view)

# the linter and the type checker first (seconds), then the suite
test: system-deps test-deps $(TESTSTAMP)
	@t=$$(date +%s); $(BIN)/ruff check -q . && echo "make: ruff clean in $$(( $$(date +%s) - t )) s"
	@t=$$(date +%s); out=$$($(BIN)/mypy) || { echo "$$out"; exit 1; }; echo "make: mypy clean in $$(( $$(date +%s) - t )) s"
	$(BIN)/python -m pytest

# the container image, offline (docker/build.sh; `docker/build.sh --online` pulls python:3.11-slim)
image: test-deps $(STAMP)
	bash docker/build.sh

# the live view of the stack `make run` starts (in another terminal): prints the page's address
view: $(STAMP)
	$(BIN)/python -m zenoqi.services.cli view

bench: $(STAMP)
	$(BIN)/python -m zenoqi.services.cli bench all

clean:
	rm -rf $(VENV) build *.egg-info
