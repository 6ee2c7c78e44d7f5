"""--shard i/n partitions the grid exactly; out-of-range shards are refused."""
import pytest

from conftest import FAKE, run_tool, write
from sweeplib import SweepError
from sweeplib import spec

TEXT = """tasks = ["walker-patrol", "jaco-serve"]
methods = ["trpo", "ppo", "no-tp", "tp-task", "tp-sparse", "tp-dense"]
seeds = [1, 2, 3]
steps = 10
"""


@pytest.mark.parametrize("n", [1, 2, 3, 4, 5, 7, 36])
def test_shards_partition_the_grid(tmp_path, n):
    s = spec.load(write(tmp_path / "s.toml", TEXT), FAKE)
    parts = [spec.shard(s.cells, i, n) for i in range(1, n + 1)]
    flat = [c for p in parts for c in p]
    assert sorted(flat, key=lambda c: c.index) == s.cells  # every cell exactly once
    assert len(set(flat)) == len(flat)
    assert max(map(len, parts)) - min(map(len, parts)) <= 1  # balanced


@pytest.mark.parametrize("text", ["0/2", "3/2", "1/0", "x", "1/2/3", "-1/2", ""])
def test_bad_shard_spec(text):
    with pytest.raises(SweepError, match="--shard"):
        spec.parse_shard(text)


def test_more_shards_than_cells_is_refused(tmp_path):
    path = write(tmp_path / "s.toml", TEXT)
    r = run_tool("sweep", "--check", path, "--shard", "37/37", sb=FAKE)
    assert r.returncode == 2
    assert f"{path}: --shard 37/37: the grid has 36 cells" in r.stderr
    r = run_tool("sweep", "--check", path, "--shard", "3/2", sb=FAKE)
    assert r.returncode == 2 and "out of range" in r.stderr


def test_check_lists_the_shards_cells(tmp_path):
    path = write(tmp_path / "s.toml", TEXT)
    r = run_tool("sweep", "--check", path, "--shard", "2/4", sb=FAKE)
    assert r.returncode == 0, r.stderr
    listed = [line.split()[0] for line in r.stdout.splitlines()[1:]]
    s = spec.load(path, FAKE)
    assert listed == [c.name for c in spec.shard(s.cells, 2, 4)]
