#!/usr/bin/env bash
# Build the zenoqi image (zenoqi:0.1.0) with podman or docker, whichever is there.
#
#   docker/build.sh            offline: a Debian bookworm base (CPython 3.11, OSMesa) made by
#                              debootstrap from Debian's packages, and a wheelhouse of the
#                              pinned dependencies made on this host; the build needs no network
#   docker/build.sh --online   FROM python:3.11-slim, dependencies from the package index, as a
#                              user with a registry would build it
#
# Both are cached between runs: the base image while it exists (in the engine's storage), the
# wheelhouse while the pinned dependencies are unchanged ($ZENOQI_CACHE, ~/.cache/zenoqi). Prints the seconds each step took and the image's size.
set -euo pipefail
cd "$(dirname "$0")/.."

ENGINE=${ENGINE:-$(command -v podman || command -v docker || true)}
[ -n "$ENGINE" ] || { echo "build.sh: neither podman nor docker is installed" >&2; exit 2; }
case "$ENGINE" in *podman) export CONTAINERS_CONF=${CONTAINERS_CONF:-$PWD/docker/containers.conf} ;; esac
TAG=${TAG:-zenoqi:0.1.0}
# what the offline base holds; its tag names them, so a change of the list makes a new base
BASE_PACKAGES=python3,python3-venv,libosmesa6,libgl1,libgomp1
BASE=${BASE:-zenoqi-base:bookworm-$(echo "$BASE_PACKAGES" | sha256sum | cut -c1-8)}
PY=${PY:-$( [ -x .venv/bin/python ] && echo .venv/bin/python || echo python3.11)}
WHEELS=docker/wheels
mode=${1:-offline}

has_image() { "$ENGINE" image inspect "$1" >/dev/null 2>&1; }
took() { echo "build.sh: $1 in $(( $(date +%s) - $2 )) s"; }

if [ "$mode" = "--online" ]; then
  t=$(date +%s)
  "$ENGINE" build -t "$TAG" -f docker/Dockerfile .
  took "image $TAG (online)" "$t"
  exit 0
fi

if ! has_image "$BASE"; then
  t=$(date +%s)
  command -v debootstrap >/dev/null || { echo "build.sh: debootstrap is needed for the offline base" >&2; exit 2; }
  root=$(mktemp -d)
  # the mirror this host's apt uses (debootstrap's own default otherwise)
  mirror=$(sed -n 's/^URIs: *\([^ ]*debian\)$/\1/p' /etc/apt/sources.list.d/debian.sources 2>/dev/null | head -n1 || true)
  debootstrap --variant=minbase --include="$BASE_PACKAGES" bookworm "$root" $mirror >/dev/null
  rm -rf "$root"/var/cache/apt/archives/*.deb "$root"/var/lib/apt/lists/*
  tar -C "$root" -c . | "$ENGINE" import - "$BASE" >/dev/null
  rm -rf "$root"
  took "base $BASE (debootstrap bookworm)" "$t"
fi

# the wheelhouse is kept outside the checkout (CI clones afresh each run), one per pinned set
deps=$("$PY" -c 'import tomllib; p = tomllib.load(open("pyproject.toml", "rb")); print("\n".join(p["project"]["dependencies"] + p["build-system"]["requires"]))')
cache=${ZENOQI_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/zenoqi}/wheels-$(echo "$deps" | sha256sum | cut -c1-16)
if [ ! -f "$cache/.complete" ]; then
  t=$(date +%s)
  rm -rf "$cache" && mkdir -p "$cache"
  # the pinned run-time dependencies and the build backend, as wheels for this Python
  echo "$deps" | "$PY" -m pip download -q --only-binary :all: -d "$cache" -r /dev/stdin
  touch "$cache/.complete"
  took "wheelhouse ($(ls "$cache"/*.whl | wc -l) wheels, $(du -sh "$cache" | cut -f1))" "$t"
fi
rm -f "$WHEELS"/*.whl
cp -l "$cache"/*.whl "$WHEELS"/ 2>/dev/null || cp "$cache"/*.whl "$WHEELS"/

t=$(date +%s)
"$ENGINE" build --network none --build-arg BASE="$BASE" -t "$TAG" -f docker/Dockerfile . >/dev/null
took "image $TAG (offline)" "$t"
"$ENGINE" image inspect "$TAG" --format 'build.sh: image {{.Size}} bytes'
