#!/usr/bin/env bash
# `make test` (or another make target) on a fresh machine: a minimal Debian bookworm root made by
# debootstrap with only Python 3.11 and make, this checkout's committed tree copied in, the
# target run there in a chroot, as root, with a clean environment. What the project's own files
# do not install is not there, so a missing install step fails here as it would for a new user.
#
#   sudo tools/fresh-machine.sh                 # make test, in /var/tmp/zenoqi-fresh
#   sudo tools/fresh-machine.sh run             # make run
#   ROOT=/somewhere KEEP=1 tools/fresh-machine.sh test   # keep the root afterwards (to look in)
#
# Needs root, debootstrap and the network to Debian's and Python's package indexes. The chroot
# shares this machine's network, /proc, /sys and /dev (podman runs inside it); the log is
# $ROOT.log. Prints how long each part took; exits with the target's status.
set -euo pipefail
cd "$(dirname "$0")/.."

target=${1:-test}
ROOT=${ROOT:-/var/tmp/zenoqi-fresh}
LOG=${LOG:-$ROOT.log}
[ "$(id -u)" = 0 ] || { echo "fresh-machine.sh: needs root (debootstrap and chroot)" >&2; exit 2; }
command -v debootstrap >/dev/null || { echo "fresh-machine.sh: needs debootstrap (apt-get install debootstrap)" >&2; exit 2; }

cleanup() {
  # everything mounted below the root, the chroot's own mounts (podman's layers, network
  # namespaces) included, lazily; never a removal into a mount that is still there
  umount -R -l "$ROOT" 2>/dev/null || true
  if grep -q " $ROOT[/ ]" /proc/mounts; then echo "fresh-machine: mounts left under $ROOT; not removed" >&2
  elif [ -z "${KEEP:-}" ]; then rm -rf --one-file-system "$ROOT"; fi
}
trap cleanup EXIT
bind() { mkdir -p "$ROOT$1"; mount --rbind "$1" "$ROOT$1"; mount --make-rslave "$ROOT$1"; }

t=$(date +%s)
if grep -q " $ROOT[/ ]" /proc/mounts; then echo "fresh-machine: $ROOT has mounts left from a run: umount -R $ROOT" >&2; exit 2; fi
rm -rf --one-file-system "$ROOT"
mirror=$(sed -n 's/^URIs: *\([^ ]*debian\)$/\1/p' /etc/apt/sources.list.d/debian.sources 2>/dev/null | head -n1 || true)
# minbase: the essential packages and apt; python3 is Debian bookworm's CPython 3.11
debootstrap --variant=minbase --include=python3,make bookworm "$ROOT" $mirror >"$LOG" 2>&1
echo "fresh-machine: Debian bookworm minbase with python3 $(chroot "$ROOT" python3 -c 'import platform; print(platform.python_version())') and make, in $(( $(date +%s) - t )) s"

# the committed tree, as a clone would have it (no .venv, no caches, no untracked files)
mkdir -p "$ROOT/zenoqi"
git archive HEAD | tar -x -C "$ROOT/zenoqi"
[ -d ../shared ] && cp -r ../shared "$ROOT/shared"  # the data the docs and some tests read beside the checkout
cp /etc/resolv.conf "$ROOT/etc/resolv.conf"
# this machine's trust store, for pip: where the network goes through a TLS proxy, its CA is
# there and not in pip's own bundle (a machine on the open internet needs neither)
trust=()
ca=${SSL_CERT_FILE:-/etc/ssl/certs/ca-certificates.crt}
if [ -f "$ca" ]; then
  cp "$ca" "$ROOT/etc/host-ca.crt"
  trust=(PIP_CERT=/etc/host-ca.crt SSL_CERT_FILE=/etc/host-ca.crt)
fi
# the root a mount point of its own, as a machine's / is: podman remounts it for its layers,
# and `ip netns` makes it a slave mount (both fail on a plain directory)
mount --bind "$ROOT" "$ROOT" && mount --make-private "$ROOT"
bind /proc; bind /sys; bind /dev
mkdir -p "$ROOT/run" && mount -t tmpfs tmpfs "$ROOT/run"

t=$(date +%s)
set +e
chroot "$ROOT" /usr/bin/env -i HOME=/root LANG=C.UTF-8 PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin "${trust[@]}" \
  bash -c "cd /zenoqi && make $target" 2>&1 | tee -a "$LOG"
status=${PIPESTATUS[0]}
set -e
echo "fresh-machine: make $target exited $status in $(( $(date +%s) - t )) s (log: $LOG)"
exit "$status"
