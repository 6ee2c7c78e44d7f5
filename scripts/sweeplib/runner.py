"""Runs the cells of a sweep (or of one shard) in parallel, resuming what an interruption left.

A cell is `skillbridge train` (with --resume when its run has a checkpoint) and then
`skillbridge eval --json` into eval.json. Finished cells (eval.json) are skipped; failed ones are
tried again. SIGINT/SIGTERM stop the sweep: the training processes get SIGTERM, finish their
iteration, write a checkpoint and exit, and the next `scripts/sweep FILE` continues them.
"""
import json
import os
import shutil
import signal
import subprocess
import threading
import time
from concurrent.futures import ThreadPoolExecutor, wait, FIRST_COMPLETED

from . import ROOT, SweepError, shown_path
from . import cells as C
from . import status as S
from .machine import cpu_model
from . import ranks as R
from . import extend as E
from . import skills as K
from .spec import shard as shard_cells
from .tasks import HRL_METHODS, load_tasks, missing_primitives, skills_dir


def machine():
    return {"cpus": os.cpu_count(), "cpu_model": cpu_model("unknown")}


def default_jobs(sweep):
    return sweep.jobs or max(1, (os.cpu_count() or 1) // sweep.workers)


def record_sweep(sweep):
    """Writes OUT/sweep.json, merging the grid with one already there (a grid may grow: more
    tasks, methods or seeds); settings that change results must be the same."""
    os.makedirs(sweep.out, exist_ok=True)
    path = os.path.join(sweep.out, "sweep.json")
    new = sweep.record()
    new["jobs"] = default_jobs(sweep)
    old = C.read_json(path)
    if old:
        for key, value in sweep.settings().items():
            if key == "steps":
                for t, n in value.items():
                    if t in old.get("steps", {}) and old["steps"][t] != n:
                        raise SweepError(
                            f"{shown_path(path)}: field 'steps.{t}': value {old['steps'][t]}: "
                            f"the sweep file {shown_path(sweep.path)} says {n}; cells of one "
                            f"directory share their budget (use another out)")
                value = {**old.get("steps", {}), **value}
            elif old.get(key) != value:
                raise SweepError(f"{shown_path(path)}: field '{key}': value {old.get(key)!r}: "
                                 f"the sweep file {shown_path(sweep.path)} says {value!r} "
                                 f"(use another out, or the same settings)")
            new[key] = value
        for key in ("skills", "set"):  # recorded only when set: a file without it differs too
            if key in old and key not in sweep.settings():
                raise SweepError(f"{shown_path(path)}: field '{key}': value {old[key]!r}: the "
                                 f"sweep file {shown_path(sweep.path)} has none (use another "
                                 f"out, or the same settings)")
        for key in ("files", "tasks", "methods", "seeds"):
            new[key] = old.get(key, []) + [v for v in new[key] if v not in old.get(key, [])]
    C.write_json(path, new)


class Runner:
    def __init__(self, sweep, sb, shard=(1, 1), jobs=None, status_every=60.0, out=print,
                 ranks=None, poll=5.0):
        self.sweep, self.sb, self.shard = sweep, sb, shard
        self.ranks = ranks  # ranks.RankInfo under `--ranks`: the cells are shared, not sharded
        self.poll = poll  # seconds between looks for free cells while other ranks run theirs
        self.jobs = jobs or default_jobs(sweep)
        self.status_every = status_every
        self.out = out
        self.stop = threading.Event()
        self.procs = {}
        self.locks = {}
        self.lock = threading.RLock()  # the signal handler logs from the main thread
        self.specs = load_tasks(sb)

    def log(self, text):
        who = f" rank {self.ranks.rank}/{self.ranks.size}:" if self.ranks else ""
        with self.lock:
            self.out(f"[{time.strftime('%H:%M:%S')}]{who} {text}")

    # --- one cell ---------------------------------------------------------------------------

    def _call(self, cell, argv, d, stdout_path=None):
        """Runs argv with stderr appended to train.log; returns (exit code, stdout, new log)."""
        log_path = os.path.join(d, "train.log")
        with open(log_path, "ab") as logf:
            start = logf.tell()
            logf.write(("$ " + " ".join(argv) + "\n").encode())
            logf.flush()
            # the child inherits the cell's lock, so a train that outlives a killed sweep
            # still marks the cell as running; it runs from the repository root, so that the
            # paths it writes (eval.json's checkpoint) are relative to it for cells inside it
            p = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=logf, cwd=ROOT,
                                 start_new_session=True, pass_fds=(self.locks[cell],))
            with self.lock:
                self.procs[cell] = p
            if self.stop.is_set():
                p.send_signal(signal.SIGTERM)
            stdout, _ = p.communicate()
            with self.lock:
                self.procs.pop(cell, None)
        with open(log_path, "rb") as f:
            f.seek(start)
            new_log = f.read().decode(errors="replace")
        return p.returncode, stdout.decode(errors="replace"), new_log

    def _fail(self, cell, d, reason):
        failed = {"reason": reason, "time": time.time()}
        if self.ranks:  # no rank of this job tries the cell again
            failed["job"] = self.ranks.job
        C.write_json(os.path.join(d, "failed.json"), failed)
        self.log(f"FAILED {cell.name}: {reason}")
        return "failed"

    def run_cell(self, cell):
        if self.stop.is_set():
            return "not started"
        d = C.cell_dir(self.sweep.out, cell)
        lock = C.Lock(d)
        if not lock.held:
            self.log(f"skip   {cell.name}: another sweep process runs it")
            return "running elsewhere"
        self.locks[cell] = lock.f.fileno()
        try:
            if self.ranks and self._failed_in_job(d):
                return "failed"  # another rank failed it after this rank's look at the grid
            return self._run_locked(cell, d)
        except Exception as e:  # one cell's trouble (a full disk, bad JSON) spares the others
            return self._fail(cell, d, f"{type(e).__name__}: {e}")
        finally:
            self.locks.pop(cell, None)
            lock.release()

    def _train_argv(self, cell, run, resume):
        sweep = self.sweep
        argv = [os.path.abspath(self.sb), "train", "--task", cell.task, "--method", cell.method,
                "--seed", str(cell.seed), "--steps", str(sweep.steps[cell.task]),
                "--workers", str(sweep.workers), "--run", shown_path(run), "--json",
                "--checkpoint-every", str(sweep.checkpoint_every)]
        if cell.method in HRL_METHODS:
            argv += ["--skills", shown_path(skills_dir(self.specs[cell.task], sweep.skills))]
        return argv + sweep.set_argv() + (["--resume"] if resume else [])

    def _run_locked(self, cell, d):
        sweep, spec = self.sweep, self.specs[cell.task]
        if os.path.exists(os.path.join(d, "eval.json")):
            return "done"
        missing = missing_primitives(spec, cell.method, sweep.skills)
        if missing:
            where = shown_path(skills_dir(spec, sweep.skills))
            return self._fail(cell, d, f"primitives not trained: {', '.join(missing)} (no " +
                              ", ".join(f"{where}/{p}/latest.sbck" for p in missing) + ")")
        if os.path.exists(os.path.join(d, "failed.json")):
            os.remove(os.path.join(d, "failed.json"))
        run = os.path.join(d, "run")
        resume = os.path.exists(os.path.join(run, "latest.sbck"))
        if os.path.isdir(run) and not resume:
            shutil.rmtree(run)  # started but never checkpointed: start again
        budget = sweep.steps[cell.task]
        meta_path = os.path.join(d, "cell.json")
        meta = C.read_json(meta_path) or {"train_wall_s": 0.0, "train_calls": 0}
        skills = K.identify(spec, cell.method, sweep.skills)
        if not resume and sweep.extends:
            src, src_meta = E.earlier_cell(sweep, cell, skills)
            if src:
                E.copy_run(src, run)
                meta, resume = E.started_meta(src, src_meta), True
                self.log(f"extend {cell.name}: from {shown_path(src)}")
            else:
                self.log(f"extend {cell.name}: {src_meta}; from the start")
        argv = self._train_argv(cell, run, resume)
        before = C.env_steps(run)
        changed = K.differences(meta["skills"], skills) if resume and "skills" in meta else []
        if changed:
            return self._fail(cell, d, "the skills changed since the cell started: " +
                              "; ".join(changed) +
                              f" in {shown_path(skills_dir(spec, sweep.skills))}; put the old "
                              f"ones back, or delete {shown_path(d)} to train the cell again on "
                              f"the new ones")
        if not resume or "skills" not in meta:  # a cell of an older sweep: from its resume on
            meta["skills"], meta["skills_recorded_at"] = skills, "resume" if resume else "start"
        if cell.method in HRL_METHODS:
            meta["skills_dir"] = shown_path(skills_dir(spec, sweep.skills))
        meta.update({"task": cell.task, "method": cell.method, "seed": cell.seed,
                     "budget_env_steps": budget, "workers": sweep.workers,
                     "machine": machine()})
        C.write_json(meta_path, meta)  # the skills are on record before the first checkpoint
        self.log(f"start  {cell.name}" +
                 (f" (resumes at {before} of {budget} env steps)" if resume else
                  f" ({budget} env steps, W = {sweep.workers})"))
        t0 = time.time()
        rc, stdout, new_log = self._call(cell, argv, d)
        meta["train_wall_s"] += time.time() - t0
        meta["train_calls"] += 1
        meta["env_steps"] = C.env_steps(run)
        C.write_json(meta_path, meta)
        if rc != 0:
            lines = [l for l in new_log.splitlines() if l.strip() and not l.startswith("$ ")]
            if self.stop.is_set() and rc < 0:
                return "interrupted"
            return self._fail(cell, d, f"train exited with {rc}: "
                                       f"{lines[-1] if lines else '(no message)'} "
                                       f"(see {shown_path(os.path.join(d, 'train.log'))})")
        try:
            summary = json.loads(stdout.strip().splitlines()[-1])
        except (ValueError, IndexError):
            return self._fail(cell, d, "train printed no JSON summary")
        C.write_json(os.path.join(d, "train.json"), summary)
        if summary.get("stopped_by_signal") or self.stop.is_set():
            self.log(f"paused {cell.name} at {meta['env_steps']} env steps (checkpointed)")
            return "interrupted"

        t1 = time.time()
        rc, stdout, new_log = self._call(cell, [
            os.path.abspath(self.sb), "eval", "--run", shown_path(run),
            "--episodes", str(sweep.eval_episodes), "--seed", str(sweep.eval_seed), "--json"], d)
        if rc != 0 or not stdout.strip():
            if self.stop.is_set():
                return "interrupted"
            lines = [l for l in new_log.splitlines() if l.strip() and not l.startswith("$ ")]
            return self._fail(cell, d, f"eval exited with {rc}: "
                                       f"{lines[-1] if lines else '(no message)'}")
        result = json.loads(stdout.strip().splitlines()[-1])
        meta["eval_wall_s"] = time.time() - t1
        C.write_json(meta_path, meta)
        C.write_json(os.path.join(d, "eval.json"), result)
        self.log(f"done   {cell.name}: success count {result['mean_successes']:.2f} ± "
                 f"{result.get('std_successes', float('nan')):.2f} over {result['episodes']} "
                 f"episodes, {meta['env_steps']} env steps, {meta['train_wall_s']:.0f} s training")
        return "done"

    # --- the grid ---------------------------------------------------------------------------

    def _on_signal(self, signum, frame):
        if not self.stop.is_set():
            self.log(f"signal {signum}: stopping; running cells checkpoint and pause "
                     f"(run the same command again to continue)")
        self.stop.set()
        with self.lock:
            for p in self.procs.values():
                if p.poll() is None:
                    p.send_signal(signal.SIGTERM)

    def _install_signals(self):
        for sig in (signal.SIGINT, signal.SIGTERM):
            signal.signal(sig, self._on_signal)

    def _status_line(self, cells):
        rows = S.collect(self.sweep.record() | {"jobs": self.jobs}, self.sweep.out, cells,
                         E.start_finder(self.sweep, self.specs))
        self.log("status: " + S.summary_line(rows, self.jobs))

    def run(self):
        sweep = self.sweep
        record_sweep(sweep)
        if self.ranks:
            return self._run_ranks()
        mine = shard_cells(sweep.cells, *self.shard)
        done = [c for c in mine if C.state(C.cell_dir(sweep.out, c)) == "done"]
        todo = [c for c in mine if c not in done]
        shard = "" if self.shard == (1, 1) else f", shard {self.shard[0]}/{self.shard[1]}"
        self.log(f"sweep {sweep.name}{shard}: {len(mine)} cells in {shown_path(sweep.out)}, "
                 f"{len(done)} done (skipped), {len(todo)} to run, {self.jobs} at once")
        self._install_signals()
        results = {c: "done" for c in done}
        with ThreadPoolExecutor(max_workers=self.jobs) as pool:
            futures = {pool.submit(self.run_cell, c): c for c in todo}
            pending = set(futures)
            last = time.time()
            while pending:
                finished, pending = wait(pending, timeout=1.0, return_when=FIRST_COMPLETED)
                for f in finished:
                    results[futures[f]] = f.result()
                if pending and time.time() - last >= self.status_every:
                    last = time.time()
                    self._status_line(mine)
        counts = {k: sum(1 for v in results.values() if v == k)
                  for k in ("done", "failed", "interrupted", "not started", "running elsewhere")}
        self.log(f"sweep {sweep.name}{shard}: " + ", ".join(
            f"{n} {k}" for k, n in counts.items() if n) +
            (f"; report: scripts/report {shown_path(sweep.out)}" if counts["done"] else ""))
        failed = [c.name for c, v in results.items() if v == "failed"]
        if failed:
            self.log("failed cells: " + ", ".join(failed) + " (reasons in <cell>/failed.json)")
        if counts["interrupted"] or counts["not started"] or counts["running elsewhere"]:
            return 3
        return 1 if failed else 0

    # --- the grid shared by the ranks of one MPI job (--ranks) ---------------------------------

    def _failed_in_job(self, d):
        return (C.read_json(os.path.join(d, "failed.json")) or {}).get("job") == self.ranks.job

    def _free(self, cell, st):
        """True when a rank of this job may take the cell, whose state is st, now."""
        return st in ("started", "pending") or (
            st == "failed" and not self._failed_in_job(C.cell_dir(self.sweep.out, cell)))

    def _run_ranks(self):
        sweep, ranks = self.sweep, self.ranks
        R.check_shared(sweep.out, ranks)
        grid = R.grid_order(sweep.cells, ranks)
        done = sum(1 for c in grid if C.state(C.cell_dir(sweep.out, c)) == "done")
        self.log(f"sweep {sweep.name}, one job over {ranks.size} ranks: {len(grid)} cells in "
                 f"{shown_path(sweep.out)}, {done} done (skipped), {self.jobs} at once on "
                 f"this rank, each taking the next free cell")
        self._install_signals()
        last = time.time()
        with ThreadPoolExecutor(max_workers=self.jobs) as pool:
            while not self.stop.is_set():
                states = {c: C.state(C.cell_dir(sweep.out, c)) for c in grid}
                free = [c for c in grid if self._free(c, states[c])]
                if not free:
                    if "running" not in states.values():
                        break
                    self.stop.wait(self.poll)  # other ranks' cells may yet fail or pause
                    continue
                futures = {pool.submit(self.run_cell, c): c for c in free}
                pending = set(futures)
                while pending:
                    finished, pending = wait(pending, timeout=1.0, return_when=FIRST_COMPLETED)
                    for f in finished:
                        f.result()  # a cell's trouble is in its failed.json; this re-raises bugs
                    if ranks.rank == 0 and pending and time.time() - last >= self.status_every:
                        last = time.time()
                        self._status_line(grid)
        states = [C.state(C.cell_dir(sweep.out, c)) for c in grid]
        failed = [c.name for c, st in zip(grid, states) if st == "failed"]
        left = len(grid) - states.count("done") - len(failed)
        self.log(f"sweep {sweep.name}: {states.count('done')} of {len(grid)} cells done, "
                 f"{len(failed)} failed, {left} left" +
                 (f"; report: scripts/report {shown_path(sweep.out)}" if ranks.rank == 0 and
                  states.count("done") else ""))
        if failed and ranks.rank == 0:
            self.log("failed cells: " + ", ".join(failed) + " (reasons in <cell>/failed.json)")
        if self.stop.is_set() or left:
            return 3
        return 1 if failed else 0
