#!/usr/bin/python3
"""Training over MPI ranks (docs/distributed.md), end to end with mpirun -np 2 --oversubscribe.

    tests/dist/mpi_train_test.py SCENARIO
        (identity | resume | killed-rank | bad-input | hrl-identity | hrl-resume | hrl-killed-rank)

SKILLBRIDGE_BIN names the binary, SKILLBRIDGE_MPI is ON or OFF (how it was built); with OFF,
or without mpirun on PATH, every scenario prints SKIP and exits 77 (ctest's SKIP_RETURN_CODE).
Runs are walker-forward, 2 workers of 200 steps, a checkpoint every iteration; a 2-rank run has
--workers 1 per rank and must equal the 1-process --workers 2 run bit for bit. The hrl-*
scenarios train transition policies on walker-patrol (a small budget): tp-task over 2 ranks must
equal 1 process x 2 workers; tp-dense, whose replay buffers stay per rank, must resume bit for
bit on 2 ranks and be refused on another rank count.
"""
import csv
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SB = os.path.abspath(os.environ.get("SKILLBRIDGE_BIN", os.path.join(ROOT, "build", "skillbridge")))
DIFF = os.path.join(ROOT, "scripts", "checkpoint_diff.py")
# a bound on a hang (the killed-rank scenario), not a speed requirement: ctest's TIMEOUT is the
# same guard for the whole scenario
HANG_S = 120


def mpirun(n, *rest):
    cmd = ["mpirun", "-np", str(n), "--oversubscribe"]
    if os.geteuid() == 0:
        cmd.append("--allow-run-as-root")
    return cmd + list(rest)


def train(algo="trpo", iters=3, extra=()):
    return ["train-skill", "--task", "walker-forward", "--algo", algo, "--seed", "7",
            "--set", f"steps_per_worker=200,max_iters={iters}", "--checkpoint-every", "1",
            "--quiet", *extra]


def run(cmd, ok=True, cwd=None):
    p = subprocess.run(cmd, capture_output=True, text=True, cwd=cwd or ROOT, timeout=900)
    if ok and p.returncode != 0:
        sys.exit(f"FAIL: {' '.join(cmd)} exited {p.returncode}:\n{p.stderr[-3000:]}")
    return p


def single(run_dir, workers=2, **kw):
    extra = list(kw.pop("extra", ()))
    return run([SB] + train(extra=["--workers", str(workers), "--run", run_dir] + extra, **kw))


def ranks(n, run_dir, workers=1, ok=True, **kw):
    extra = list(kw.pop("extra", ()))
    return run(mpirun(n, SB, *train(extra=["--workers", str(workers), "--run", run_dir] + extra,
                                    **kw)), ok=ok)


def hrl(method, iters=3, extra=()):
    return ["train", "--task", "walker-patrol", "--method", method, "--seed", "5",
            "--set", f"steps_per_worker=300,max_iters={iters},proximity.steps=30,ppo.max_steps=50",
            "--checkpoint-every", "1", "--quiet", *extra]


def hrl_single(method, run_dir, workers=2, ok=True, **kw):
    extra = list(kw.pop("extra", ()))
    return run([SB] + hrl(method, extra=["--workers", str(workers), "--run", run_dir] + extra,
                          **kw), ok=ok)


def hrl_ranks(n, method, run_dir, workers=1, ok=True, **kw):
    extra = list(kw.pop("extra", ()))
    return run(mpirun(n, SB, *hrl(method, extra=["--workers", str(workers), "--run", run_dir] +
                                  extra, **kw)), ok=ok)


def strip_wall(path):
    rows = list(csv.reader(open(path)))
    keep = [i for i, c in enumerate(rows[0]) if c not in ("wall_s", "steps_per_s")]
    return [[r[i] for i in keep] for r in rows]


