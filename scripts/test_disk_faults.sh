#!/usr/bin/env bash
# A full disk and a read-only disk under a training run (docs/reliability.md, "Disk faults").
#
#   sudo scripts/test_disk_faults.sh      (needs root: it mounts small tmpfs file systems in a
#                                           private mount namespace, `unshare -m`)
#
# 1. full: a train-skill run (walker-forward, TRPO, 2 workers, a checkpoint every iteration) in
#    a 160 kB tmpfs fills it within a few iterations. Expected: the command stops with an error
#    naming the file, latest.sbck is the last complete checkpoint, and the run, copied to a disk
#    with room, resumes to the same bits as an uninterrupted run.
# 2. read-only: the same run with one checkpoint, then its file system remounted read-only and
#    --resume. Expected: an error naming the file, nothing changed.
# 3. video: `--video-every 1` with run/videos on an 8 kB tmpfs, the checkpoints beside it.
#    Expected: each video that does not fit is reported (also under --quiet), no partial
#    video is left, training goes on and the checkpoints are intact.
# Prints what happened in each case and PASS/FAIL; exits non-zero on any FAIL.
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
SB=${SB:-$root/build/skillbridge}
[[ $(id -u) -eq 0 ]] || { echo "test_disk_faults.sh: needs root (tmpfs mounts)" >&2; exit 1; }
[[ -x $SB ]] || { echo "test_disk_faults.sh: no skillbridge binary at $SB (set SB=...)" >&2; exit 1; }
if [[ -z ${SB_IN_NAMESPACE:-} ]]; then
  SB_IN_NAMESPACE=1 SB=$SB exec unshare -m --propagation private bash "$0" "$@"
fi
cd "$root" || exit 1
work=$(mktemp -d /tmp/sb-disk.XXXXXX)
unmount_all() { findmnt -rn -o TARGET | grep "^$work/" | sort -r | xargs -r umount; }
trap 'unmount_all; rm -rf "$work"' EXIT
run_args=(train-skill --task walker-forward --algo trpo --workers 2 --seed 1
  --set steps_per_worker=1000 --checkpoint-every 1 --quiet)
status=0
verdict() { if [[ $1 -eq 0 ]]; then echo "$2: PASS"; else echo "$2: FAIL"; status=1; fi; }
valid() { /usr/bin/python3 "$root/scripts/checkpoint_diff.py" "$1" "$1" >/dev/null; }

"$SB" "${run_args[@]}" --steps 20000 --run "$work/ref" >/dev/null 2>&1

echo "== 1. a full disk during checkpoint writes =="
mkdir -p "$work/mnt1" && mount -t tmpfs -o size=160k tmpfs "$work/mnt1"
"$SB" "${run_args[@]}" --steps 20000 --run "$work/mnt1/run" >/dev/null 2>"$work/full.err"
rc=$?
echo "exit $rc: $(tail -n 1 "$work/full.err")"
ok=0
[[ $rc -ne 0 ]] && grep -q "mnt1/run/" "$work/full.err" || ok=1
valid "$work/mnt1/run/latest.sbck" && echo "latest.sbck: a complete checkpoint" || ok=1
cp -r "$work/mnt1/run" "$work/full-resumed"
rm -f "$work"/full-resumed/*.tmp.*
"$SB" "${run_args[@]}" --steps 20000 --run "$work/full-resumed" --resume >/dev/null 2>&1 || ok=1
echo -n "resumed on a disk with room, against the uninterrupted run: "
/usr/bin/python3 "$root/scripts/checkpoint_diff.py" "$work/ref/latest.sbck" "$work/full-resumed/latest.sbck" || ok=1
verdict $ok "full disk"

echo "== 2. a read-only disk at resume =="
mkdir -p "$work/mnt2" && mount -t tmpfs -o size=4m tmpfs "$work/mnt2"
"$SB" "${run_args[@]}" --steps 2000 --run "$work/mnt2/run" >/dev/null 2>&1
before=$(cd "$work/mnt2/run" && sha256sum ./* | sha256sum)
mount -o remount,ro "$work/mnt2"
"$SB" "${run_args[@]}" --steps 20000 --run "$work/mnt2/run" --resume >/dev/null 2>"$work/ro.err"
rc=$?
echo "exit $rc: $(tail -n 1 "$work/ro.err")"
after=$(cd "$work/mnt2/run" && sha256sum ./* | sha256sum)
ok=0
[[ $rc -ne 0 ]] && grep -q "mnt2/run" "$work/ro.err" || ok=1
[[ $before == "$after" ]] && echo "the run directory is unchanged" || { echo "the run directory changed"; ok=1; }
verdict $ok "read-only disk"

echo "== 3. a full disk during a training video =="
mkdir -p "$work/mnt3/run/videos" && mount -t tmpfs -o size=8k tmpfs "$work/mnt3/run/videos"
"$SB" "${run_args[@]}" --steps 6000 --run "$work/mnt3/run" --video-every 1 >/dev/null 2>"$work/video.err"
rc=$?
echo "exit $rc; $(grep -c "video: iteration .* failed" "$work/video.err") videos reported as failed, e.g.:"
grep -m 1 "failed" "$work/video.err"
ok=0
[[ $rc -eq 0 ]] || { echo "training did not go on"; ok=1; }
grep -q "video: iteration .* failed" "$work/video.err" || { echo "no message about the videos"; ok=1; }
left=$(find "$work/mnt3/run/videos" -type f | wc -l)
echo "files left in videos/: $left"
[[ $left -eq 0 ]] || ok=1
valid "$work/mnt3/run/latest.sbck" && echo "latest.sbck: a complete checkpoint" || ok=1
verdict $ok "video on a full disk"
exit $status
