"""`skillbridge robots` (issue 17): inspecting any URDF file, and listing robots/ with one
broken file reported and the others still shown. Masses are summed independently from the
URDF text with ElementTree."""
import json
import os
import re
import shutil
import subprocess
import xml.etree.ElementTree as ET

from conftest import ROOT

CORPUS = os.path.join(ROOT, "tests", "data", "robots")


def robots(sb, *args, env=None):
    return subprocess.run([sb, "robots", *args], capture_output=True, text=True,
                          env=dict(os.environ, **(env or {})), cwd=ROOT)


def urdf_masses(path):
    return {link.get("name"): float(link.find("inertial/mass").get("value"))
            for link in ET.parse(path).getroot().findall("link")
            if link.find("inertial/mass") is not None}


def test_urdf_json_gives_joints_masses_and_base(real_sb):
    path = os.path.join(CORPUS, "arm6", "arm6.urdf")
    r = robots(real_sb, "--urdf", os.path.relpath(path, ROOT), "--json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    masses = urdf_masses(path)
    assert abs(d["total_mass_kg"] - sum(masses.values())) < 1e-9
    for link in d["links"]:
        assert abs(link["mass_kg"] - masses.get(link["name"], 0.0)) < 1e-12
    moving = [j.get("name") for j in ET.parse(path).getroot().findall("joint")
              if j.get("type") in ("revolute", "continuous", "prismatic")]
    assert [j["name"] for j in d["joints"]] == moving
    assert d["nq"] == len(moving)
    # the massless root is welded to the world, and the loader says so
    assert d["fixed_base"] is True
    assert any("root link is massless" in w for w in d["warnings"])


def test_urdf_refuses_a_broken_file_naming_line_and_field(real_sb, tmp_path):
    text = open(os.path.join(CORPUS, "humanoid", "humanoid.urdf")).read()
    broken = tmp_path / "broken.urdf"
    broken.write_text(re.sub(r'ixx="[^"]*"', 'ixx="-1"', text, count=1))
    r = robots(real_sb, "--urdf", str(broken))
    assert r.returncode != 0
    assert re.search(r"broken\.urdf:\d+: link '\w+': field 'inertia'", r.stderr), r.stderr


def test_listing_reports_a_broken_file_and_still_lists_the_others(real_sb, tmp_path):
    good = tmp_path / "robots" / "good"
    bad = tmp_path / "robots" / "bad"
    good.mkdir(parents=True)
    bad.mkdir(parents=True)
    shutil.copy(os.path.join(CORPUS, "humanoid", "humanoid.urdf"), good / "humanoid.urdf")
    text = open(os.path.join(CORPUS, "humanoid", "humanoid.urdf")).read()
    (bad / "bad.urdf").write_text(text.replace('<mass value="8', '<mass value="-8', 1))
    r = robots(real_sb, env={"SKILLBRIDGE_ROOT": str(tmp_path)})
    assert r.returncode != 0
    assert "humanoid" in r.stdout and "total mass 46.0000 kg" in r.stdout
    assert "bad.urdf" in r.stdout + r.stderr
    assert "1 of 2 files" in r.stderr