def same_run(a, b, what):
    p = subprocess.run(["/usr/bin/python3", DIFF, f"{a}/latest.sbck", f"{b}/latest.sbck"],
                       capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"FAIL: {what}: checkpoints differ:\n{p.stdout}{p.stderr}")
    if strip_wall(f"{a}/progress.csv") != strip_wall(f"{b}/progress.csv"):
        sys.exit(f"FAIL: {what}: progress.csv differs (columns but wall_s, steps_per_s)")
    if open(f"{a}/config.toml").read() != open(f"{b}/config.toml").read():
        sys.exit(f"FAIL: {what}: config.toml differs")
    rows = len(strip_wall(f"{a}/progress.csv")) - 1
    print(f"ok: {what}: checkpoint, config.toml and progress.csv ({rows} rows) identical")


def expect_error(p, *needles, what):
    out = p.stdout + p.stderr
    if p.returncode == 0 or any(n not in out for n in needles):
        sys.exit(f"FAIL: {what}: expected a failure mentioning {needles}, got exit "
                 f"{p.returncode}:\n{out[-3000:]}")
    print(f"ok: {what}: refused ({next(l for l in out.splitlines() if needles[0] in l)})")


def identity(work):
    for algo in ("trpo", "ppo"):
        single(f"{work}/{algo}-threads", algo=algo)
        ranks(2, f"{work}/{algo}-ranks", algo=algo)
        same_run(f"{work}/{algo}-threads", f"{work}/{algo}-ranks",
                 f"{algo}: 2 ranks x 1 worker vs 1 process x 2 workers")


def resume(work):
    ref, r = f"{work}/ref", f"{work}/ranks"
    single(ref, iters=4)
    ranks(2, r, iters=4, extra=["--max-iterations", "2"])
    ranks(2, r, iters=4, extra=["--resume"])
    same_run(ref, r, "a 2-rank run stopped after 2 of 4 iterations and resumed on 2 ranks")
    # the checkpoint is the single-process one: any split of its 2 workers resumes it
    s = f"{work}/split"
    ranks(2, s, iters=4, extra=["--max-iterations", "2"])
    single(s, iters=4, extra=["--resume"])
    same_run(ref, s, "a 2-rank run resumed by 1 process with --workers 2")
    expect_error(ranks(2, s, workers=2, iters=4, ok=False, extra=["--resume"]),
                 "the run has 2 workers", "resume it with --workers 1 on 2 ranks",
                 what="2 ranks x --workers 2 on a 2-worker run")
    expect_error(ranks(3, s, workers=1, iters=4, ok=False, extra=["--resume"]),
                 "cannot be split over 3 ranks", what="3 ranks on a 2-worker run")


def rank_pids(mpirun_pid):
    """{rank: pid} of the skillbridge processes under mpirun (their OMPI_COMM_WORLD_RANK)."""
    out = {}
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            env = open(f"/proc/{pid}/environ", "rb").read().split(b"\0")
            exe = os.readlink(f"/proc/{pid}/exe")
        except OSError:
            continue
        if os.path.basename(exe) != "skillbridge":
            continue
        rank = dict(e.split(b"=", 1) for e in env if b"=" in e).get(b"OMPI_COMM_WORLD_RANK")
        if rank is not None and _ancestor(int(pid), mpirun_pid):
            out[int(rank)] = int(pid)
    return out


def _ancestor(pid, ancestor):
    while pid > 1:
        if pid == ancestor:
            return True
        try:
            pid = int(open(f"/proc/{pid}/stat").read().rsplit(")", 1)[1].split()[1])
        except OSError:
            return False
    return False


