#!/usr/bin/env bash
# Brings the skill library (robots/<robot>/skills/<task>/) up to date in the background, resumably,
# and runs the learning-speed comparisons on request (docs/learning_results.md).
#
#   scripts/train_primitives.sh [start]   start the driver unless it is already running
#   scripts/train_primitives.sh status    one line per run: iteration, env steps, success, state
#   scripts/train_primitives.sh stop      SIGTERM to the training process (it checkpoints and
#                                         exits) and to the driver
#   scripts/train_primitives.sh install RUN
#                                         checks a library run that is not training (a "train"
#                                         step that used up its steps, say) as the driver checks
#                                         a pass: 100 fresh episodes, then the confirming draw;
#                                         installs it with reached.json if both pass
#   scripts/train_primitives.sh install-unreached RUN
#                                         installs a library run below its criterion as the
#                                         skill, with not_reached.json (a complex task that
#                                         needs the primitive can then run)
#
# Idempotent: without ONLY, `start` skips every row of a task whose installed skill's reached.json
# is for the current task version when it starts (so on a fresh checkout it trains nothing);
# resumes every run that has a checkpoint, starts those that do not, and skips those marked done;
# running it while the driver is alive does nothing. Without ONLY it trains LIBRARY (one recipe
# per skill); ONLY="<run> ..." names runs of LIBRARY or COMPARISONS. The driver works through
# the runs one after the other (`nice -n $NICENESS`, 10 by default): it trains in chunks of CHUNK iterations
# (`train-skill --resume --max-iterations`) and evaluates after each chunk (EVAL_EPISODES sampled
# episodes under the training pushes, seed 7). When that check passes (success rate >= 0.9, plus
# mean forward speed >= 2 m/s for forward and <= -2 m/s for backward, the speeds Patrol accepts
# on arrival), 100 fresh episodes (seed 100) decide, confirmed by CONFIRM_EPISODES more (seed 500:
# a pass near the line can be one lucky draw); if they pass too, the run gets REACHED and,
# for a library run, its latest.sbck, config.toml and progress.csv are copied to
# robots/<robot>/skills/<task>/ with reached.json (scripts/skill_reached.py: command, commit,
# seed, env steps, training wall-clock, machine, the 100-episode figures) and small initiation
# sets (collect_sets). The install is not committed by the script.
#
# Environment: SB (the skillbridge binary; default build/skillbridge), RUNS_DIR (default
# <repo>/runs), CHUNK (25), EVAL_EPISODES (30), CONFIRM_EPISODES (1000), WORKERS (2), ONLY (run
# names, space-separated).
# SB must simulate the tasks as the checkpoints were written: a resume replays each worker's
# episode in progress and refuses (train-skill exits non-zero, the driver stops and logs it)
# if the task version or the replayed observation differs.
set -uo pipefail
# the driver runs a snapshot of this file (below), so it is told where the repository is
root=${TRAIN_PRIMITIVES_ROOT:-$(cd "$(dirname "$0")/.." && pwd)}
SB=${SB:-$root/build/skillbridge}
RUNS_DIR=${RUNS_DIR:-$root/runs}
CHUNK=${CHUNK:-25}
EVAL_EPISODES=${EVAL_EPISODES:-30}
# episodes of the confirming draw (seed 500) after the 100 pass; 0 turns it off. 300 were too
# few: v3-walker-jump-push3 passed 0.92 of 100 and 0.927 of 300 at its fifth try, and gives
# 0.878 of 1000 other episodes
CONFIRM_EPISODES=${CONFIRM_EPISODES:-1000}
WORKERS=${WORKERS:-2}
# the training's niceness: 10 leaves the machine to interactive work; 0 puts training first
NICENESS=${NICENESS:-10}
# and the driver's session against the other sessions (autogroup scheduling; unset = 0)
AUTOGROUP_NICE=${AUTOGROUP_NICE:-}
driver_pid_file=$RUNS_DIR/primitives_driver.pid
driver_log=$RUNS_DIR/primitives_driver.log

