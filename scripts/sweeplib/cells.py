"""One cell of a sweep on disk, OUT/<task>/<method>/seed<S>/:

    run/          the skillbridge run directory (train --run)
    train.log     train's and eval's stderr, appended call after call
    train.json    the last `train --json` summary
    eval.json     `eval --json` over the sweep's evaluation episodes: the cell is done
    failed.json   why the last attempt failed (removed when the cell starts again)
    cell.json     budget, workers, wall-clock and machine of the cell
    lock          held (flock) by the sweep process running the cell

Every file but the logs is written whole or not at all (write_atomic).
"""
import csv
import fcntl
import io
import json
import os

STATES = ["done", "running", "failed", "started", "pending"]


def write_atomic(path, text):
    """Writes text to path through a temporary file in the same directory and a rename."""
    tmp = f"{path}.tmp.{os.getpid()}"
    with open(tmp, "w") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def write_json(path, obj):
    write_atomic(path, json.dumps(obj, indent=1, sort_keys=True) + "\n")


def read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def cell_dir(out, cell):
    return os.path.join(out, cell.task, cell.method, f"seed{cell.seed}")


def read_progress(run_dir):
    """progress.csv of a run as a list of row dicts (empty when absent)."""
    path = os.path.join(run_dir, "progress.csv")
    try:
        with open(path, newline="") as f:
            return list(csv.DictReader(f))
    except OSError:
        return []


def last_progress(run_dir):
    """The last row of progress.csv (without parsing the whole file), or None."""
    path = os.path.join(run_dir, "progress.csv")
    try:
        with open(path, "rb") as f:
            header = f.readline().decode()
            f.seek(0, os.SEEK_END)
            size = f.tell()
            f.seek(max(len(header), size - 65536))
            tail = f.read().decode(errors="replace").splitlines()
    except OSError:
        return None
    if not tail or not tail[-1].strip() or size <= len(header):
        return None
    rows = list(csv.DictReader(io.StringIO(header + tail[-1] + "\n")))
    return rows[0] if rows else None


def env_steps(run_dir):
    row = last_progress(run_dir)
    try:
        return int(row["env_steps"]) if row else 0
    except (KeyError, ValueError):
        return 0


def is_locked(d):
    """True while another process holds the cell's lock."""
    path = os.path.join(d, "lock")
    if not os.path.exists(path):
        return False
    with open(path, "a") as f:
        try:
            fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            return True
        fcntl.flock(f, fcntl.LOCK_UN)
    return False


class Lock:
    """The cell's lock, held for the life of the object (released when the process dies)."""

    def __init__(self, d):
        os.makedirs(d, exist_ok=True)
        self.f = open(os.path.join(d, "lock"), "a")
        try:
            fcntl.flock(self.f, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            self.f.close()
            self.f = None

    @property
    def held(self):
        return self.f is not None

    def release(self):
        # closing (not LOCK_UN): a child that inherited the descriptor keeps the lock
        if self.f:
            self.f.close()
            self.f = None


def state(d):
    """done | running | failed | started | pending, from the files of cell directory d."""
    if os.path.exists(os.path.join(d, "eval.json")):
        return "done"
    if is_locked(d):
        return "running"
    if os.path.exists(os.path.join(d, "failed.json")):
        return "failed"
    if os.path.exists(os.path.join(d, "run", "latest.sbck")):
        return "started"
    return "pending"
