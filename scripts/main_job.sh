#!/usr/bin/env bash
# The main job: installs dependencies, builds, and runs skillbridge's flagship demonstration.
# For now: the Walker2d robot, a short simulation of walker-forward under random actions
# (what happened: returns, lengths, falls), the trained walker-forward skill walking under random
# pushes, how closely the robots follow the reference's MuJoCo models, and the physics throughput
# next to MuJoCo.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh" "$root/build"
bin="$root/build/skillbridge"
echo "== the robot =="
"$bin" robots --robot walker2d
echo "== three walker-forward episodes under random actions =="
"$bin" rollout --task walker-forward --policy random --episodes 3 --seed 0
echo "== the trained walker-forward skill (robots/walker2d/skills), five episodes with random pushes =="
"$bin" eval --run "$root/robots/walker2d/skills/walker-forward" --episodes 5 --seed 0
echo "== dynamics fidelity: our Bullet robots against MuJoCo 2.2.2 on the authors' scene files =="
"$bin" bench fidelity
echo "== physics throughput (Bullet vs MuJoCo 2.2.2, one thread) =="
"$bin" bench physics --substeps 10000 --repeats 3