# The library: one recipe per skill, under the current task versions (walker 3, jaco 2: the
# joint-space armature and soft limits). Columns: name task algo env-steps min-speed max-speed
# role settings init-from. role "skill" installs the run into robots/<robot>/skills/<task> when
# it reaches the criterion (and is skipped while a skill of the current task version is there);
# "reskill" does the same over an installed skill, to replace it with one trained further (it is
# skipped once the installed skill's reached.json names its run; give it no settings, so that
# its criterion and installed config are the reference's, or add "@ref"); "stage" is a step of a curriculum (it only records REACHED, and the
# next row starts from it); "stage:X" also ends, as DONE, once a 30-episode check's sampled
# success reaches X; "train" is a step that trains all its env steps whatever its checks say (they
# are logged in evals.jsonl, for the curve), records DONE, and the next row starts from it. A role with "@ref" (e.g. reskill@ref) trains on its settings but checks on
# the task's reference settings (eval --reference-task) and installs the skill without its
# task.* lines. settings: a train-skill --set list ("-" = none), e.g.
# seed=2,num_workers=4 or task.curb_height=0.05; init-from: a checkpoint, relative to the
# repository, whose policy starts the run ("-" = none): the skill of the previous task version
# (trained under the previous physics), or the previous stage.
# "PATH@logstd=V" also sets every log sigma of that policy to V (train-skill --init-logstd).
# walker-jump's curriculum raises the curb's half-height 0.05 -> 0.1 -> 0.15 (stopped at 7.6 M
# steps in session 5), then puts the reference's 0.4 m curb nearer the start (centre 3.5 +- 1 m
# instead of 7 +- 1.5 m: a jump attempt every ~150 steps instead of ~350) with the reference's
# batch of 4 x 10000 steps, and ends on the reference's reset distribution (docs/learning_results.md).
# jaco-pick's curriculum starts every episode part-way along the scripted pick (task.demo_start_*;
# docs/tasks_jaco.md): anywhere in its first 200 steps (stopped at 7.2 M, when the policy picked
# from starts at 110 steps and later but not from 60 or earlier), then from 60 steps on, then
# from anywhere again (stopped at 5 M: 0.5, and 0 of 12 from starts at 60 steps or earlier), then
# a reverse curriculum over the start window (75-130, 55-110, 30-90, 0-60 steps: the scripted
# travel ends at 60 and the insertion at 85), then half of the episodes, and ends on the
# reference's reset.
# The reverse curriculum's checks fell as the window moved back (0.87 at 75-130, 0.43-0.7 at
# 55-110, 0.17-0.3 at 30-90, 0.03-0.13 at 0-60), so jaco-catch's curriculum comes first and
# pick's last rows wait behind it: a second, finer reverse curriculum from the 75-130 stage
# (65-120, 58-115, 50-105, 40-95; each hands over at 0.85), then half of the episodes from
# starts anywhere, then the reference's reset. jaco-catch's is the same with the scripted catch
# (docs/tasks_jaco.md): starts anywhere in its first 80 steps (5 M: 0.2-0.47, and by start
# step 0 of 10 from 35 steps or earlier, 7-8 of 10 from 45 and 60, the box then in the hand),
# half of the episodes (stopped at 2 M: 0.07-0.23), a reverse curriculum over the window
# (35-70, 20-55, 0-40), half of the episodes again, then the reference's reset (reached 0.90 at
# 18.7 M). That skill catches no box of jaco-repetitive-catch, whose throws start from rest and
# fly ~0.2 m higher. Half such throws (task.still_throw_prob=0.5) from that skill alone did not
# teach them (runs/v2-jaco-catch-still-try1, stopped at 3.5 M: checks 0.57 -> 0.33, no still throw
# caught), so demonstration starts come back for both kinds of throw (the scripted catch holds
# 26 of 40 still throws; 8 M steps: none of the still throws caught from the reference's reset),
# then a reverse curriculum over the still throws' start window (35-70, 20-55, 0-40), half
# still throws alone, and a "reskill" row checks and installs the result on the reference's
# reset.
LIBRARY=(
  "v3-walker-forward walker-forward trpo 10000000 2 - skill - robots/walker2d/skills/walker-forward/latest.sbck"
  "v3-walker-backward walker-backward trpo 10000000 - -2 skill - robots/walker2d/skills/walker-backward/latest.sbck"
  "v3-walker-crawl walker-crawl trpo 10000000 - - skill - robots/walker2d/skills/walker-crawl/latest.sbck"
  "v3-walker-balance walker-balance trpo 40000000 - - skill - robots/walker2d/skills/walker-balance/latest.sbck"
  "v3-walker-jump-h05 walker-jump trpo 10000000 - - stage task.curb_height=0.05 -"
  "v3-walker-jump-h10 walker-jump trpo 10000000 - - stage task.curb_height=0.1 runs/v3-walker-jump-h05/latest.sbck"
  "v3-walker-jump-h15 walker-jump trpo 7000000 - - stage task.curb_height=0.15 runs/v3-walker-jump-h10/latest.sbck"
  "v3-walker-jump-near walker-jump trpo 15000000 - - stage task.curb_x=3.5,task.curb_randomness=1.0,num_workers=4 runs/v3-walker-jump-h15/latest.sbck"
  "v2-jaco-pick-demo-all jaco-pick trpo 7200000 - - stage task.demo_start_prob=1 -"
  "v2-jaco-pick-demo-60 jaco-pick trpo 6000000 - - stage task.demo_start_prob=1,task.demo_start_min_steps=60 runs/v2-jaco-pick-demo-all/latest.sbck"
  "v2-jaco-pick-demo-from0 jaco-pick trpo 5000000 - - stage task.demo_start_prob=1 runs/v2-jaco-pick-demo-60/latest.sbck"
  "v2-jaco-pick-rc75 jaco-pick trpo 3000000 - - stage:0.8 task.demo_start_prob=1,task.demo_start_min_steps=75,task.demo_start_max_steps=130 runs/v2-jaco-pick-demo-from0/latest.sbck"
  "v2-jaco-pick-rc55 jaco-pick trpo 3000000 - - stage:0.8 task.demo_start_prob=1,task.demo_start_min_steps=55,task.demo_start_max_steps=110 runs/v2-jaco-pick-rc75/latest.sbck"
  "v2-jaco-pick-rc30 jaco-pick trpo 3000000 - - stage:0.8 task.demo_start_prob=1,task.demo_start_min_steps=30,task.demo_start_max_steps=90 runs/v2-jaco-pick-rc55/latest.sbck"
  "v2-jaco-pick-rc0 jaco-pick trpo 3000000 - - stage:0.8 task.demo_start_prob=1,task.demo_start_min_steps=0,task.demo_start_max_steps=60 runs/v2-jaco-pick-rc30/latest.sbck"
  "v2-jaco-catch-demo-all jaco-catch trpo 5000000 - - stage:0.8 task.demo_start_prob=1 -"
  "v2-jaco-catch-demo-half jaco-catch trpo 2000000 - - stage:0.8 task.demo_start_prob=0.5 runs/v2-jaco-catch-demo-all/latest.sbck"
  "v2-jaco-catch-rc35 jaco-catch trpo 3000000 - - stage:0.8 task.demo_start_prob=1,task.demo_start_min_steps=35,task.demo_start_max_steps=70 runs/v2-jaco-catch-demo-all/latest.sbck"
  "v2-jaco-catch-rc20 jaco-catch trpo 3000000 - - stage:0.8 task.demo_start_prob=1,task.demo_start_min_steps=20,task.demo_start_max_steps=55 runs/v2-jaco-catch-rc35/latest.sbck"
  "v2-jaco-catch-rc0 jaco-catch trpo 3000000 - - stage:0.8 task.demo_start_prob=1,task.demo_start_min_steps=0,task.demo_start_max_steps=40 runs/v2-jaco-catch-rc20/latest.sbck"
  "v2-jaco-catch-half jaco-catch trpo 5000000 - - stage:0.8 task.demo_start_prob=0.5 runs/v2-jaco-catch-rc0/latest.sbck"
  "v2-jaco-catch jaco-catch trpo 30000000 - - skill - runs/v2-jaco-catch-half/latest.sbck"
  "v2-jaco-catch-still-demo jaco-catch trpo 8000000 - - stage:0.85 task.still_throw_prob=0.5,task.demo_start_prob=0.5 runs/v2-jaco-catch/latest.sbck"
  "v2-jaco-catch-still-rc35 jaco-catch trpo 3000000 - - stage:0.8 task.still_throw_prob=1,task.demo_start_prob=1,task.demo_start_min_steps=35,task.demo_start_max_steps=70 runs/v2-jaco-catch-still-demo/latest.sbck"
  "v2-jaco-catch-still-rc20 jaco-catch trpo 3000000 - - stage:0.8 task.still_throw_prob=1,task.demo_start_prob=1,task.demo_start_min_steps=20,task.demo_start_max_steps=55 runs/v2-jaco-catch-still-rc35/latest.sbck"
  "v2-jaco-pick-rc65 jaco-pick trpo 3000000 - - stage:0.85 task.demo_start_prob=1,task.demo_start_min_steps=65,task.demo_start_max_steps=120 runs/v2-jaco-pick-rc75/latest.sbck"
  "v2-jaco-pick-rc58 jaco-pick trpo 3000000 - - stage:0.85 task.demo_start_prob=1,task.demo_start_min_steps=58,task.demo_start_max_steps=115 runs/v2-jaco-pick-rc65/latest.sbck"
  "v2-jaco-pick-rc50 jaco-pick trpo 3000000 - - stage:0.85 task.demo_start_prob=1,task.demo_start_min_steps=50,task.demo_start_max_steps=105 runs/v2-jaco-pick-rc58/latest.sbck"
  "v2-jaco-pick-rc40 jaco-pick trpo 3000000 - - stage:0.85 task.demo_start_prob=1,task.demo_start_min_steps=40,task.demo_start_max_steps=95 runs/v2-jaco-pick-rc50/latest.sbck"
  "v2-jaco-catch-still-rc0 jaco-catch trpo 3000000 - - stage:0.8 task.still_throw_prob=1,task.demo_start_prob=1,task.demo_start_min_steps=0,task.demo_start_max_steps=40 runs/v2-jaco-catch-still-rc20/latest.sbck"
  "v2-jaco-catch-still2 jaco-catch trpo 8000000 - - stage:0.9 task.still_throw_prob=0.5 runs/v2-jaco-catch-still-rc0/latest.sbck"
  # no reskill row from still2: its policy catches 0.95 of the still throws and none of the
  # reference's (the still stages trained on still throws only; docs/learning_results.md)
  "v2-jaco-pick-demo-half jaco-pick trpo 5000000 - - stage task.demo_start_prob=0.5 runs/v2-jaco-pick-rc40/latest.sbck"
  "v2-jaco-pick jaco-pick trpo 20000000 - - skill - runs/v2-jaco-pick-demo-half/latest.sbck"
  # jaco-catch for both kinds of throw: the installed skill (reference's throws) and still2 (still
  # throws) distilled into one policy by DAgger (`bc --demo catch-experts`; the clone catches 0.86
  # and 0.91 of them with the mean action, 0.66 and 0.75 sampled), then TRPO on mixed throws, then
  # the reference's reset for the criterion (docs/learning_results.md, session 10)
  "v2-jaco-catch-mixed jaco-catch trpo 10000000 - - stage:0.9 task.still_throw_prob=0.5 runs/v2-jaco-catch-distill/clone.sbck"
  # no reskill row on the reference's reset: v2-jaco-catch-r3 (from mixed) forgot the still
  # throws within 1.5 M steps (0.94 -> 0.16) while its 100-episode checks stayed at 0.82-0.87;
  # mixed2 below goes on with mixed throws, and the skill is checked on the reference's reset
  # 30 M: checks 0.13-0.47 to 29 M, 0.57 at 30 M, still rising; extended to 60 M
  "v3-walker-jump walker-jump trpo 60000000 - - skill num_workers=4 runs/v3-walker-jump-near/latest.sbck"
  "v2-jaco-catch-mixed2 jaco-catch trpo 10000000 - - stage task.still_throw_prob=0.5 runs/v2-jaco-catch-mixed/latest.sbck"
  # mixed2 reached 0.94 of 100 mixed throws at 2.5 M, but 0.86 of the reference's (0.97 of
  # still ones): "both" weights the reference's throws more, checks on them (@ref) and replaces
  # the installed skill when they reach the criterion
  "v2-jaco-catch-both jaco-catch trpo 10000000 - - reskill@ref task.still_throw_prob=0.3 runs/v2-jaco-catch-mixed2/latest.sbck"
  # the skill catches 5 of 5 boxes of jaco-repetitive-catch when its arm is back at its start
  # pose at each throw, but only 0.20 of still throws whose box first hangs up to 49 steps, as
  # that task's next boxes do (scripts/jaco/catch_handover_probe.py; task.still_wait_max): learn
  # the wait on half the throws, then check and install on the reference's
  "v2-jaco-catch-wait jaco-catch trpo 10000000 - - stage:0.9 task.still_throw_prob=0.5,task.still_wait_max=49 runs/v2-jaco-catch-both/latest.sbck"
  "v2-jaco-catch-wait-ref jaco-catch trpo 5000000 - - reskill@ref task.still_throw_prob=0.5,task.still_wait_max=49 runs/v2-jaco-catch-wait/latest.sbck"
  # session 17: the installed skill (wait-ref, commit 3f2cda0) catches the first box of
  # jaco-repetitive-catch, which no transition precedes, in about 0.97 of episodes with its mean
  # action, and the paper's 4.97 needs about 0.995 (docs/results.md, session 17). The same
  # settings with half the TRPO step, from it: 0.5 M steps gave 0.996 of 500 still throws and 1
  # failed first box in 500 episodes of the complex task
  "v3-jaco-catch-fine jaco-catch trpo 10000000 - - reskill@ref task.still_throw_prob=0.5,task.still_wait_max=49,trpo.max_kl=0.005 robots/jaco/skills/jaco-catch/latest.sbck"
  # jump at 60 M: checks 0.30-0.70 from 31 M on (a plateau near 0.55); of 100 sampled episodes
  # 61 succeed and 37 end on a curb contact, 26 of them on the front face
  # (scripts/walker/jump_failures.py). A batch twice as large (W = 8) for a less noisy step:
  "v3-walker-jump-w8 walker-jump trpo 30000000 - - skill num_workers=8 runs/v3-walker-jump/latest.sbck"
  # w8 ended at 0.72 sampled (0.60 mean action) with its step size decayed to zero: a plateau of
  # the reference's 2 x 32 network? The skill distilled into 2 x 64 hidden units by DAgger (the
  # clone: 0.68 sampled, 0.69 mean action on 100 episodes of seed 100), then TRPO on it:
  #   skillbridge bc --task walker-jump --demo policy --teachers robots/walker2d/skills/walker-jump/latest.sbck \
  #     --episodes 200 --dagger-rounds 3 --dagger-episodes 100 --epochs 30 --logstd -1.46 \
  #     --set network.hidden_size=64 --out runs/v3-walker-jump-distill64/clone.sbck --eval-episodes 100 --eval-seed 100
  "v3-walker-jump-wide walker-jump trpo 30000000 - - skill num_workers=4,network.hidden_size=64 runs/v3-walker-jump-distill64/clone.sbck"
  # wide: 0.67 sampled, 0.755 mean action on 200 episodes of seed 100 at 30 M (no better than
  # 2 x 32 sampled). Where it fails is periodic in the curb's position: by 30 sampled episodes per
  # position (eval --set task.curb_x=X,task.curb_randomness=0) 0.8-0.87 at 5.8-5.9 and 7.2-7.4 m,
  # but 0.37-0.5 at 6.3-6.7 and 0.2-0.43 at 7.9-8.4 m, a stride apart: the approach does not
  # adjust its stride to the curb. Half the resets in those bands (task.curb_focus_*), checked and
  # installed on the reference's reset:
  "v3-walker-jump-focus walker-jump trpo 30000000 - - skill@ref num_workers=4,network.hidden_size=64,task.curb_focus_prob=0.5,task.curb_focus_x1=5.6,task.curb_focus_x2=6.55,task.curb_focus_x3=8.15 runs/v3-walker-jump-wide/latest.sbck"
  # focus at 30 M: 0.68 sampled, 0.73 mean action (300 episodes of seed 500, reference reset);
  # the bands rose to 0.43-0.7, the easy positions fell to 0.7-0.83 (scripts/walker/jump_by_curb.py).
  # The approach's stride must change 1-2 s (125-250 steps) before the curb, where gamma = 0.99
  # discounts the crash by 0.29-0.08: a longer horizon (0.995) for the credit of the approach
  "v3-walker-jump-horizon walker-jump trpo 20000000 - - skill@ref num_workers=4,network.hidden_size=64,gamma=0.995,task.curb_focus_prob=0.5,task.curb_focus_x1=5.6,task.curb_focus_x2=6.55,task.curb_focus_x3=8.15 runs/v3-walker-jump-focus/latest.sbck"
  # horizon at 20 M: 0.70 / 0.80 (300 episodes of seed 500), installed below the criterion. Its
  # weak curb positions (jump_by_curb.py) moved to 6.1-6.4 and 7.8-8.5 m: the bands re-centred
  # there, and twice the batch (W = 8, 80 000 steps per iteration) for a less noisy step at the
  # longer horizon. From the installed skill, since runs/ does not survive a new machine.
  # refocus at 30 M (session 15): 0.80 / 0.85 of 300 (seed 500), 0.92 / 0.95 without pushes; the
  # curb-position profile flat at 0.63-0.97. Installed below the criterion; its init-from was the
  # skill as of commit 48acf8f (git show 48acf8f:robots/walker2d/skills/walker-jump/latest.sbck).
  "v3-walker-jump-refocus walker-jump trpo 30000000 - - skill@ref num_workers=8,network.hidden_size=64,gamma=0.995,task.curb_focus_prob=0.5,task.curb_focus_x1=6.25,task.curb_focus_x2=7.95,task.curb_focus_x3=8.35 robots/walker2d/skills/walker-jump/latest.sbck"
  # refocus's success against the pushes' bound (300 episodes of seed 500, eval --set
  # task.apply_force=F): 0.92 at 0 N, 0.89-0.92 at 25-50, 0.86 at 75, 0.80 at the reference's 100,
  # 0.66 at 150. Pushes 40 % stronger than the reference's in training, checked on the reference's:
  "v3-walker-jump-push walker-jump trpo 24000000 - - skill@ref num_workers=8,network.hidden_size=64,gamma=0.995,task.curb_focus_prob=0.5,task.curb_focus_x1=6.25,task.curb_focus_x2=7.95,task.curb_focus_x3=8.35,task.apply_force=140 robots/walker2d/skills/walker-jump/latest.sbck"
  # push at 24 M (session 15): 0.88 / 0.91 of 100, 0.85 / 0.86 of 300 (seed 500). Installed below
  # the criterion; its init-from was the skill as of commit 3f8f278 (refocus).
  # push's success against the pushes' bound: 0.92 at 0 and 50 N, 0.85 at 100, 0.67 at 150. Stronger
  # training pushes again (170 N), from it:
  "v3-walker-jump-push2 walker-jump trpo 24000000 - - skill@ref num_workers=8,network.hidden_size=64,gamma=0.995,task.curb_focus_prob=0.5,task.curb_focus_x1=6.25,task.curb_focus_x2=7.95,task.curb_focus_x3=8.35,task.apply_force=170 robots/walker2d/skills/walker-jump/latest.sbck"
  # push2 passed the 100-episode check at 2 M (0.91 of seed 100) by luck: 0.81 of 300 of seeds 500 and
  # 700 (push: 0.85, 0.81). Not installed: the push skill stays (docs/learning_results.md).
  # Session 16: from push (commit 9b087be), the same 140 N pushes half again as often (0.3 per
  # step) and half the TRPO step (max_kl 0.005), to fine-tune rather than move:
  "v3-walker-jump-push3 walker-jump trpo 30000000 - - skill@ref num_workers=8,network.hidden_size=64,gamma=0.995,task.curb_focus_prob=0.5,task.curb_focus_x1=6.25,task.curb_focus_x2=7.95,task.curb_focus_x3=8.35,task.apply_force=140,task.prob_apply_force=0.3,trpo.max_kl=0.005 robots/walker2d/skills/walker-jump/latest.sbck"
  # push3 passed at 29.7 M (session 16): 0.92 of 100 (seed 100), 0.927 of the 300 confirming
  # (seed 500; 0.916 of 1000), but 0.884 and 0.872 of 500 each of seeds 700 and 900: 0.898 of
  # all 2100, at the line. Trained on, the same settings, from it (installed in commit fab9d5d):
  "v3-walker-jump-push4 walker-jump trpo 30000000 - - reskill@ref num_workers=8,network.hidden_size=64,gamma=0.995,task.curb_focus_prob=0.5,task.curb_focus_x1=6.25,task.curb_focus_x2=7.95,task.curb_focus_x3=8.35,task.apply_force=140,task.prob_apply_force=0.3,trpo.max_kl=0.005 robots/walker2d/skills/walker-jump/latest.sbck"
  # Session 26: a chain within the issue's 60 minutes (about 100 M env steps at W = 2). The jump
  # from walker-forward's policy (the curb inputs at zero weight), and in half of the resets
  # walker-forward runs first for 100-260 env steps, so that those episodes start at running
  # speed 0-4 m before the curb (skill starts, hrl/skill_starts.h): a jump attempt within
  # ~100 steps instead of ~350. The reference's batch (W = 4) and gamma 0.995. A curb half as
  # tall first, until a 30-episode check reaches 0.5; then the reference's, checked and
  # installed on the reference's reset.
  "v3-walker-jump-fs10 walker-jump trpo 15000000 - - stage:0.5 num_workers=4,gamma=0.995,task.curb_height=0.1,start.skills=walker-forward,start.prob=0.5,start.min_steps=100,start.max_steps=260 robots/walker2d/skills/walker-forward/latest.sbck"
  "v3-walker-jump-fs walker-jump trpo 85000000 - - reskill@ref num_workers=4,gamma=0.995,start.skills=walker-forward,start.prob=0.5,start.min_steps=100,start.max_steps=260 runs/v3-walker-jump-fs10/latest.sbck"
  # jaco-pick as a residual policy (network.base_controller, env/action_prior.h): the action is
  # the stateless scripted pick's (tasks/jaco_stateless_pick.h: 0.95 of 100 episodes with the
  # mean action) plus the network's Gaussian. Sampled at the default sigma = 1 it never picks
  # (0.18 at sigma = e^-3, 0.74 at e^-3.5, 0.95 at e^-4.5), so the run starts at e^-3.5 and TRPO
  # must make the sampled policy robust (docs/learning_results.md, session 12)
  "v2-jaco-pick-residual jaco-pick trpo 5000000 - - skill network.base_controller=stateless-pick,network.init_logstd=-3.5 -"
  # it passed at 2 M (0.92 of the 100 episodes of seed 100), but 500 episodes of seed 200 give
  # 0.854 and its training success stood at 0.81-0.89: more steps, checked and installed again
  "v2-jaco-pick-residual2 jaco-pick trpo 5000000 - - reskill network.base_controller=stateless-pick,network.init_logstd=-3.5 runs/v2-jaco-pick-residual/latest.sbck"
  # jaco-toss as a residual policy on the observation-only toss (tasks/jaco_stateless_toss.h:
  # 34 of 100 bc episodes as a controller; as the base of an untrained residual, 100 episodes of
  # seed 100: 0.16 with the mean action, 0.13 / 0.23 / 0.15 sampled at sigma = e^-3.5 / e^-4 /
  # e^-4.5: the apex window of +-0.1 m makes it fragile), so TRPO must make it robust first
  "v2-jaco-toss-residual jaco-toss trpo 8000000 - - skill network.base_controller=stateless-toss,network.init_logstd=-4 -"
  # it climbed to checks of 0.80-0.83 by 6.5-8 M steps (training success 0.72-0.80), still
  # rising at the budget's end: 8 M more from its checkpoint
  "v2-jaco-toss-residual2 jaco-toss trpo 8000000 - - skill network.base_controller=stateless-toss,network.init_logstd=-4 runs/v2-jaco-toss-residual/latest.sbck"
  "v2-jaco-toss-rc50 jaco-toss trpo 4000000 - - stage:0.8 task.demo_start_prob=1,task.demo_start_min_steps=50,task.demo_start_max_steps=70 -"
  "v2-jaco-toss-rc30 jaco-toss trpo 4000000 - - stage:0.8 task.demo_start_prob=1,task.demo_start_min_steps=30,task.demo_start_max_steps=60 runs/v2-jaco-toss-rc50/latest.sbck"
  "v2-jaco-toss-rc15 jaco-toss trpo 4000000 - - stage:0.8 task.demo_start_prob=1,task.demo_start_min_steps=15,task.demo_start_max_steps=45 runs/v2-jaco-toss-rc30/latest.sbck"
  "v2-jaco-toss-rc0 jaco-toss trpo 4000000 - - stage:0.8 task.demo_start_prob=1,task.demo_start_min_steps=0,task.demo_start_max_steps=30 runs/v2-jaco-toss-rc15/latest.sbck"
  "v2-jaco-toss-half jaco-toss trpo 5000000 - - stage:0.8 task.demo_start_prob=0.5 runs/v2-jaco-toss-rc0/latest.sbck"
  "v2-jaco-toss jaco-toss trpo 20000000 - - skill - runs/v2-jaco-toss-half/latest.sbck"
  # jaco-hit as a residual policy on the observation-only hit (tasks/jaco_stateless_hit.h: 29
  # of 100 bc episodes as a controller; as the base of an untrained residual, 100 episodes of
  # seed 100: 0.36 with the mean action, 0.28 / 0.33 / 0.37 sampled at sigma = e^-3 / e^-3.5 /
  # e^-4)
  "v2-jaco-hit-residual jaco-hit trpo 12000000 - - skill network.base_controller=stateless-hit,network.init_logstd=-3.5 -"
  # 100-episode checks 0.75 and 0.80 at 9.5 and 10.5 M (training success 0.86): 8 M more
  "v2-jaco-hit-residual2 jaco-hit trpo 8000000 - - skill network.base_controller=stateless-hit,network.init_logstd=-3.5 runs/v2-jaco-hit-residual/latest.sbck"
  "v2-jaco-hit-rc40 jaco-hit trpo 4000000 - - stage:0.8 task.demo_start_prob=1,task.demo_start_min_steps=40,task.demo_start_max_steps=60 -"
  "v2-jaco-hit-rc25 jaco-hit trpo 4000000 - - stage:0.8 task.demo_start_prob=1,task.demo_start_min_steps=25,task.demo_start_max_steps=50 runs/v2-jaco-hit-rc40/latest.sbck"
  "v2-jaco-hit-rc10 jaco-hit trpo 4000000 - - stage:0.8 task.demo_start_prob=1,task.demo_start_min_steps=10,task.demo_start_max_steps=35 runs/v2-jaco-hit-rc25/latest.sbck"
  "v2-jaco-hit-rc0 jaco-hit trpo 4000000 - - stage:0.8 task.demo_start_prob=1,task.demo_start_min_steps=0,task.demo_start_max_steps=20 runs/v2-jaco-hit-rc10/latest.sbck"
  "v2-jaco-hit-half jaco-hit trpo 5000000 - - stage:0.8 task.demo_start_prob=0.5 runs/v2-jaco-hit-rc0/latest.sbck"
  "v2-jaco-hit jaco-hit trpo 20000000 - - skill - runs/v2-jaco-hit-half/latest.sbck"
  # session 18: pick, toss and hit passed their 100 episodes (0.92-0.93) but not larger draws
  # (0.87 of 500), and TRPO had left their log sigma where it began (-3.5, -4, -3.5). toss's mean
  # action succeeds in 0.995 of 200 episodes of seed 700 against 0.88 sampled, and the same
  # policy with sigma = e^-4.5 samples 0.975 (0.985 at e^-5): a warm start with the narrower
  # Gaussian and half the TRPO step. pick's and hit's mean actions are the limit (0.865 and 0.93;
  # sampled at e^-4.5: 0.88, 0.90), so they train on from a slightly narrower one.
  "v3-jaco-toss-narrow jaco-toss trpo 4000000 - - reskill network.base_controller=stateless-toss,network.init_logstd=-4,trpo.max_kl=0.005 robots/jaco/skills/jaco-toss/latest.sbck@logstd=-4.5"
  "v3-jaco-hit-narrow jaco-hit trpo 6000000 - - reskill network.base_controller=stateless-hit,network.init_logstd=-3.5,trpo.max_kl=0.005 robots/jaco/skills/jaco-hit/latest.sbck@logstd=-4"
  "v3-jaco-pick-narrow jaco-pick trpo 6000000 - - reskill network.base_controller=stateless-pick,network.init_logstd=-3.5,trpo.max_kl=0.005 robots/jaco/skills/jaco-pick/latest.sbck@logstd=-4"
  # pick-narrow's failures: it picks 2 of the 15 boxes in 300 resets that the reset's 10
  # random-action steps moved or turned, and 266 of the 285 others (mean action,
  # scripts/jaco/pick_reset_disturbance.py); with task.random_steps=0 it picks 0.997 of 300.
  # Those steps disturb the box in about 5 % of resets here and in MuJoCo on jaco_pick.xml
  # alike (scripts/jaco/pick_reset_mujoco.cc), so the skill must learn them: half of
  # the training's resets redrawn until the box is disturbed (task.disturbed_start_prob),
  # checked and installed on the reference's resets
  "v3-jaco-pick-disturbed jaco-pick trpo 10000000 - - reskill@ref network.base_controller=stateless-pick,network.init_logstd=-3.5,task.disturbed_start_prob=0.5 robots/jaco/skills/jaco-pick/latest.sbck"
  # session 19: the base alone now picks more often than any trained residual. Under the current
  # physics the stateless pick picks 0.933 of 1000 bc episodes, and an untrained (zero) residual
  # sampled at e^-5 / e^-4.5 picks 0.934 / 0.932 of 1000 (seed 500), in 169 steps on average;
  # the installed skill picks faster (147 steps, return 161 against 144) but less often (0.885):
  # TRPO on the reference's reward, whose success bonus is 200 - t, traded reliability for speed.
  # So the residual starts again from zero at e^-4.5, with a fifth of the TRPO step:
  "v3-jaco-pick-zero jaco-pick trpo 4000000 - - reskill network.base_controller=stateless-pick,network.pi_out_normc=0,network.init_logstd=-4.5,trpo.max_kl=0.002 -"
  # pick-zero's failures are mostly boxes the reset's random steps knocked: they come to rest
  # within 40-120 steps, on a side in about half, and the arm never picks them
  # (pick_reset_disturbance.py --trace). The stateless pick now reads the cube's yaw from its
  # level axis once the x axis is tipped (yaw_from_level_axis): as a controller it picks 0.946 of
  # 1000 bc episodes, from 0.933, and upright cubes keep their bits. The same residual from zero
  # on it:
  "v3-jaco-pick-level jaco-pick trpo 4000000 - - reskill network.base_controller=stateless-pick,network.pi_out_normc=0,network.init_logstd=-4.5,trpo.max_kl=0.002 -"
  # hit-narrow's mean action hits 0.932 of 1000 (seed 500) against 0.907 sampled at e^-4; with
  # every log sigma at -5 / -6 it samples 0.913 / 0.928: the noise, not the mean, holds it on
  # the line. Inside the complex tasks the primitives act with their mean anyway. So a warm
  # start at e^-6 with a fifth of the TRPO step, checked and installed as ever:
  "v3-jaco-hit-sharp jaco-hit trpo 1000000 - - reskill network.base_controller=stateless-hit,network.init_logstd=-3.5,trpo.max_kl=0.002 robots/jaco/skills/jaco-hit/latest.sbck@logstd=-6"
  # jaco-catch likewise: 0.908 of 500 sampled (seed 300), 0.960 with the mean action, and with
  # every log sigma at -2 / -3 / -4 it samples 0.932 / 0.966 / 0.968. A warm start at e^-3 with
  # a fifth of the TRPO step on the reference's throws:
  "v3-jaco-catch-sharp jaco-catch trpo 1000000 - - reskill trpo.max_kl=0.002 robots/jaco/skills/jaco-catch/latest.sbck@logstd=-3"
  # catch-sharp passed (0.95 of 100, 0.962 of 1000) but its 0.5 M steps moved the mean: with
  # it, the catch17 tp-dense runs score 4.94 / 4.92 / 4.82 (from 5.00 / 4.88 / 4.94) and no-tp
  # 1.48 (from 1.64). Not installed. The mean is what the complex tasks use, so the Gaussian
  # narrows to e^-4 under a trust region too small to move the mean (max_kl 1e-5: at most about
  # 1e-4 per iteration):
  "v3-jaco-catch-sigma jaco-catch trpo 500000 - - reskill trpo.max_kl=0.00001 robots/jaco/skills/jaco-catch/latest.sbck@logstd=-4"
  # walker-balance for walker-patrol's hand-overs: the transitions hand the walker to balance at
  # |x velocity| 2-4 m/s (the seed-1 patrol run: all 151 of them above 2, balance holding 0.74;
  # seed 3's, 0.93), where the skill, from the task's standing start plus U(+-3) m/s, succeeds
  # (1000 steps under the pushes) in 0.53 of 60 episodes (0.87 without). A stage on moving
  # starts (task.start_speed, U(+-4)) until a 30-episode check holds 0.85 of them, then the
  # reference's check and install:
  "v3-walker-balance-moving walker-balance trpo 10000000 - - stage:0.85 task.start_speed=4 robots/walker2d/skills/walker-balance/latest.sbck"
  # it did not get there: its 30-episode checks on moving starts stayed at 0.57-0.83 over the
  # 10 M steps (306 s); 100 episodes of seed 300 at U(+-3): 0.65 against 0.61 before (0.92 and
  # 0.88 on the reference's starts). With it, the three patrol-24m tp-dense runs score 2.40,
  # 2.06 and 4.18 (eval --skills; from 2.84, 2.26, 4.28). A kick to a standing walker is not the
  # running state that patrol hands over, so no reference check and install row follows.
  # On the reference's criterion, though, it is the better balance: 0.896 of 500 (seed 500)
  # against the shipped skill's 0.860 (mean actions: 0.896 and 0.872), so the pushes, not the
  # sampling, fell it. Patrol on it (patrol19): tp-dense 3.95 over three seeds, against 3.13.
  # It trains on from there, on the reference's task, with half the TRPO step:
  "v3-walker-balance-firm walker-balance trpo 20000000 - - reskill trpo.max_kl=0.005 runs/v3-walker-balance-moving/latest.sbck"
  # installed at 4 M (0.91 of 100, 0.907 of 1000), but patrol on it scores less than on the
  # moving-start stage (tp-dense seed 1: 2.40, against 3.86; the stage's transitions with it:
  # 3.08): it lost some of the moving take-over. So the stage also trains on, on its moving
  # starts at half the TRPO step, for a candidate that keeps both:
  "v3-walker-balance-moving2 walker-balance trpo 10000000 - - stage task.start_speed=4,trpo.max_kl=0.005 runs/v3-walker-balance-moving/latest.sbck"
  # it does: 0.937 of 1000 on the reference's task (seed 500; firm: 0.907), and the stage's
  # patrol transitions score 3.58 / 3.26 / 3.54 with it (firm: 3.08 / 3.14 / 2.44; the stage
  # itself: 3.86 / 4.24 / 3.76). Checked and installed on the reference's task:
  "v3-walker-balance-moving3 walker-balance trpo 2000000 - - reskill@ref task.start_speed=4,trpo.max_kl=0.005 runs/v3-walker-balance-moving2/latest.sbck"
  # jaco-catch within the budget: its distillation and curricula took 2.7 h before session 17.
  # The observation-only catch (stateless-catch, tasks/jaco_stateless_catch.h) alone catches
  # 0.93 of 1000 reference throws and every still throw; jaco-pick's recipe of session 19 on it
  # (a residual from zero at log sigma -4.5, a fifth of the TRPO step). It passed at its first
  # check (0.5 M steps, 67 s: 0.90 of 100, 0.917 of 1000) and was taken out again: with it,
  # repetitive catching's session-17 tp-dense runs score 3.58 / 3.78 / 3.64 (from 5.00 / 4.98 /
  # 4.88; their transitions hand over to the shipped catch) and no-tp 4.04 (from 1.65). So it
  # is a stage, not installed; shipping it means retraining that task's cells:
  "v3-jaco-catch-residual jaco-catch trpo 4000000 - - stage network.base_controller=stateless-catch,network.pi_out_normc=0,network.init_logstd=-4.5,trpo.max_kl=0.002 -"
  # (session 21) that residual trains on for its whole budget, whatever the checks say, to see
  # how far above the line the recipe gets within the hour (the shipped catch: 0.971 of 1000):
  # it did not move: training success 0.92 from 0.5 M to 3.7 M (stopped there); at a fifth of
  # the TRPO step and sigma e^-4.5 the residual stays the base. A residual from zero at the
  # default step and sigma e^-3.5, as the toss and hit residuals learned (session 13):
  "v3-jaco-catch-residual-long jaco-catch trpo 6000000 - - train network.base_controller=stateless-catch,network.pi_out_normc=0,network.init_logstd=-4.5,trpo.max_kl=0.002 runs/v3-jaco-catch-residual/latest.sbck"
  "v3-jaco-catch-residual-wide jaco-catch trpo 8000000 - - train network.base_controller=stateless-catch,network.pi_out_normc=0,network.init_logstd=-3.5 -"
  # it learns: training success 0.91 -> 0.97 over the 8 M; then 0.97 of 100 (seed 100), 0.956 of
  # 1000 (seed 500), 0.987 of 300 still throws (seed 7); 3710 s beside two sweeps and a CI run
  # (7.4 k env steps/s alone: about 18 min). A candidate for scripts/sweeps/jaco_catch_session21.toml;
  # repetitive catching on it: no-tp 4.62, tp-dense seed 1 4.64 (the shipped catch: 5.00), since
  # it catches 0.96-0.98 of the boxes handed to it; so it is not installed
  # (scripts/train_primitives.sh install v3-jaco-catch-residual-wide would install it)
  # (session 22) it was still rising (0.005 per million steps): the same recipe trained on for
  # 16 M more, to see whether it reaches the shipped catch's 0.97-0.99 per handed box:
  "v3-jaco-catch-residual-wide2 jaco-catch trpo 16000000 - - train network.base_controller=stateless-catch,network.pi_out_normc=0,network.init_logstd=-3.5 runs/v3-jaco-catch-residual-wide/latest.sbck"
  # (stopped at 8.24 M: training success flat at 0.96 from 2 M on, and its mean action caught
  # 0.82 of still throws after hangs, from wide's 0.95)
  # and, from the same 8 M, on half still throws with hangs of 0-49 steps, as the shipped catch
  # learned them (repetitive catching throws every box after the first from rest, after a
  # hang): wide catches 0.96-0.98 of the boxes handed to it there, where 0.99 is needed.
  # Checked and installed on the reference's task (@ref; its training checks, before the @ref
  # was added, ran on its own settings: the role decides the checks, not the training)
  "v3-jaco-catch-residual-still jaco-catch trpo 12000000 - - train@ref network.base_controller=stateless-catch,network.pi_out_normc=0,network.init_logstd=-3.5,task.still_throw_prob=0.5,task.still_wait_max=49 runs/v3-jaco-catch-residual-wide/latest.sbck"
  # installed (session 22): 0.96 of 100, 0.963 of 1000 on the reference's throws, 0.984 of 500
  # still throws after hangs (mean action); wide alone 1003 s, this row 1717 s: 45 min in all.
  # Repetitive catching on it: no-tp 4.86, tp-dense seed 1 5.00
)

