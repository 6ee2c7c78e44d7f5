"""scripts/sweep --ranks: the ranks of one job share the grid through the cell locks. Every cell
runs once, every rank takes cells, a failed cell is not retried within the job, and an out
directory the ranks do not share is refused. Run as two processes with a launcher's environment,
and once through a real mpirun (docs/distributed.md, "Sweeps over hosts")."""
import json
import os
import shutil
import subprocess
from collections import Counter

import pytest

from conftest import SCRIPTS, calls, run_tool, write
from sweeplib import SweepError
from sweeplib import ranks as R
from sweeplib import spec

TEXT = """tasks = ["walker-patrol"]
methods = ["no-tp", "tp-dense", "tp-sparse"]
seeds = [1, 2]
steps = 4000
workers = 1
eval_episodes = 3
steps_per_worker = 1000
out = "%s"
"""


def sweep_file(tmp_path):
    return write(tmp_path / "s.toml", TEXT % (tmp_path / "out"))


def launcher_env(rank, size, job="4242"):
    return {"OMPI_COMM_WORLD_RANK": str(rank), "OMPI_COMM_WORLD_SIZE": str(size),
            "OMPI_COMM_WORLD_LOCAL_SIZE": str(size), "PMIX_NAMESPACE": job}


def start_rank(path, sb, rank, size, extra=None):
    env = dict(os.environ, SB=sb, FAKE_SB_SLEEP="0.3", **launcher_env(rank, size), **(extra or {}))
    return subprocess.Popen(["/usr/bin/python3", os.path.join(SCRIPTS, "sweep"), path, "--ranks",
                             "--jobs", "1", "--status-every", "0.5"],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)


def trained_cells(log):
    return Counter((c[c.index("--method") + 1], c[c.index("--seed") + 1])
                   for c in calls(log) if c[0] == "train")


def test_two_ranks_share_the_grid_and_run_each_cell_once(tmp_path, fake_sb):
    sb, log = fake_sb
    path = sweep_file(tmp_path)
    procs = [start_rank(path, sb, r, 2) for r in (0, 1)]
    outs = [p.communicate()[0] for p in procs]
    assert [p.returncode for p in procs] == [0, 0], outs
    counts = trained_cells(log)
    assert sorted(counts) == [(m, s) for m in ("no-tp", "tp-dense", "tp-sparse")
                              for s in ("1", "2")]
    assert set(counts.values()) == {1}, counts  # no cell twice
    for r, out in enumerate(outs):
        assert f"rank {r}/2: done   walker-patrol/" in out, out  # both ranks took cells
        assert f"rank {r}/2: sweep s: 6 of 6 cells done, 0 failed, 0 left" in out
    assert "report: scripts/report" in outs[0]
    assert (tmp_path / "out" / ".ranks" / "4242").is_dir()

    # the same job again finds everything done and trains nothing
    os.remove(log)
    procs = [start_rank(path, sb, r, 2) for r in (0, 1)]
    outs = [p.communicate()[0] for p in procs]
    assert [p.returncode for p in procs] == [0, 0] and "6 done (skipped)" in outs[0]
    assert trained_cells(log) == Counter()


def test_a_failed_cell_is_tried_once_per_job(tmp_path, fake_sb):
    sb, log = fake_sb
    path = sweep_file(tmp_path)
    fail = {"FAKE_SB_FAIL": "walker-patrol/tp-sparse"}
    procs = [start_rank(path, sb, r, 2, fail) for r in (0, 1)]
    outs = [p.communicate()[0] for p in procs]
    assert [p.returncode for p in procs] == [1, 1], outs
    assert trained_cells(log)[("tp-sparse", "1")] == 1
    assert trained_cells(log)[("tp-sparse", "2")] == 1
    failed = json.loads((tmp_path / "out/walker-patrol/tp-sparse/seed1/failed.json").read_text())
    assert failed["job"] == "4242" and "fake failure" in failed["reason"]
    assert "4 of 6 cells done, 2 failed, 0 left" in outs[0]
    assert "failed cells: " in outs[0]


def test_an_out_directory_the_ranks_do_not_share_is_refused(tmp_path):
    # rank 0 alone: rank 1's token never appears, as on a host with its own disk
    with pytest.raises(SweepError, match=r"sees in .* the tokens of ranks \[0\] only after 0 s: "
                                         r"the out directory is not shared"):
        R.check_shared(str(tmp_path), R.RankInfo(0, 2, "77"), timeout=0.3, poll=0.05)


def test_the_launcher_environment_is_read_or_refused():
    info = R.from_environment(launcher_env(1, 3, "9"))
    assert (info.rank, info.size, info.job, info.local_size) == (1, 3, "9", 3)
    with pytest.raises(SweepError, match="no MPI launcher in the environment"):
        R.from_environment({})
    with pytest.raises(SweepError, match="outside 0..1"):
        R.from_environment(launcher_env(2, 2))
    with pytest.raises(SweepError, match="no job id"):
        R.from_environment({"OMPI_COMM_WORLD_RANK": "0", "OMPI_COMM_WORLD_SIZE": "2"})


def test_bad_combinations_and_no_launcher_are_refused(tmp_path, fake_sb):
    sb, _ = fake_sb
    path = sweep_file(tmp_path)
    r = run_tool("sweep", path, "--ranks", sb=sb)
    assert r.returncode == 2 and "--ranks: no MPI launcher in the environment" in r.stderr
    r = run_tool("sweep", path, "--ranks", "--shard", "1/2", sb=sb, env=launcher_env(0, 2))
    assert r.returncode == 2 and "--ranks: not with --shard" in r.stderr
    assert not (tmp_path / "out").exists()  # refused before any work


def test_each_rank_starts_at_its_own_place_in_the_grid(tmp_path):
    s = spec.load(sweep_file(tmp_path), os.path.join(os.path.dirname(__file__),
                                                     "fake_skillbridge.py"))
    firsts = [R.grid_order(s.cells, R.RankInfo(r, 3, "j"))[0] for r in range(3)]
    assert firsts == [s.cells[0], s.cells[2], s.cells[4]]
    for r in range(3):
        assert sorted(c.name for c in R.grid_order(s.cells, R.RankInfo(r, 3, "j"))) == \
            sorted(c.name for c in s.cells)


def test_one_mpirun_job(tmp_path, fake_sb):
    if os.environ.get("SKILLBRIDGE_MPI") != "ON":
        pytest.skip("built without MPI (SKILLBRIDGE_MPI is not ON)")
    mpirun = shutil.which("mpirun")
    assert mpirun, "SKILLBRIDGE_MPI=ON but no mpirun on PATH: run scripts/setup.sh"
    sb, log = fake_sb
    path = sweep_file(tmp_path)
    root = ["--allow-run-as-root"] if os.geteuid() == 0 else []
    r = subprocess.run([mpirun, *root, "--oversubscribe", "-np", "2", "-x", "FAKE_SB_LOG",
                        "-x", "SB", "-x", "FAKE_SB_SLEEP", "/usr/bin/python3",
                        os.path.join(SCRIPTS, "sweep"), path, "--ranks", "--jobs", "1"],
                       capture_output=True, text=True,
                       env=dict(os.environ, SB=sb, FAKE_SB_SLEEP="0.3"))
    assert r.returncode == 0, r.stdout + r.stderr
    counts = trained_cells(log)
    assert len(counts) == 6 and set(counts.values()) == {1}, counts
    assert "rank 0/2: done" in r.stdout and "rank 1/2: done" in r.stdout
