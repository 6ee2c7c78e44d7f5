"""Fixtures of the sweep/report tests (docs/sweeps.md): the repository, the real binary (for
the end-to-end test and the repository's sweep files) and a fake one (tests of the machinery)."""
import os
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPTS = os.path.join(ROOT, "scripts")
FAKE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "fake_skillbridge.py")
sys.path.insert(0, SCRIPTS)


def real_binary():
    return (os.environ.get("SKILLBRIDGE_BIN") or os.environ.get("SB")
            or os.path.join(ROOT, "build", "skillbridge"))


@pytest.fixture
def real_sb():
    sb = real_binary()
    if not os.path.exists(sb):
        pytest.fail(f"no skillbridge binary at {sb} (build it or set SKILLBRIDGE_BIN)")
    return sb


@pytest.fixture
def fake_sb(tmp_path, monkeypatch):
    log = tmp_path / "calls.jsonl"
    monkeypatch.setenv("FAKE_SB_LOG", str(log))
    return FAKE, log


def run_tool(name, *args, sb, env=None, **kw):
    """scripts/<name> ARGS under Debian's python with SB=sb; CompletedProcess (text)."""
    e = dict(os.environ, SB=sb, **(env or {}))
    return subprocess.run(["/usr/bin/python3", os.path.join(SCRIPTS, name), *map(str, args)],
                          capture_output=True, text=True, env=e, **kw)


def calls(log):
    import json
    if not os.path.exists(log):
        return []
    with open(log) as f:
        return [json.loads(line) for line in f]


def write(path, text):
    path.write_text(text)
    return str(path)