# The comparisons of docs/learning_results.md (walker tasks v2, jaco v1: their binaries are
# pinned in runs/bin/; run them with ONLY=). Columns: name task algo env-steps min-speed
# max-speed role [settings]
# (the seed is 1 unless the settings give another: --set overrides --seed)
# (speeds in m/s, "-" = no speed criterion; role "skill" installed a reached run, "compare" only
# records REACHED: a learning-speed comparison must not replace the skill)
COMPARISONS=(
  "walker-forward-trpo walker-forward trpo 10000000 2 - skill"
  "walker-backward-trpo walker-backward trpo 10000000 - -2 skill"
  "walker-balance-trpo walker-balance trpo 10000000 - - skill"
  "walker-forward-ppo walker-forward ppo 10000000 2 - compare"
  "walker-forward-ppo-lr3e-4 walker-forward ppo 10000000 2 - compare ppo.learning_rate=3e-4"
  "walker-forward-trpo-s2 walker-forward trpo 10000000 2 - compare seed=2"
  "walker-forward-trpo-s3 walker-forward trpo 10000000 2 - compare seed=3"
  "walker-forward-ppo-lr3e-4-s2 walker-forward ppo 10000000 2 - compare ppo.learning_rate=3e-4,seed=2"
  "walker-forward-ppo-lr3e-4-s3 walker-forward ppo 10000000 2 - compare ppo.learning_rate=3e-4,seed=3"
  "walker-forward-trpo-kernels walker-forward trpo 10000000 2 - compare"
  "walker-forward-ppo-lr3e-4-kernels walker-forward ppo 10000000 2 - compare ppo.learning_rate=3e-4"
  "walker-forward-trpo-kernels-s2 walker-forward trpo 10000000 2 - compare seed=2"
  "walker-forward-ppo-lr3e-4-kernels-s2 walker-forward ppo 10000000 2 - compare ppo.learning_rate=3e-4,seed=2"
  "walker-forward-trpo-kernels-s3 walker-forward trpo 10000000 2 - compare seed=3"
  "walker-forward-ppo-lr3e-4-kernels-s3 walker-forward ppo 10000000 2 - compare ppo.learning_rate=3e-4,seed=3"
  "walker-forward-trpo-s4 walker-forward trpo 10000000 2 - compare seed=4"
  "walker-forward-trpo-s5 walker-forward trpo 10000000 2 - compare seed=5"
  "walker-forward-trpo-kernels-s4 walker-forward trpo 10000000 2 - compare seed=4"
  "walker-forward-trpo-kernels-s5 walker-forward trpo 10000000 2 - compare seed=5"
  "walker-forward-trpo-s6 walker-forward trpo 10000000 2 - compare seed=6"
  "walker-forward-trpo-s7 walker-forward trpo 10000000 2 - compare seed=7"
  "walker-forward-trpo-kernels-s6 walker-forward trpo 10000000 2 - compare seed=6"
  "walker-forward-trpo-kernels-s7 walker-forward trpo 10000000 2 - compare seed=7"
  "walker-forward-trpo-w4-kernels walker-forward trpo 10000000 2 - compare num_workers=4"
  "walker-forward-trpo-w4-kernels-s2 walker-forward trpo 10000000 2 - compare num_workers=4,seed=2"
  "walker-forward-trpo-w4-kernels-s3 walker-forward trpo 10000000 2 - compare num_workers=4,seed=3"
  "walker-jump-trpo walker-jump trpo 20000000 - - skill"
  "walker-jump-trpo-w4 walker-jump trpo 100000000 - - skill num_workers=4"
  "walker-crawl-trpo walker-crawl trpo 10000000 - - skill"
  "walker-balance-ppo-lr3e-4 walker-balance ppo 30000000 - - compare ppo.learning_rate=3e-4"
  "jaco-pick-trpo jaco-pick trpo 10000000 - - skill"
  "jaco-catch-trpo jaco-catch trpo 10000000 - - skill"
  "jaco-toss-trpo jaco-toss trpo 10000000 - - skill"
  "jaco-hit-trpo jaco-hit trpo 10000000 - - skill"
  # the learning-speed comparison again under the current physics (walker v3), from scratch:
  # both algorithms, three seeds (session 17; run with CONFIRM_EPISODES=0, the rule the v2 rows
  # above were measured with)
  "v3-walker-forward-trpo walker-forward trpo 10000000 2 - compare"
  "v3-walker-forward-trpo-s2 walker-forward trpo 10000000 2 - compare seed=2"
  "v3-walker-forward-trpo-s3 walker-forward trpo 10000000 2 - compare seed=3"
  "v3-walker-forward-ppo-lr3e-4 walker-forward ppo 10000000 2 - compare ppo.learning_rate=3e-4"
  "v3-walker-forward-ppo-lr3e-4-s2 walker-forward ppo 10000000 2 - compare ppo.learning_rate=3e-4,seed=2"
  "v3-walker-forward-ppo-lr3e-4-s3 walker-forward ppo 10000000 2 - compare ppo.learning_rate=3e-4,seed=3"
)

