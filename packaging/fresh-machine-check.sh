#!/usr/bin/env bash
# Proves the README's two commands on a fresh Debian 12 machine: a minimal root made with mmdebstrap (minbase plus
# ca-certificates, git and sudo, nothing else), a git clone of the commit under test inside it, then each command of
# the README's first code block exactly as written there, in a bare login environment (no variable of this shell
# reaches it). Checks what they must produce (the stitched map, the test summary) and prints each one's duration.
#
# Usage: packaging/fresh-machine-check.sh [--then 'COMMAND'] [--keep-root]
#   --then 'COMMAND'   run COMMAND in the clone inside the root after the README's commands (CI: the .deb check)
#   --keep-root        leave the root in place for a look afterwards (its path is printed)
#   --only-then        skip the README's commands and run only --then's (a quick rerun of CI's later stages in a
#                      fresh root while working on them; CI itself always runs everything)
# Environment:
#   SPECTRAMAP_CI_CACHE   the root tarball, the downloaded .debs and the root's compiler cache (ccache, which the
#                         README's build uses) (default /var/cache/spectramap-ci): later runs on the same machine
#                         skip those downloads and unchanged compiles; every run still installs every package
#                         into a new root and configures and links from nothing. Delete it to start from nothing.
#   SPECTRAMAP_SHARED_DIR the shared test data placed beside the clone as ../shared, as for a developer
#                         (default: the shared/ folder beside this repository, where there is one)
# Needs root (chroot and mounts); installs mmdebstrap on the host if it is missing.
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
then_command=""
keep_root=0
only_then=0
while [ $# -gt 0 ]; do
  case "$1" in
    --then) then_command="$2"; shift 2 ;;
    --keep-root) keep_root=1; shift ;;
    --only-then) only_then=1; shift ;;
    *) echo "fresh-machine-check: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
if [ "$(id -u)" -ne 0 ]; then
  exec sudo -- "$0" ${then_command:+--then "$then_command"} $([ $keep_root -eq 1 ] && echo --keep-root) \
    $([ $only_then -eq 1 ] && echo --only-then)
fi

cache="${SPECTRAMAP_CI_CACHE:-/var/cache/spectramap-ci}"
tarball="$cache/bookworm-minbase.tar"
shared="${SPECTRAMAP_SHARED_DIR:-$repo/../shared}"
say() { echo "fresh-machine-check: $*"; }
fail() { echo "fresh-machine-check: FAILED: $*" >&2; exit 1; }
check_start=$SECONDS

# The two commands, read from the README so that what is tested is what a user reads.
mapfile -t readme_commands < <(awk '/^```sh$/ {inside = 1; next} inside && /^```/ {exit} inside' "$repo/README.md" |
  sed -e 's/[[:space:]]*#.*$//' -e '/^[[:space:]]*$/d')