def killed_rank(work):
    ref, r = f"{work}/ref", f"{work}/ranks"
    iters = 12
    single(ref, iters=iters)
    job = subprocess.Popen(mpirun(2, SB, *train(iters=iters, extra=["--workers", "1", "--run", r])),
                           cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    done = kill_after_checkpoints(job, r, 2)
    ranks(2, r, iters=iters, extra=["--resume"])
    same_run(ref, r, f"killed after {done} iterations and resumed on 2 ranks")


def kill_after_checkpoints(job, r, n):
    """Kills rank 1 of job once n iterations of run r are logged; checks that the job ends."""
    while True:
        if job.poll() is not None:
            sys.exit(f"FAIL: the 2-rank run ended before the kill:\n{job.stderr.read()[-2000:]}")
        if (os.path.exists(f"{r}/progress.csv") and
                len(open(f"{r}/progress.csv").readlines()) >= n + 1):
            break
        time.sleep(0.05)
    pids = rank_pids(job.pid)
    if 1 not in pids:
        job.kill()
        sys.exit(f"FAIL: no rank 1 process found under mpirun (found {pids})")
    os.kill(pids[1], signal.SIGKILL)
    t0 = time.monotonic()
    try:
        _, err = job.communicate(timeout=HANG_S)
    except subprocess.TimeoutExpired:
        job.kill()
        sys.exit(f"FAIL: the job still runs {HANG_S} s after rank 1 was killed (a hang)")
    took = time.monotonic() - t0
    if job.returncode == 0:
        sys.exit("FAIL: the job exited 0 after a rank was killed")
    if "signal 9" not in err and "Killed" not in err:
        sys.exit(f"FAIL: mpirun's message does not name the killed rank:\n{err[-2000:]}")
    line = next((l.strip() for l in err.splitlines() if "signal 9" in l or "Killed" in l), "")
    print(f"ok: killing rank 1 ended the job (exit {job.returncode}) after {took:.1f} s: {line}")
    # a killed rank's survivors may take a moment to exit after mpirun (freeing large buffers on
    # a loaded host); HANG_S bounds the wait, as for the job
    while _alive(pids.values()) and time.monotonic() - t0 < HANG_S:
        time.sleep(0.1)
    if _alive(pids.values()):
        sys.exit(f"FAIL: rank processes still alive {HANG_S} s after the kill: {pids}")
    print(f"ok: no rank process left {time.monotonic() - t0:.1f} s after the kill")
    return len(open(f"{r}/progress.csv").readlines()) - 1


def _alive(pids):
    out = []
    for p in pids:
        try:
            state = open(f"/proc/{p}/stat").read().rsplit(")", 1)[1].split()[0]
            if state != "Z":
                out.append(p)
        except OSError:
            pass
    return out


def bad_input(work):
    # ranks that disagree on the configuration (MPMD: one rank with another seed)
    base = train(extra=["--workers", "1", "--run", f"{work}/mixed"])
    other = [("8" if a == "7" else a) for a in base]
    cmd = mpirun(1, SB, *base) + [":", "-np", "1", SB, *other]
    expect_error(run(cmd, ok=False), "rank 1: its configuration", what="ranks on other seeds")
    if os.path.exists(f"{work}/mixed/config.toml"):
        sys.exit("FAIL: a refused run wrote config.toml")
    # a run directory that is not shared: the same relative --run in two working directories
    a, b = f"{work}/host-a", f"{work}/host-b"
    os.makedirs(a)
    os.makedirs(b)
    rel = train(extra=["--workers", "1", "--run", "run"])
    cmd = mpirun(1, "-wdir", a, SB, *rel) + [":", "-np", "1", "-wdir", b, SB, *rel]
    expect_error(run(cmd, ok=False), "every rank needs the same run directory",
                 what="a run directory not shared")
    if os.path.exists(f"{a}/run/config.toml"):
        sys.exit("FAIL: a refused run wrote config.toml")
    # the same checks for `train` (transition policies): another seed on rank 1
    base = hrl("tp-dense", extra=["--workers", "1", "--run", f"{work}/hrl-mixed"])
    other = [("6" if a == "5" else a) for a in base]
    cmd = mpirun(1, SB, *base) + [":", "-np", "1", SB, *other]
    expect_error(run(cmd, ok=False), "rank 1: its configuration", what="train: ranks on other seeds")
    if os.path.exists(f"{work}/hrl-mixed/config.toml"):
        sys.exit("FAIL: a refused train run wrote config.toml")
    # no-tp trains nothing: refused under mpirun rather than run twice
    p = run(mpirun(2, SB, "train", "--task", "walker-patrol", "--method", "no-tp", "--workers",
                   "1", "--run", f"{work}/no-tp", "--quiet"), ok=False)
    expect_error(p, "run it without mpirun", what="mpirun train --method no-tp")


def hrl_identity(work):
    hrl_single("tp-task", f"{work}/threads")
    hrl_ranks(2, "tp-task", f"{work}/ranks")
    same_run(f"{work}/threads", f"{work}/ranks",
             "train tp-task: 2 ranks x 1 worker vs 1 process x 2 workers")
    # tp-dense: two 2-rank runs are the same run (per-rank buffers: not the 2-thread run's bits)
    hrl_ranks(2, "tp-dense", f"{work}/dense-a")
    hrl_ranks(2, "tp-dense", f"{work}/dense-b")
    same_run(f"{work}/dense-a", f"{work}/dense-b", "train tp-dense: two 2-rank runs")
    for r in (0, 1):
        for a, b in ((f"{work}/dense-a", f"{work}/dense-b"),):
            fa = f"{a}/ranks/latest.rank{r}.00003.sbck"
            fb = f"{b}/ranks/latest.rank{r}.00003.sbck"
            p = subprocess.run(["/usr/bin/python3", DIFF, fa, fb], capture_output=True, text=True)
            if p.returncode != 0:
                sys.exit(f"FAIL: rank {r}'s buffers differ between two 2-rank runs:\n{p.stdout}")
    print("ok: train tp-dense: each rank's buffer file is the same in both runs")


def hrl_resume(work):
    ref, r = f"{work}/ref", f"{work}/ranks"
    hrl_ranks(2, "tp-dense", ref, iters=4)
    hrl_ranks(2, "tp-dense", r, iters=4, extra=["--max-iterations", "2"])
    hrl_ranks(2, "tp-dense", r, iters=4, extra=["--resume"])
    same_run(ref, r, "train tp-dense: a 2-rank run stopped after 2 of 4 iterations and resumed")
    s = f"{work}/split"
    hrl_ranks(2, "tp-dense", s, iters=4, extra=["--max-iterations", "2"])
    expect_error(hrl_single("tp-dense", s, workers=2, iters=4, ok=False, extra=["--resume"]),
                 "trained over 2 MPI ranks", "resume it with mpirun -np 2",
                 what="a 2-rank tp-dense run resumed by 1 process")
    expect_error(hrl_ranks(2, "tp-dense", s, workers=2, iters=4, ok=False, extra=["--resume"]),
                 "the run has 2 workers", what="2 ranks x --workers 2 on a 2-worker run")
    one = f"{work}/one"
    hrl_single("tp-dense", one, iters=4, extra=["--max-iterations", "1"])
    expect_error(hrl_ranks(2, "tp-dense", one, iters=4, ok=False, extra=["--resume"]),
                 "trained in one process", "resume it without mpirun",
                 what="a 1-process tp-dense run resumed on 2 ranks")


def hrl_killed_rank(work):
    ref, r = f"{work}/ref", f"{work}/ranks"
    iters = 8
    hrl_ranks(2, "tp-dense", ref, iters=iters)
    job = subprocess.Popen(mpirun(2, SB, *hrl("tp-dense", iters=iters,
                                              extra=["--workers", "1", "--run", r])),
                           cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    kill_after_checkpoints(job, r, 2)
    hrl_ranks(2, "tp-dense", r, iters=iters, extra=["--resume"])
    same_run(ref, r, "train tp-dense: killed and resumed on 2 ranks")


def main():
    scenario = sys.argv[1]
    if os.environ.get("SKILLBRIDGE_MPI", "OFF").upper() in ("OFF", "0", "FALSE", ""):
        print(f"SKIP: {scenario}: skillbridge was built without MPI (SKILLBRIDGE_MPI=OFF)")
        sys.exit(77)
    if shutil.which("mpirun") is None:
        print(f"SKIP: {scenario}: no mpirun on PATH (Debian openmpi-bin)")
        sys.exit(77)
    work = tempfile.mkdtemp(prefix=f"sb-mpi-{scenario}-")
    try:
        {"identity": identity, "resume": resume, "killed-rank": killed_rank,
         "bad-input": bad_input, "hrl-identity": hrl_identity, "hrl-resume": hrl_resume,
         "hrl-killed-rank": hrl_killed_rank}[scenario](work)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    print(f"PASS: {scenario}")


if __name__ == "__main__":
    main()