alive() { [[ -f $1 ]] && kill -0 "$(cat "$1")" 2>/dev/null; }

log() { echo "$(date '+%F %T') $*"; }

# Prints "ok" if the eval JSON on stdin meets the criterion (success >= 0.9, speed bounds).
criterion() {
  python3 -c '
import json, sys
e = json.loads(sys.stdin.read()); lo, hi = sys.argv[1], sys.argv[2]
ok = e["success_rate"] >= 0.9
v = e.get("mean_forward_speed")
if lo != "-": ok = ok and v is not None and v >= float(lo)
if hi != "-": ok = ok and v is not None and v <= float(hi)
print("ok" if ok else "no")' "$1" "$2"
}

# The version of a registered task (skillbridge tasks --json).
task_version() {
  "$SB" tasks --json | python3 -c '
import json, sys
for t in json.load(sys.stdin):
    if t["name"] == sys.argv[1]: print(t["version"])' "$1"
}

robot_of() { [[ $1 == jaco-* ]] && echo jaco || echo walker2d; }

# A skill whose reached.json is for the task's current version needs no training.
skill_current() {
  local task=$1 file
  file=$root/robots/$(robot_of "$task")/skills/$task/reached.json
  [[ -f $file ]] || return 1
  [[ $(python3 -c 'import json,sys; print(json.load(open(sys.argv[1])).get("task_version", 0))' "$file") == "$(task_version "$task")" ]]
}