[ ${#readme_commands[@]} -eq 2 ] ||
  fail "README.md's first sh block must hold exactly two commands, it holds ${#readme_commands[@]}"

command -v mmdebstrap > /dev/null || "$repo/packaging/install-deps.sh" --fresh-machine-check
mkdir -p "$cache/apt-archives/partial" "$cache/ccache"
[ -f "$cache/ccache/ccache.conf" ] || echo "max_size = 8G" > "$cache/ccache/ccache.conf"
# A regular, non-empty tar only: an earlier run's tool may have left a directory under that name.
if [ ! -f "$tarball" ] || [ ! -s "$tarball" ]; then
  say "making the minimal Debian 12 root (mmdebstrap, cached in $tarball)"
  rm -rf --one-file-system "$tarball" "$tarball.tmp"
  # --format: mmdebstrap guesses it from the name's extension, and '.tmp' made it write a directory.
  mmdebstrap --quiet --format=tar --variant=minbase --include=ca-certificates,git,sudo bookworm "$tarball.tmp" \
    "deb http://deb.debian.org/debian bookworm main" \
    "deb http://deb.debian.org/debian bookworm-updates main" \
    "deb http://deb.debian.org/debian-security bookworm-security main"
  mv "$tarball.tmp" "$tarball"
fi

rootfs="$(mktemp -d /var/tmp/spectramap-fresh-root.XXXXXX)"
mounted=()
cleanup() {
  local status=$?
  # Anything still running inside the root (an Xvfb, a stuck test) would keep its mounts busy.
  for proc in /proc/[0-9]*; do
    if [ "$(readlink "$proc/root" 2>/dev/null)" = "$rootfs" ]; then kill -9 "${proc#/proc/}" 2>/dev/null || true; fi
  done
  for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do
    umount -R "${mounted[i]}" 2>/dev/null || umount -lR "${mounted[i]}" 2>/dev/null || true
  done
  if [ $keep_root -eq 1 ]; then
    say "root kept in $rootfs"
  elif ! findmnt -R "$rootfs" > /dev/null 2>&1; then
    rm -rf --one-file-system "$rootfs"
  else
    echo "fresh-machine-check: $rootfs still has mounts, left in place" >&2
  fi
  exit $status
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM
trap 'exit 129' HUP

tar -xf "$tarball" -C "$rootfs"
bind() { # bind SOURCE TARGET [ro]
  mkdir -p "$2"
  mount --rbind "$1" "$2"
  mounted+=("$2")
  mount --make-rslave "$2"
  if [ "${3:-}" = ro ]; then mount -o remount,bind,ro "$2"; fi
}
mount -t proc proc "$rootfs/proc" && mounted+=("$rootfs/proc")
bind /sys "$rootfs/sys"
bind /dev "$rootfs/dev"
bind "$cache/apt-archives" "$rootfs/var/cache/apt/archives"
bind "$cache/ccache" "$rootfs/root/.cache/ccache"
cp -L /etc/resolv.conf "$rootfs/etc/resolv.conf"
if [ -d "$shared" ]; then bind "$shared" "$rootfs/root/shared" ro; fi

# The clone: from a bundle of the commit under test (HEAD of this repository), as `git clone` makes it.
commit="$(git -C "$repo" rev-parse HEAD)"
branch="$(git -C "$repo" symbolic-ref -q HEAD || true)"  # the clone checks out the same branch (CI: main)
git -C "$repo" bundle create "$rootfs/tmp/spectramap.bundle" HEAD ${branch:+"$branch"} 2> /dev/null
in_root() { # a bare login shell in the root, in the clone
  chroot "$rootfs" /usr/bin/env -i HOME=/root USER=root LOGNAME=root SHELL=/bin/bash \
    PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin /bin/bash -c "cd /root/spectramap && $1"
}
chroot "$rootfs" /usr/bin/env -i HOME=/root PATH=/usr/sbin:/usr/bin:/sbin:/bin \
  git -c advice.detachedHead=false clone --quiet /tmp/spectramap.bundle /root/spectramap
say "root $rootfs, clone of $commit"

# The logs stay outside the root, which goes at the end: a failure's log is still there to read.
logs="$(mktemp -d /var/tmp/spectramap-fresh-logs.XXXXXX)"
say "logs in $logs"
durations=()
run_step() { # run_step NAME COMMAND
  local started=$SECONDS status=0
  say "running \`$2\`"
  in_root "$2" 2>&1 | tee "$logs/$1.log" || status=$?
  durations+=("$(printf '%5d s  %s' $((SECONDS - started)) "$2")")
  [ $status -eq 0 ] || fail "\`$2\` exited $status (log: $logs/$1.log)"
}

if [ $only_then -eq 0 ]; then
run_step main "${readme_commands[0]}"
map="$rootfs/root/spectramap/build/demo-output/map.gpkg"
[ -s "$map" ] || fail "the first command wrote no stitched map ($map)"
feature_count="$(in_root "ogrinfo -ro -so build/demo-output/map.gpkg features" | sed -n 's/^Feature Count: //p')"
[ "${feature_count:-0}" -gt 0 ] || fail "the stitched map holds no features"
agreement="$(grep -m1 '^accuracy ' "$logs/main.log" || true)"
say "stitched map: build/demo-output/map.gpkg, $feature_count features; ${agreement:-no agreement line}"

run_step tests "${readme_commands[1]}"
summary="$(grep -E '^[0-9]+% tests passed, [0-9]+ tests failed out of [0-9]+' "$logs/tests.log" | tail -1)"
[ -n "$summary" ] || fail "the second command printed no test summary"
tests_failed="$(sed -E 's/.* ([0-9]+) tests failed.*/\1/' <<< "$summary")"
tests_total="$(sed -E 's/.* out of ([0-9]+).*/\1/' <<< "$summary")"
[ "$tests_failed" -eq 0 ] && [ "$tests_total" -gt 0 ] || fail "test summary: $summary"
fi

if [ -n "$then_command" ]; then run_step then "$then_command"; fi

say "passed on a fresh Debian 12 root in $((SECONDS - check_start)) s; durations:"
printf '  %s\n' "${durations[@]}"
if [ $only_then -eq 0 ]; then
  say "tests: $summary"
  # The plain closing line CI reads: the README test command's count.
  echo "tests: $((tests_total - tests_failed)) passed, $tests_failed failed"
fi
