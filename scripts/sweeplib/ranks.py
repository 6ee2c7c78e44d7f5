"""`scripts/sweep FILE --ranks`: one MPI job whose ranks share a sweep's cells (docs/distributed.md).

mpirun is the launcher and the cell locks (cells.Lock, flock on the shared out directory) are
the hand-out: every rank walks the whole grid, starting at its own place in it, and takes the
next cell that no process holds, so a rank that finishes a cell takes the next free one instead
of waiting for a static shard. No message passes between the ranks, so the sweep needs no MPI
binding in Python; it needs an out directory that every rank sees, which `check_shared` proves
before any cell starts.
"""
import os
import time

from . import SweepError, shown_path

# what Open MPI's mpirun (and PMIx or PMI launchers) put in each rank's environment
_RANK_VARS = [("OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE"), ("PMIX_RANK", "PMIX_SIZE"),
              ("PMI_RANK", "PMI_SIZE")]
_JOB_VARS = ["PMIX_NAMESPACE", "OMPI_MCA_ess_base_jobid", "PMI_JOBID", "SLURM_JOB_ID"]


class RankInfo:
    def __init__(self, rank, size, job, local_size=1):
        self.rank, self.size, self.job = rank, size, job
        self.local_size = local_size  # ranks on this host, which share its cores


def from_environment(environ=None):
    """The launcher's rank, size and job id, or a SweepError naming what is missing."""
    env = os.environ if environ is None else environ
    for rank_var, size_var in _RANK_VARS:
        if rank_var in env and size_var in env:
            try:
                rank, size = int(env[rank_var]), int(env[size_var])
            except ValueError:
                raise SweepError(f"--ranks: {rank_var}={env[rank_var]!r}, {size_var}="
                                 f"{env[size_var]!r}: not integers")
            if not 0 <= rank < size:
                raise SweepError(f"--ranks: {rank_var}={rank} is outside 0..{size - 1}")
            job = next((env[v] for v in _JOB_VARS if env.get(v)), None)
            if job is None:
                raise SweepError("--ranks: the launcher set no job id (one of " +
                                 ", ".join(_JOB_VARS) + ")")
            local = env.get("OMPI_COMM_WORLD_LOCAL_SIZE") or env.get("PMIX_LOCAL_SIZE") or "1"
            return RankInfo(rank, size, job, int(local) if local.isdigit() else 1)
    raise SweepError("--ranks: no MPI launcher in the environment (none of " +
                     ", ".join(r for r, _ in _RANK_VARS) + "); start it as "
                     "`mpirun -np N scripts/sweep FILE --ranks`, or use --shard i/n per host")


def grid_order(cells, ranks):
    """The whole grid, rotated so that rank r starts r/size of the way along it: the ranks'
    first cells differ, and cells of every task and method are taken early."""
    start = len(cells) * ranks.rank // ranks.size
    return cells[start:] + cells[:start]


def token_dir(out, ranks):
    return os.path.join(out, ".ranks", str(ranks.job))


def check_shared(out, ranks, timeout=30.0, poll=0.2):
    """Each rank writes a token into OUT/.ranks/<job>/ and waits until it sees every rank's:
    ranks on hosts that do not share OUT would otherwise run the same cells twice. The tokens
    stay (a few bytes a job): a rank that removed its own at the end could do so before a
    slower rank had seen it."""
    d = token_dir(out, ranks)
    os.makedirs(d, exist_ok=True)
    mine = os.path.join(d, str(ranks.rank))
    with open(f"{mine}.tmp", "w") as f:
        f.write(f"{os.uname().nodename}\n")
    os.replace(f"{mine}.tmp", mine)
    deadline = time.monotonic() + timeout
    while True:
        seen = sorted(int(n) for n in os.listdir(d) if n.isdigit())
        if len(seen) == ranks.size:
            return
        if time.monotonic() > deadline:
            raise SweepError(
                f"--ranks: rank {ranks.rank} of {ranks.size} on host {os.uname().nodename} sees "
                f"in {shown_path(d)} the tokens of ranks {seen} only after {timeout:.0f} s: the "
                f"out directory is not shared between the ranks' hosts; put it on a shared "
                f"filesystem, or run one --shard i/n per host (docs/distributed.md)")
        time.sleep(poll)

