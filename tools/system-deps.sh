#!/usr/bin/env bash
# The Debian packages zenoqi needs beyond Python 3.11 and make, installed when missing.
#
#   tools/system-deps.sh run     what `make run` needs (a venv for Python, offscreen pictures)
#   tools/system-deps.sh test    and what `make test` needs (containers, a browser, namespaces, TLS)
#
# Each need is checked by what it provides (a command, a library, a Python module), so a machine
# that has it some other way installs nothing. As root with apt-get, the missing ones are
# installed in one apt-get call and named with the reason; otherwise each is named with the
# command that would install it and the parts that will be skipped. Prints one line with the
# seconds it took when it installed anything.
set -uo pipefail

PY=${PY:-python3.11}
group=${1:-run}
case "$group" in run|test) ;; *) echo "usage: $0 run|test" >&2; exit 2 ;; esac

missing=()   # Debian package names
why=()       # what each is for, in the same order

need() {  # need PACKAGE WHY CHECK...: PACKAGE is missing unless the CHECK command succeeds
  local pkg=$1 reason=$2; shift 2
  if ! "$@" >/dev/null 2>&1; then missing+=("$pkg"); why+=("$reason"); fi
}
has() { command -v "$1"; }
has_file() { [ -e "$1" ]; }
has_lib() { ldconfig -p | grep -q "$1"; }

# Debian's python3.11 comes without ensurepip: `python3.11 -m venv` needs python3.11-venv
need python3.11-venv "the virtual environment (.venv)" "$PY" -c 'import ensurepip'
need libosmesa6 "offscreen pictures (MuJoCo without a GPU)" has_lib libOSMesa
need libgomp1 "Pinocchio's OpenMP (kinematics)" has_lib libgomp.so.1
need libgl1 "MuJoCo's GL front end" has_lib libGL.so.1

if [ "$group" = test ]; then
  # the container test: podman with runc, its network stack (netavark sets up the bridge and
  # the published port with iptables, which Debian's podman only suggests), and debootstrap
  # for the offline base image
  need podman "the container test" has podman
  need runc "the container test (podman's runtime, docker/containers.conf)" has runc
  need netavark "the container test (podman's networks)" has_file /usr/lib/podman/netavark
  need aardvark-dns "the container test (names between containers)" has_file /usr/lib/podman/aardvark-dns
  need iptables "the container test (netavark's bridge and port forwarding)" has iptables
  need fuse-overlayfs "the container test (image layers)" has fuse-overlayfs
  need uidmap "the container test (podman's user namespaces)" has newuidmap
  need debootstrap "the container image's offline base" has debootstrap
  need chromium "the live view's browser test" has chromium
  need iproute2 "the multi-host tests (network namespaces)" has ip
  need openssl "the TLS tests (certificates made per test)" has openssl
fi

[ ${#missing[@]} -eq 0 ] && exit 0

if [ "$(id -u)" != 0 ] || ! command -v apt-get >/dev/null; then
  for i in "${!missing[@]}"; do
    echo "warning: ${missing[$i]} is missing, for ${why[$i]}; it will be skipped (apt-get install ${missing[$i]})" >&2
  done
  exit 0
fi

for i in "${!missing[@]}"; do echo "system-deps: installing ${missing[$i]} (${why[$i]})"; done
t=$(date +%s)
export DEBIAN_FRONTEND=noninteractive
install() { apt-get install -y -qq --no-install-recommends "${missing[@]}" >/tmp/zenoqi-apt.log 2>&1; }
# the package lists of a fresh machine are empty or old: update once if the first try fails
if ! install && ! { apt-get update -qq >>/tmp/zenoqi-apt.log 2>&1 && install; }; then
  echo "system-deps: apt-get could not install ${missing[*]}:" >&2
  tail -n 20 /tmp/zenoqi-apt.log >&2
  exit 1
fi
echo "system-deps: ${#missing[@]} Debian packages installed in $(( $(date +%s) - t )) s"
