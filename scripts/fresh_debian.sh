#!/usr/bin/env bash
# Runs a command in a clone of this checkout inside a freshly made minimal Debian 12 root, the machine a
# newcomer starts from: debootstrap's minbase plus git and ca-certificates, nothing else (no pip, no
# python3-dev), so any install step scripts/setup.sh forgets fails here.
#
#   scripts/fresh_debian.sh [--user] 'COMMAND'    e.g.  scripts/fresh_debian.sh './scripts/setup.sh && ./scripts/test.sh'
#
# COMMAND is one shell line (as the README writes it), run in the clone's folder.
#
# --user: run as a normal user with sudo (sudo is added to the root, as a new VM's first user has it);
# default: as root. The clone is of the committed HEAD (uncommitted changes are not in it). The root is
# made under $TRIBODYN_CHROOT_DIR (default /var/tmp) and removed afterwards unless TRIBODYN_KEEP_CHROOT=1;
# TRIBODYN_DEBIAN_BASE=DIR copies DIR (a root made by the same debootstrap call, never used) instead.
# Exits with COMMAND's status; 125 if the root cannot be made. Needs root, debootstrap and the network to
# reach Debian's mirror ($TRIBODYN_DEBIAN_MIRROR, default http://deb.debian.org/debian).
set -euo pipefail
src="$(cd "$(dirname "$0")/.." && pwd)"
as_user=0
if [ "${1:-}" = "--user" ]; then as_user=1; shift; fi
[ $# -gt 0 ] || { echo "usage: scripts/fresh_debian.sh [--user] 'COMMAND'" >&2; exit 1; }
[ "$(id -u)" -eq 0 ] || { echo "fresh_debian: needs root (debootstrap, chroot)" >&2; exit 1; }
command -v debootstrap >/dev/null || { echo "fresh_debian: needs debootstrap (apt-get install debootstrap)" >&2; exit 1; }
mirror="${TRIBODYN_DEBIAN_MIRROR:-http://deb.debian.org/debian}"
root="$(mktemp -d "${TRIBODYN_CHROOT_DIR:-/var/tmp}/tribodyn-debian.XXXXXX")"
chmod 755 "$root"   # mktemp's 0700 would keep apt's _apt and the --user account out of /
say() { echo "fresh_debian: $* ($(date +%T))"; }

cleanup() {
  for m in dev/shm dev/pts dev sys proc; do mountpoint -q "$root/$m" && umount -l "$root/$m"; done
  if [ "${TRIBODYN_KEEP_CHROOT:-0}" = 1 ]; then say "kept $root"; else rm -rf --one-file-system "$root"; fi
}
trap cleanup EXIT

if [ -n "${TRIBODYN_DEBIAN_BASE:-}" ]; then   # a pristine root made earlier by the debootstrap call below
  say "copying the minimal Debian 12 root $TRIBODYN_DEBIAN_BASE to $root"
  cp -a "$TRIBODYN_DEBIAN_BASE/." "$root" || { echo "fresh_debian: cannot copy $TRIBODYN_DEBIAN_BASE" >&2; exit 125; }
else
  say "making a minimal Debian 12 root in $root"
  if ! debootstrap --variant=minbase --include=git,ca-certificates bookworm "$root" "$mirror" >"$root.log" 2>&1; then
    tail -20 "$root.log" >&2; rm -f "$root.log"; echo "fresh_debian: debootstrap failed" >&2; exit 125
  fi
  rm -f "$root.log"
fi
# This machine's network settings, as any machine on its network has them: name resolution, and the local
# certificate authorities (e.g. a TLS-inspecting proxy's, without which no HTTPS index can be reached).
cp /etc/resolv.conf /etc/hosts "$root/etc/" 2>/dev/null || true
if compgen -G "/usr/local/share/ca-certificates/*.crt" >/dev/null; then
  cp /usr/local/share/ca-certificates/*.crt "$root/usr/local/share/ca-certificates/"
  chroot "$root" update-ca-certificates >/dev/null 2>&1 || true
fi
# A machine that cannot mount inside the root (an unprivileged container) cannot use it: 125, like no root.
mounted() { "$@" || { echo "fresh_debian: cannot '$*' in the root" >&2; exit 125; }; }
mounted mount -t proc proc "$root/proc"
mounted mount -t sysfs sys "$root/sys"
mounted mount --bind /dev "$root/dev"
mounted mount --bind /dev/pts "$root/dev/pts"
mounted mount -t tmpfs -o mode=1777 tmpfs "$root/dev/shm"   # POSIX semaphores of the process pool, for any user

in_root() { chroot "$root" /usr/bin/env -i LANG=C.UTF-8 TERM="${TERM:-dumb}" \
              PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin "$@"; }
if [ "$as_user" = 1 ]; then
  in_root bash -c 'apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq sudo >/dev/null
                   useradd -m -s /bin/bash dev && echo "dev ALL=(ALL) NOPASSWD:ALL" >/etc/sudoers.d/dev'
  home=/home/dev
else
  home=/root
fi
git clone -q --no-local "$src" "$root$home/tribodyn"
git -C "$root$home/tribodyn" checkout -q --detach "$(git -C "$src" rev-parse HEAD)"
cmd="$*"
say "running as $([ "$as_user" = 1 ] && echo 'user dev (sudo)' || echo root): $*"
status=0
if [ "$as_user" = 1 ]; then
  in_root chown -R dev:dev "$home/tribodyn"
  in_root runuser -l dev -c "cd ~/tribodyn && $cmd" || status=$?
else
  in_root HOME=/root bash -lc "cd /root/tribodyn && $cmd" || status=$?
fi
say "exit status $status"
exit "$status"
