#!/usr/bin/env bash
# Cost of training videos (`--video-every`, app/training_video.h): the same training run with and
# without the background recorder, as CPU seconds per env step (user + sys of the whole process
# tree, ffmpeg included, from getrusage(RUSAGE_CHILDREN)) and as wall-clock env steps per second
# (train-skill --json). CPU time is the figure to trust on a loaded machine; wall clock is printed
# next to it with the load average.
#
#   scripts/bench_render_video.sh            (env: SB=path/to/skillbridge, TASK=walker-forward,
#                                             ITERS=50, EVERY=50 (the --video-every default),
#                                             W=2, STEPS_PER_WORKER=10000, REPEATS=1,
#                                             HRL=0: also `train --method tp-dense` on
#                                             walker-hurdle over TASK's skill and an untrained
#                                             walker-jump, HRL_ITERS=10, HRL_EVERY=5,
#                                             HRL_STEPS_PER_WORKER=5000)
# Runs are interleaved (plain, video, plain, video, ...). Each run trains from scratch (seed 1).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
SB=${SB:-$root/build/skillbridge}
TASK=${TASK:-walker-forward}
ITERS=${ITERS:-50}
EVERY=${EVERY:-50}
W=${W:-2}
STEPS_PER_WORKER=${STEPS_PER_WORKER:-10000}
REPEATS=${REPEATS:-1}
HRL=${HRL:-0}
HRL_ITERS=${HRL_ITERS:-10}
HRL_EVERY=${HRL_EVERY:-5}
HRL_STEPS_PER_WORKER=${HRL_STEPS_PER_WORKER:-5000}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

echo "bench render video: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"

# run LABEL DIR CMD...: prints "LABEL cpu_s wall_s env_steps videos"
run() {
  local label=$1 dir=$2
  shift 2
  python3 - "$label" "$dir" "$@" <<'PY'
import json, os, resource, subprocess, sys, time
label, run_dir, cmd = sys.argv[1], sys.argv[2], sys.argv[3:]
before = resource.getrusage(resource.RUSAGE_CHILDREN)
t0 = time.monotonic()
out = subprocess.run(cmd, check=True, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
wall = time.monotonic() - t0
after = resource.getrusage(resource.RUSAGE_CHILDREN)
cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
steps = json.loads(out.stdout.strip().splitlines()[-1])["env_steps"]
vdir = os.path.join(run_dir, "videos")
videos = sorted(os.listdir(vdir)) if os.path.isdir(vdir) else []
skipped = sum(l.startswith("video: iteration") and "skipped" in l for l in out.stderr.splitlines())
print(f"{label} {cpu:.2f} {wall:.2f} {steps} {len(videos)} {skipped}")
PY
}

summarise() {
  python3 - "$1" <<'PY'
import sys, collections
rows = collections.defaultdict(list)
for line in open(sys.argv[1]):
    label, cpu, wall, steps, videos, skipped = line.split()
    rows[label].append((float(cpu), float(wall), int(steps), int(videos), int(skipped)))
base = None
for label, runs in rows.items():
    cpu = sum(r[0] for r in runs); wall = sum(r[1] for r in runs); steps = sum(r[2] for r in runs)
    us = 1e6 * cpu / steps
    line = (f"{label}: {len(runs)} run(s), {steps} env steps, {us:.1f} CPU us/env step, "
            f"{steps / wall:.0f} env steps/s wall, videos {sum(r[3] for r in runs)}, "
            f"skipped {sum(r[4] for r in runs)}")
    if base is None:
        base = (us, steps / wall)
    else:
        line += (f"; CPU per step {100 * (us / base[0] - 1):+.1f}%, "
                 f"wall throughput {100 * ((steps / wall) / base[1] - 1):+.1f}%")
    print(line)
PY
}

# interleaved NAME EVERY CMD...: REPEATS rounds of CMD --run DIR, plain and then with
# --video-every EVERY; the rows go to $tmp/NAME.txt, then their summary
interleaved() {
  local name=$1 every=$2 r mode dir extra
  shift 2
  for r in $(seq 1 "$REPEATS"); do
    for mode in plain video; do
      dir=$tmp/$name-$mode-$r
      extra=()
      [ "$mode" = video ] && extra=(--video-every "$every")
      run "$mode" "$dir" "$@" --run "$dir" "${extra[@]}" | tee -a "$tmp/$name.txt"
    done
  done
  summarise "$tmp/$name.txt"
}

echo "train-skill --task $TASK, W = $W x $STEPS_PER_WORKER steps, $ITERS iterations; video every $EVERY"
interleaved skill "$EVERY" "$SB" train-skill --task "$TASK" --workers "$W" --seed 1 \
  --set "steps_per_worker=$STEPS_PER_WORKER,max_iters=$ITERS" --json
echo "load after skill runs: $(cut -d' ' -f1-3 /proc/loadavg)"

if [ "$HRL" = 1 ]; then
  skills=$tmp/skills
  mkdir -p "$skills"
  cp -r "$root/robots/walker2d/skills/$TASK" "$skills/"
  "$SB" train-skill --task walker-jump --run "$skills/walker-jump" --workers 1 \
    --set steps_per_worker=200,max_iters=1 --quiet
  echo "train --task walker-hurdle --method tp-dense, W = $W x $HRL_STEPS_PER_WORKER steps, $HRL_ITERS iterations; video every $HRL_EVERY"
  interleaved hrl "$HRL_EVERY" "$SB" train --task walker-hurdle --method tp-dense --skills "$skills" \
    --workers "$W" --seed 1 --set "steps_per_worker=$HRL_STEPS_PER_WORKER,max_iters=$HRL_ITERS" --json
fi
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
