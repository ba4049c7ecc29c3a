#!/usr/bin/env bash
# Runs the README's two commands and `CI=true bash .ci/run` on a fresh
# Debian 12 root file system, as CI's fresh machine would: a debootstrap
# minbase bookworm in a temporary folder, the committed tree copied in with
# `git archive` (nothing uncommitted, no build folder), chroot with /proc,
# /sys and /dev bound in. This catches an install step that the development
# machines hide because their image already has the package.
#
#   sudo tools/fresh-debian-check.sh [REV]      # REV defaults to HEAD
#
# Needs root (debootstrap, mount, chroot) and the network to Debian's
# archive; the mirror is the one this machine's apt uses (or
# VPPSIM_DEBIAN_MIRROR). Takes 30 to 60 minutes on 2 cores: too slow for
# every CI run, so run it before you stop whenever a change touches the
# dependencies or CI. The README commands are read from README.md itself (its
# first two ```sh blocks), so that what is checked is what the README says.
# Exit status: 0 when all three pass, 1 when one fails, 2 on a setup error.
# The root file system is removed on exit, also on failure or Ctrl-C.
set -euo pipefail

rev=${1:-HEAD}
root=$(cd "$(dirname "$0")/.." && pwd)

fail_setup() { echo "fresh-debian-check: $*" >&2; exit 2; }
[ "$(id -u)" -eq 0 ] || fail_setup "must run as root (debootstrap, mount and chroot need it)"
git -C "$root" rev-parse --verify -q "$rev^{commit}" >/dev/null || fail_setup "no commit $rev"

# The Debian mirror this machine's apt is set up with (deb822 or one-line
# sources), so that the check reaches the archive the same way apt does.
debian_mirror() {
  [ -n "${VPPSIM_DEBIAN_MIRROR:-}" ] && { echo "$VPPSIM_DEBIAN_MIRROR"; return; }
  local f
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] || continue
    awk '/^URIs:/ { for (i = 2; i <= NF; i++) if ($i !~ /security/) { print $i; exit } }' "$f"
  done | head -n 1 | grep . && return
  awk '$1 == "deb" && $0 !~ /security/ { for (i = 2; i <= NF; i++) if ($i ~ /:\/\//) { print $i; exit } }' \
    /etc/apt/sources.list 2>/dev/null | head -n 1 | grep . && return
  return 1
}
mirror=$(debian_mirror) || fail_setup "no Debian mirror in /etc/apt (set VPPSIM_DEBIAN_MIRROR)"

if ! command -v debootstrap >/dev/null; then
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq debootstrap >/dev/null \
    || fail_setup "cannot install debootstrap"
fi

work=$(mktemp -d "${TMPDIR:-/var/tmp}/vppsim-fresh.XXXXXX")
rootfs=$work/rootfs
mounted=()
cleanup() {
  local i
  for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do
    umount -R "${mounted[i]}" 2>/dev/null || umount -R -l "${mounted[i]}" 2>/dev/null || true
  done
  # Never remove through a mount that is still there: --one-file-system
  # stops at any, and a leftover mount keeps the folder for inspection.
  if grep -q " $rootfs/" /proc/mounts; then
    echo "fresh-debian-check: mounts remain under $rootfs; left in place" >&2
  else
    rm -rf --one-file-system "$work"
  fi
}
trap cleanup EXIT
trap 'exit 130' INT TERM

seconds_since() { echo $(($(date +%s) - $1)); }
started=$(date +%s)
echo "fresh-debian-check: debootstrap minbase bookworm into $rootfs"
debootstrap --variant=minbase bookworm "$rootfs" "$mirror" >"$work/debootstrap.log" 2>&1 || {
  tail -n 20 "$work/debootstrap.log" >&2
  fail_setup "debootstrap failed"
}
bootstrap_s=$(seconds_since "$started")
# Debian 12's own sources (main, updates, security), as a fresh install has them.
if [ -f /etc/apt/sources.list.d/debian.sources ]; then
  cp /etc/apt/sources.list.d/debian.sources "$rootfs/etc/apt/sources.list.d/"
fi
cp /etc/resolv.conf "$rootfs/etc/resolv.conf" 2>/dev/null || true

mkdir -p "$rootfs/root/vppsim"
git -C "$root" archive "$rev" | tar -x -C "$rootfs/root/vppsim"
for fs in proc sys dev; do
  mount --rbind "/$fs" "$rootfs/$fs"
  mount --make-rslave "$rootfs/$fs"
  mounted+=("$rootfs/$fs")
done

# The README's first two ```sh blocks: the main job and the test command.
readme_block() {
  awk -v want="$1" '/^```sh$/ { n++; inside = (n == want); next } /^```$/ { inside = 0 } inside' \
    "$rootfs/root/vppsim/README.md"
}
main_job=$(readme_block 1)
test_command=$(readme_block 2)
[ -n "$main_job" ] && [ -n "$test_command" ] || fail_setup "README.md has no two \`\`\`sh blocks"

status=0
run_step() {
  local name=$1 command=$2 t0
  t0=$(date +%s)
  echo "fresh-debian-check: $name: $command"
  if chroot "$rootfs" /usr/bin/env -i HOME=/root PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
    LANG=C.UTF-8 CI=true bash -c "cd /root/vppsim && $command" >"$work/$name.log" 2>&1; then
    echo "fresh-debian-check: $name passed in $(seconds_since "$t0") s"
  else
    tail -n 40 "$work/$name.log"
    echo "fresh-debian-check: $name FAILED after $(seconds_since "$t0") s" >&2
    cp "$work/$name.log" "${TMPDIR:-/var/tmp}/vppsim-fresh-$name.log" && \
      echo "fresh-debian-check: whole log in ${TMPDIR:-/var/tmp}/vppsim-fresh-$name.log" >&2
    status=1
  fi
}
run_step readme-main-job "$main_job"
run_step readme-tests "$test_command"
run_step ci "bash .ci/run"
echo "fresh-debian-check: debootstrap $bootstrap_s s, all $(seconds_since "$started") s, commit $(git -C "$root" rev-parse --short "$rev")"
[ "$status" -eq 0 ] && echo "fresh-debian-check: all three passed on fresh Debian 12"
exit "$status"