# Whether the installed skill of this task (current version) was trained by run NAME: its
# reached.json's command names runs/NAME.
installed_by() {
  local task=$1 name=$2 file
  skill_current "$task" || return 1
  file=$root/robots/$(robot_of "$task")/skills/$task/reached.json
  python3 -c 'import json,sys; sys.exit(" --run runs/%s " % sys.argv[2] not in json.load(open(sys.argv[1]))["command"] + " ")' "$file" "$name"
}

# The train-skill arguments of an init-from column: "PATH" or "PATH@logstd=V" (one per line).
warm_start_args() {
  local init=$1
  [[ $init == - ]] && return 0
  printf '%s\n' --init-from "${init%%@*}"
  if [[ $init == *@logstd=* ]]; then printf '%s\n' --init-logstd "${init##*@logstd=}"; fi
}

# The train-skill command a run is trained with, as reached.json records it.
run_command() {
  local name=$1 task=$2 algo=$3 steps=$4 settings=$5 init=$6
  local command="skillbridge train-skill --task $task --algo $algo --steps $steps --workers $WORKERS --seed 1 --run runs/$name --checkpoint-every 5"
  [[ $settings != - ]] && command+=" --set $settings"
  [[ $init != - ]] && command+=" $(warm_start_args "$init" | tr '\n' ' ' | sed 's/ $//')"
  echo "$command (in chunks: --max-iterations $CHUNK --resume; scripts/train_primitives.sh)"
}

