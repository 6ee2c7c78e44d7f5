"""`skillbridge eval --skills DIR` on an hrl run (docs/method.md, "Commands"): the run's transition
models played between another library's primitives. The same library under another path gives
the run's own numbers; a library whose catch skill is another policy gives other episodes; a
skill run refuses the flag."""
import json
import shutil
import subprocess

from conftest import ROOT


def sb_json(sb, *args):
    r = subprocess.run([sb, *map(str, args)], capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


def evaluate(sb, run, *args):
    out = sb_json(sb, "eval", "--run", run, "--episodes", "4", "--seed", "100", "--json", *args)
    out.pop("checkpoint")
    return out


def test_eval_with_another_skill_library(real_sb, tmp_path):
    run = tmp_path / "no-tp"
    sb_json(real_sb, "train", "--task", "jaco-repetitive-catch", "--method", "no-tp", "--run",
            run, "--json")
    own = evaluate(real_sb, run)
    assert own["skills"] == "robots/jaco/skills"
    # the same skills under another path: the same episodes, and the JSON names the library used
    copy = tmp_path / "skills"
    shutil.copytree(f"{ROOT}/robots/jaco/skills", copy)
    same = evaluate(real_sb, run, "--skills", copy)
    assert same.pop("skills") == str(copy)
    own.pop("skills")
    assert same == own
    # jaco-catch replaced by an untrained policy of the same task: other episodes
    fresh = tmp_path / "fresh-catch"
    sb_json(real_sb, "train-skill", "--task", "jaco-catch", "--run", fresh, "--steps", "1",
            "--max-iterations", "0", "--json")
    shutil.copy(fresh / "latest.sbck", copy / "jaco-catch" / "latest.sbck")
    other = evaluate(real_sb, run, "--skills", copy)
    other.pop("skills")
    assert other["successes"] != own["successes"] or other["mean_return"] != own["mean_return"]


def test_eval_skills_refusals(real_sb, tmp_path):
    r = subprocess.run([real_sb, "eval", "--run", "robots/jaco/skills/jaco-catch", "--episodes",
                        "1", "--skills", "robots/jaco/skills"], capture_output=True, text=True,
                       cwd=ROOT)
    assert r.returncode == 1 and "--skills applies to hrl runs only" in r.stderr, r.stderr
    run = tmp_path / "no-tp"
    sb_json(real_sb, "train", "--task", "jaco-repetitive-catch", "--method", "no-tp", "--run",
            run, "--json")
    r = subprocess.run([real_sb, "eval", "--run", str(run), "--episodes", "1", "--skills",
                        str(tmp_path / "nowhere")], capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 1 and "no skill for task 'jaco-catch'" in r.stderr, r.stderr
