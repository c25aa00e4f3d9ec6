# Two entry points: `make run` (the main job on the simulated robot) and `make test`.
PY ?= python3.11
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
TESTSTAMP := $(VENV)/.installed-test

.PHONY: run test bench view clean system-deps container-deps browser-deps image

$(BIN)/python:
	$(PY) -m venv $(VENV)
	$(BIN)/pip install -q --upgrade pip

# Debian packages, installed when missing and root: OSMesa renders MuJoCo pictures on a machine
# without a GPU; podman, runc and debootstrap build and run the containers (tests/test_containers.py).
APT_INSTALL = apt-get install -y -qq --no-install-recommends
system-deps:
	@if ! ldconfig -p | grep -q libOSMesa; then \
	  if [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null; then \
	    echo "installing libosmesa6 (offscreen rendering)"; \
	    ($(APT_INSTALL) libosmesa6 >/dev/null 2>&1 || (apt-get update -qq && $(APT_INSTALL) libosmesa6 >/dev/null)); \
	  else echo "warning: libOSMesa not found; pictures will be skipped (apt-get install libosmesa6)"; fi; \
	fi

container-deps:
	@if ! command -v podman >/dev/null || ! command -v runc >/dev/null || ! command -v debootstrap >/dev/null; then \
	  if [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null; then \
	    echo "installing podman, runc, debootstrap (the container test)"; \
	    PKGS="podman runc debootstrap netavark aardvark-dns fuse-overlayfs uidmap"; \
	    ($(APT_INSTALL) $$PKGS >/dev/null 2>&1 || (apt-get update -qq && $(APT_INSTALL) $$PKGS >/dev/null)); \
	  else echo "warning: podman not found; the container test will be skipped (apt-get install podman runc debootstrap)"; fi; \
	fi

$(STAMP): pyproject.toml | $(BIN)/python
	$(BIN)/pip install -q -e '.[view]'
	touch $@

# Chromium, headless, loads the live view's page in its test (tests/test_view.py)
browser-deps:
	@if ! command -v chromium >/dev/null && ! command -v chromium-browser >/dev/null; then \
	  if [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null; then \
	    echo "installing chromium (the view's browser test)"; \
	    ($(APT_INSTALL) chromium >/dev/null 2>&1 || (apt-get update -qq && $(APT_INSTALL) chromium >/dev/null)); \
	  else echo "warning: chromium not found; the view's browser tests will be skipped (apt-get install chromium)"; fi; \
	fi

$(TESTSTAMP): pyproject.toml $(STAMP)
	$(BIN)/pip install -q -e '.[test]'
	touch $@

run: system-deps $(STAMP)
	$(BIN)/python -m services.demo $(if $(VIEW),--view)

test: system-deps container-deps browser-deps $(TESTSTAMP)
	$(BIN)/python -m pytest

# the container image, offline (docker/build.sh; `docker/build.sh --online` pulls python:3.11-slim)
image: container-deps $(STAMP)
	bash docker/build.sh

# the live view of the stack `make run` starts (in another terminal): prints the page's address
view: $(STAMP)
	$(BIN)/python -m services.cli view

bench: $(STAMP)
	$(BIN)/python -m services.cli bench all

clean:
	rm -rf $(VENV) build *.egg-info