# Copies a run's checkpoint, config and progress into robots/<robot>/skills/<task>/ with
# reached.json or not_reached.json (RECORD) from the 100-episode evaluations, then collects its
# initiation sets. Everything is put together in a staging directory beside the skill's, which
# then replaces it: a failure anywhere (logged; returns 1) leaves the installed skill as it was.
install_skill() {
  local name=$1 task=$2 algo=$3 steps=$4 settings=$5 init=$6 record=$7 full=$8 full_det=$9
  local note=${10:-} reference=${11:-} confirm=${12:-}
  local dir=$RUNS_DIR/$name skill
  skill=$root/robots/$(robot_of "$task")/skills/$task
  local staging=$skill.installing
  local seed=1
  [[ $settings =~ (^|,)seed=([0-9]+) ]] && seed=${BASH_REMATCH[2]}
  rm -rf "$staging"
  mkdir -p "$staging" || { log "$name: cannot create $staging"; return 1; }
  if [[ -n $reference ]]; then
    # checked on the reference's settings: the skill runs under them (its task.* lines go; the
    # command in reached.json keeps the training's --set)
    note+=" (trained on those settings; checked and installed on the task's reference settings: eval --reference-task)"
  fi
  if ! { cp "$dir/latest.sbck" "$dir/progress.csv" "$staging/" &&
    if [[ -n $reference ]]; then grep -v '^task\.' "$dir/config.toml" >"$staging/config.toml"
    else cp "$dir/config.toml" "$staging/"; fi &&
    SB_BINARY=$SB python3 "$root/scripts/skill_reached.py" "$staging/$record" "$dir" "$task" \
      "$(task_version "$task")" "$algo" "$seed" "$settings" "${init%%@*}" \
      "$(run_command "$name" "$task" "$algo" "$steps" "$settings" "$init")$note" "$full" "$full_det" \
      "$confirm" 2>>"$dir/train.log" &&
    collect_sets "$name" "$task" "$dir" "$staging" "$reference"; }; then
    log "$name: installing into ${skill#"$root"/} failed (see $dir/train.log); the installed skill is unchanged"
    rm -rf "$staging"
    return 1
  fi
  rm -rf "$skill.replaced"
  if [[ -d $skill ]]; then mv "$skill" "$skill.replaced" || return 1; fi
  mv "$staging" "$skill" && rm -rf "$skill.replaced"
}

