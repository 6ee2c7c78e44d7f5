"""Which skills a cell trains on, so that a cell's result names them and a resume cannot mix two.

A cell's cell.json records, when it starts, each primitive's checkpoint digest (SHA-256 of
<library>/<primitive>/latest.sbck, the library being robots/<robot>/skills or the
sweep's `skills` entry; its first 16 hex digits; not a CRC-32, since a
checkpoint ends with the CRC-32 of its bytes, which makes every checkpoint's CRC-32 the same)
and what its reached.json or not_reached.json says; a resume whose skills differ is refused,
and the report lists the skills of every task.
"""
import hashlib
import os

from . import cells as C
from .tasks import HRL_METHODS, skills_dir


def _digest(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()[:16]


def identify(spec, method, libraries=None):
    """{primitive: {"sha256", "criterion", "commit"?, "success"?}} of the skills the method runs
    ({} for the flat methods). criterion: "reached", "not reached" or "unrecorded"."""
    if method not in HRL_METHODS:
        return {}
    found = {}
    for p in spec.get("primitives", []):
        d = os.path.join(skills_dir(spec, libraries), p)
        entry = {"sha256": _digest(os.path.join(d, "latest.sbck")), "criterion": "unrecorded"}
        for name, criterion in (("reached.json", "reached"), ("not_reached.json", "not reached")):
            rec = C.read_json(os.path.join(d, name))
            if rec is None:
                continue
            entry["criterion"] = criterion
            if rec.get("commit"):
                entry["commit"] = rec["commit"]
            success = (rec.get("evaluation") or {}).get("mean_successes")
            if isinstance(success, (int, float)):
                entry["success"] = success
            break
        found[p] = entry
    return found


def differences(old, new):
    """Primitives whose skill differs between two identify() results, as readable phrases."""
    out = []
    for p in sorted(set(old) | set(new)):
        a, b = old.get(p, {}).get("sha256"), new.get(p, {}).get("sha256")
        if a != b:
            out.append(f"{p} (latest.sbck sha256 {a or 'none'} -> {b or 'none'})")
    return out


def describe(entry):
    """One skill for a report: 'not reached, 0.80, commit 94954b8, sha256 1a2b3c4d5e6f7a8b'."""
    parts = [entry.get("criterion", "unrecorded")]
    if "success" in entry:
        parts.append(f"{entry['success']:.2f}")
    if entry.get("commit"):
        parts.append(f"commit {entry['commit']}")
    parts.append(f"sha256 {entry.get('sha256', '?')}")
    return ", ".join(parts)