# After a passing check of run $1 (directory $2, criterion speeds $3 $4, at $5 env steps; the
# rest: eval's check arguments): 100 fresh episodes (seed 100), and if they pass, CONFIRM_EPISODES
# more (seed 500), each logged and appended to evals.jsonl. Returns 0 if every draw passes. Sets
# full_json, full_det and confirm_json (empty when the 100 failed or no confirmation ran).
decide_pass() {
  local name=$1 dir=$2 lo=$3 hi=$4 env_steps=$5
  shift 5
  confirm_json=""
  full_json=$(nice -n "$NICENESS" "$SB" eval --run "$dir" --episodes 100 --seed 100 --json "$@") || return 2
  full_det=$(nice -n "$NICENESS" "$SB" eval --run "$dir" --episodes 100 --seed 100 --deterministic --json "$@") || return 2
  echo "{\"env_steps\": $env_steps, \"eval100\": $full_json, \"eval100_deterministic\": $full_det}" >>"$dir/evals.jsonl"
  log "$name: 100 episodes at $env_steps env steps: $full_json"
  [[ $(criterion "$lo" "$hi" <<<"$full_json") == ok ]] || return 1
  [[ $CONFIRM_EPISODES -gt 0 ]] || return 0
  # the driver looks after every chunk, so a skill near the line passes 100 episodes by the luck
  # of one draw sooner or later (v3-walker-jump-push2: 0.91 of 100, 0.81 of 600 more); a second,
  # larger draw of other episodes must pass as well
  confirm_json=$(nice -n "$NICENESS" "$SB" eval --run "$dir" --episodes "$CONFIRM_EPISODES" --seed 500 --json "$@") || return 2
  echo "{\"env_steps\": $env_steps, \"eval_confirm\": $confirm_json}" >>"$dir/evals.jsonl"
  log "$name: $CONFIRM_EPISODES confirming episodes (seed 500) at $env_steps env steps: $confirm_json"
  [[ $(criterion "$lo" "$hi" <<<"$confirm_json") == ok ]]
}

mark_reached() {
  local wall
  wall=$(tail -n 1 "$1/progress.csv" | cut -d, -f3)
  echo "{\"env_steps\": $2, \"train_wall_s\": $wall}" >"$1/REACHED"
}

# REACHED, then the install with decide_pass's draws; a failed install takes REACHED back, so
# that the next start trains on and tries again.
reach_and_install() {
  local name=$1 task=$2 algo=$3 steps=$4 settings=$5 init=$6 env_steps=$7 reference=$8
  local dir=$RUNS_DIR/$name
  mark_reached "$dir" "$env_steps"
  install_skill "$name" "$task" "$algo" "$steps" "$settings" "$init" reached.json \
    "$full_json" "$full_det" "" "$reference" "$confirm_json" || { rm -f "$dir/REACHED"; return 1; }
}

# train_one name task algo steps lo hi role settings init_from
train_one() {
  local name=$1 task=$2 algo=$3 steps=$4 lo=$5 hi=$6 role=$7 settings=${8:--} init=${9:--}
  local dir=$RUNS_DIR/$name
  local set_args=() check_args=()
  [[ $settings != - ]] && set_args=(--set "$settings")
  # "@ref": trained on its settings, checked (and installed) on the task's reference settings
  if [[ $role == *@ref ]]; then
    check_args=(--reference-task)
    role=${role%@ref}
  fi
  [[ -f $dir/REACHED ]] && return 0
  if [[ $role == skill ]] && skill_current "$task"; then
    log "$name: robots/$(robot_of "$task")/skills/$task is current; skipped"
    return 0
  fi
  if [[ $role == reskill ]] && installed_by "$task" "$name"; then
    log "$name: robots/$(robot_of "$task")/skills/$task was installed by this row; skipped"
    return 0
  fi
  # a run that used up its steps is done unless its table now gives it more (TRPO runs extend)
  [[ -f $dir/DONE && $(cut -d' ' -f1 "$dir/DONE") == "steps=$steps" ]] && return 0
  rm -f "$dir/DONE"
  mkdir -p "$dir"
  while true; do
    local resume=() init_args=()
    if [[ -f $dir/config.toml ]]; then
      resume=(--resume)
    elif [[ $init != - ]]; then
      mapfile -t init_args < <(warm_start_args "$init")  # relative: config.toml records it as given
    fi
    nice -n "$NICENESS" "$SB" train-skill --task "$task" --algo "$algo" --steps "$steps" \
      --workers "$WORKERS" --seed 1 --run "$dir" --checkpoint-every 5 \
      --max-iterations "$CHUNK" --json "${resume[@]}" "${init_args[@]}" "${set_args[@]}" \
      >>"$dir/chunks.jsonl" 2>>"$dir/train.log" &
    local child=$!
    echo "$child" >"$dir/pid"
    wait "$child"
    local rc=$?
    rm -f "$dir/pid"
    if [[ $rc -ne 0 ]]; then
      [[ -f $RUNS_DIR/STOP ]] && return 1
      log "$name: train-skill exited with $rc (see $dir/train.log); going on with the next run"
      return 2
    fi
    [[ -f $RUNS_DIR/STOP ]] && return 1
    local last ran
    last=$(tail -n 1 "$dir/chunks.jsonl")
    ran=$(python3 -c 'import json,sys; d=json.loads(sys.argv[1]); print(d["iterations_this_call"], d["env_steps"], d["stopped_by_signal"])' "$last")
    read -r iters env_steps stopped <<<"$ran"
    [[ $stopped == True ]] && return 1
    local eval_json det_json
    eval_json=$(nice -n "$NICENESS" "$SB" eval --run "$dir" --episodes "$EVAL_EPISODES" --seed 7 --json "${check_args[@]}")
    # the mean action as well (not the criterion, which samples as the skill will in HRL):
    # learning-speed comparisons report both
    det_json=$(nice -n "$NICENESS" "$SB" eval --run "$dir" --episodes "$EVAL_EPISODES" --seed 7 --deterministic --json "${check_args[@]}")
    local own=""
    if [[ ${#check_args[@]} -gt 0 ]]; then
      own=", \"eval_training_settings\": $(nice -n "$NICENESS" "$SB" eval --run "$dir" --episodes "$EVAL_EPISODES" --seed 7 --json)"
    fi
    echo "{\"env_steps\": $env_steps, \"eval\": $eval_json, \"eval_deterministic\": $det_json$own}" >>"$dir/evals.jsonl"
    log "$name: $env_steps env steps: $eval_json"
    # a curriculum stage "stage:X" hands over to the next row once its 30-episode check reaches X
    if [[ $role =~ ^stage:([0-9.]+)$ ]] &&
      python3 -c 'import json,sys; sys.exit(json.loads(sys.argv[1])["success_rate"] < float(sys.argv[2]))' \
        "$eval_json" "${BASH_REMATCH[1]}"; then
      echo "steps=$steps advanced at $env_steps env steps, the 30-episode check at or above ${BASH_REMATCH[1]}" >"$dir/DONE"
      log "$name: stage check reached ${BASH_REMATCH[1]} at $env_steps env steps; the next row starts from it"
      return 0
    fi
    if [[ $role != train && $(criterion "$lo" "$hi" <<<"$eval_json") == ok ]]; then
      # the check passed: 100 fresh episodes decide, then a confirming draw
      if decide_pass "$name" "$dir" "$lo" "$hi" "$env_steps" "${check_args[@]}"; then
        if [[ $role != skill && $role != reskill ]]; then
          mark_reached "$dir" "$env_steps"
          log "$name: criterion reached at $env_steps env steps (comparison run: not installed)"
          return 0
        fi
        log "$name: criterion reached at $env_steps env steps; installing it"
        reach_and_install "$name" "$task" "$algo" "$steps" "$settings" "$init" "$env_steps" \
          "${check_args[*]}" || return 1
        return 0
      fi
      [[ -n $confirm_json ]] && log "$name: passed the 100 episodes but not the confirmation; training on"
    fi
    if [[ $iters -eq 0 && $role == train ]]; then
      echo "steps=$steps trained (role train: its checks decide nothing)" >"$dir/DONE"
      log "$name: trained all its steps; the next row starts from it"
      return 0
    fi
    if [[ $iters -eq 0 ]]; then
      echo "steps=$steps used up without reaching the criterion" >"$dir/DONE"
      log "$name: finished its steps without reaching the criterion"
      return 0
    fi
  done
}

# Initiation sets of a reached skill: a small one next to the committed skill (as many episodes
# as keep the file under ~900 kB at the default portion and full-length episodes) and the
# reference's 1000 episodes in the run directory (not committed).
collect_sets() {
  local name=$1 task=$2 dir=$3 skill=$4 reference=${5:-}
  local small
  small=$(python3 -c '
import sys
# task: (default portion, obs_dim, max_episode_steps)
size = {"walker-forward": (0.2, 26, 1000), "walker-backward": (0.2, 26, 1000),
        "walker-balance": (1.0, 26, 1000), "walker-jump": (0.4, 28, 1000),
        "walker-crawl": (0.1, 26, 1000), "jaco-pick": (0.3, 49, 200),
        "jaco-catch": (0.25, 49, 200), "jaco-toss": (0.1, 39, 200), "jaco-hit": (0.6, 39, 200)}
portion, obs_dim, length = size.get(sys.argv[1], (1.0, 49, 1000))
print(max(1, int(900000 / (portion * length * obs_dim * 4))))' "$task")
  # a skill checked on the reference's settings but trained on others (@ref): its initiation set
  # is drawn from the training's settings, as the paper samples initiation sets while training
  # the primitive (appendix B.2), so it holds the states the skill learned to start from
  local from=$skill
  [[ -n $reference ]] && from=$dir
  nice -n "$NICENESS" "$SB" collect --run "$from" --out "$skill/initiation_set.sbis" --episodes "$small" --seed 11 --json >>"$dir/collect.jsonl" 2>>"$dir/train.log" ||
    return 1
  log "$name: small initiation set: $(tail -n 1 "$dir/collect.jsonl")"
  # the run's own larger set (docs/learning_results.md); the skill does not need it
  if nice -n "$NICENESS" "$SB" collect --run "$dir" --episodes 1000 --seed 1 --json >>"$dir/collect.jsonl" 2>>"$dir/train.log"; then
    log "$name: 1000-episode initiation set: $(tail -n 1 "$dir/collect.jsonl")"
  else
    log "$name: the run's 1000-episode initiation set failed (see $dir/train.log)"
  fi
}

# every table row as "name task algo steps lo hi role settings init"
all_runs() {
  for spec in "${LIBRARY[@]}"; do echo "$spec"; done
  for spec in "${COMPARISONS[@]}"; do
    read -r name task algo steps lo hi role settings <<<"$spec"
    echo "$name $task $algo $steps $lo $hi $role ${settings:--} -"
  done
}

driver() {
  cd "$root" || exit 1
  trap 'if [[ -n ${current:-} && -f $current/pid ]]; then kill -TERM "$(cat "$current/pid")"; fi' TERM INT
  log "driver $$ started (SB=$SB)"
  local library_names=" " current_tasks=" " task
  for spec in "${LIBRARY[@]}"; do library_names+="${spec%% *} "; done
  if [[ -z ${ONLY:-} ]]; then
    for task in $(for spec in "${LIBRARY[@]}"; do read -r _ t _ <<<"$spec"; echo "$t"; done | sort -u); do
      if skill_current "$task"; then
        current_tasks+="$task "
        log "robots/$(robot_of "$task")/skills/$task is current: its rows are skipped"
      fi
    done
  fi
  while read -r name task algo steps lo hi role settings init; do
    if [[ -n ${ONLY:-} ]]; then
      [[ " $ONLY " != *" $name "* ]] && continue
    else
      [[ $library_names != *" $name "* ]] && continue
      # why: the table keeps every recipe tried; with the task's skill installed for its current
      # version when the driver starts, none of its rows is needed (ONLY= runs one anyway)
      [[ $current_tasks == *" $task "* ]] && continue
    fi
    current=$RUNS_DIR/$name
    train_one "$name" "$task" "$algo" "$steps" "$lo" "$hi" "$role" "$settings" "$init" </dev/null
    [[ $? -eq 1 ]] && { log "driver stops at $name"; break; }
  done < <(all_runs)
  log "driver $$ finished"
  rm -f "$driver_pid_file"
}

status() {
  while read -r name task _; do
    local dir=$RUNS_DIR/$name state=pending
    [[ -d $dir ]] || { [[ -n ${ALL:-} ]] || continue; }
    [[ -f $dir/config.toml ]] && state=started
    alive "$dir/pid" && state="running (pid $(cat "$dir/pid"))"
    [[ -f $dir/REACHED ]] && state="reached: $(cat "$dir/REACHED")"
    [[ -f $dir/DONE ]] && state="done: $(cat "$dir/DONE")"
    local it=""
    [[ -f $dir/progress.csv ]] && it=$(tail -n 1 "$dir/progress.csv" | cut -d, -f1,2,7 | tr , ' ')
    echo "$name [iteration env_steps success: $it] $state"
  done < <(all_runs)
  alive "$driver_pid_file" && echo "driver: pid $(cat "$driver_pid_file")" || echo "driver: not running"
}

# For install and install-unreached: the LIBRARY row of run $1, as the globals name task algo
# steps lo hi role settings init dir ref_args; exits 2 if it is no row, has no checkpoint or trains.
installable_run() {
  local spec
  spec=$(all_runs | awk -v n="$1" '$1 == n')
  [[ -n $spec ]] || { echo "no run $1 in LIBRARY" >&2; exit 2; }
  read -r name task algo steps lo hi role settings init <<<"$spec"
  dir=$RUNS_DIR/$name
  [[ -f $dir/latest.sbck ]] || { echo "$dir has no checkpoint" >&2; exit 2; }
  alive "$dir/pid" && { echo "$name is training; stop it first" >&2; exit 2; }
  # "@ref": evaluated and installed on the task's reference settings, as train_one does
  ref_args=()
  if [[ $role == *@ref ]]; then ref_args=(--reference-task); fi
}

mkdir -p "$RUNS_DIR"
case ${1:-start} in
  start)
    if alive "$driver_pid_file"; then
      echo "driver already running (pid $(cat "$driver_pid_file"))"
      exit 0
    fi
    [[ -x $SB ]] || { echo "no skillbridge binary at $SB (set SB=...)" >&2; exit 1; }
    rm -f "$RUNS_DIR/STOP"
    # why: bash reads a script as it runs it, so editing this file under a running driver would
    # change what it executes; the driver runs a copy taken now
    cp "$0" "$RUNS_DIR/driver_snapshot.sh"
    TRAIN_PRIMITIVES_ROOT=$root nohup setsid bash "$RUNS_DIR/driver_snapshot.sh" --driver \
      >>"$driver_log" 2>&1 </dev/null &
    echo $! >"$driver_pid_file"
    echo "driver started (pid $!), log $driver_log"
    ;;
  --driver)
    # why: with the kernel's autogroup scheduling, nice only ranks processes of one session
    # against each other, and setsid gives the driver a session of its own; AUTOGROUP_NICE
    # (-20..19) ranks the whole session against the machine's others (root may go below 0)
    if [[ -n ${AUTOGROUP_NICE:-} && -w /proc/self/autogroup ]]; then
      echo "$AUTOGROUP_NICE" >/proc/self/autogroup || log "could not set the autogroup nice"
    fi
    driver
    ;;
  status) status ;;
  install)
    # the driver's check of a pass, on a run's last checkpoint, once
    installable_run "${2:?usage: $0 install RUN}"
    env_steps=$(tail -n 1 "$dir/progress.csv" | cut -d, -f2)
    decide_pass "$name" "$dir" "$lo" "$hi" "$env_steps" "${ref_args[@]}"
    case $? in
      0) ;;
      1) if [[ -z $confirm_json ]]; then echo "$name: 100 episodes below the criterion: $full_json" >&2
         else echo "$name: the confirming draw is below the criterion: $confirm_json" >&2; fi
         exit 1 ;;
      *) echo "$name: eval failed (see above)" >&2; exit 1 ;;
    esac
    reach_and_install "$name" "$task" "$algo" "$steps" "$settings" "$init" "$env_steps" \
      "${ref_args[*]}" || exit 1
    echo "installed $dir in robots/$(robot_of "$task")/skills/$task with reached.json"
    ;;
  install-unreached)
    # installs a library run that has not reached its criterion (yet) as its skill, with
    # not_reached.json: for a complex task that needs the primitive before it is good
    installable_run "${2:?usage: $0 install-unreached RUN}"
    full=$("$SB" eval --run "$dir" --episodes 100 --seed 100 --json "${ref_args[@]}")
    full_det=$("$SB" eval --run "$dir" --episodes 100 --seed 100 --deterministic --json "${ref_args[@]}")
    install_skill "$name" "$task" "$algo" "$steps" "$settings" "$init" not_reached.json \
      "$full" "$full_det" ", stopped before its criterion" "${ref_args[*]}" || exit 1
    echo "installed $dir in robots/$(robot_of "$task")/skills/$task with not_reached.json"
    ;;
  stop)
    touch "$RUNS_DIR/STOP"
    while read -r name _; do
      alive "$RUNS_DIR/$name/pid" && kill -TERM "$(cat "$RUNS_DIR/$name/pid")"
    done < <(all_runs)
    echo "stop requested (the training process checkpoints and exits; the driver then stops)"
    ;;
  *) echo "usage: $0 [start|status|stop|install RUN|install-unreached RUN]" >&2; exit 2 ;;
esac
