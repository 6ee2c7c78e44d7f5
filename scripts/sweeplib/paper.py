"""The paper's Tables 1 and 2 (Lee, Sun et al., ICLR 2019; ../shared/docs/paper.txt): success
count, mean ± std over 50 episodes and 3 seeds. Table 1 is manipulation (Jaco), Table 2
locomotion (Walker2d). The paper marks Hurdle's TP-Dense with an asterisk: its caption says
TRPO's Hurdle reward "was extensively engineered, which is not directly comparable"."""

# method: (label, reward) in the tables' row order
ROWS = [("trpo", "TRPO", "dense"), ("ppo", "PPO", "dense"), ("no-tp", "Without TP", "sparse"),
        ("tp-task", "TP-Task", "sparse"), ("tp-sparse", "TP-Sparse", "sparse"),
        ("tp-dense", "TP-Dense (ours)", "sparse")]
LABEL = {m: label for m, label, _ in ROWS}
REWARD = {m: reward for m, _, reward in ROWS}

TABLES = [
    ("Table 1: robotic manipulation (Jaco)",
     [("jaco-repetitive-pick", "Repetitive picking up"),
      ("jaco-repetitive-catch", "Repetitive catching"),
      ("jaco-serve", "Serve")]),
    ("Table 2: locomotion (Walker2d)",
     [("walker-patrol", "Patrol"), ("walker-hurdle", "Hurdle"),
      ("walker-obstacle-course", "Obstacle course")]),
]

# task -> method -> (mean, std)
NUMBERS = {
    "jaco-repetitive-pick": {"trpo": (0.69, 0.46), "ppo": (0.95, 0.53), "no-tp": (0.99, 0.08),
                             "tp-task": (0.99, 0.08), "tp-sparse": (1.52, 1.12),
                             "tp-dense": (4.84, 0.63)},
    "jaco-repetitive-catch": {"trpo": (4.54, 1.21), "ppo": (4.26, 1.63), "no-tp": (1.00, 0.00),
                              "tp-task": (4.87, 0.58), "tp-sparse": (4.88, 0.59),
                              "tp-dense": (4.97, 0.33)},
    "jaco-serve": {"trpo": (0.32, 0.47), "ppo": (0.00, 0.00), "no-tp": (0.11, 0.32),
                   "tp-task": (0.05, 0.21), "tp-sparse": (0.92, 0.27), "tp-dense": (0.92, 0.27)},
    "walker-patrol": {"trpo": (1.37, 0.52), "ppo": (1.53, 0.53), "no-tp": (1.02, 0.14),
                      "tp-task": (1.69, 0.63), "tp-sparse": (2.51, 1.26),
                      "tp-dense": (3.33, 1.38)},
    "walker-hurdle": {"trpo": (4.13, 1.54), "ppo": (2.87, 1.92), "no-tp": (0.49, 0.75),
                      "tp-task": (1.73, 1.28), "tp-sparse": (1.47, 1.53),
                      "tp-dense": (3.14, 1.69)},
    "walker-obstacle-course": {"trpo": (0.98, 1.09), "ppo": (0.85, 1.07), "no-tp": (0.72, 0.72),
                               "tp-task": (1.08, 0.78), "tp-sparse": (1.32, 0.99),
                               "tp-dense": (1.90, 1.45)},
}
FOOTNOTE = {("walker-hurdle", "tp-dense"): "*"}


def paper_cell(task, method):
    v = NUMBERS.get(task, {}).get(method)
    if v is None:
        return "-"
    return f"{v[0]:.2f} ± {v[1]:.2f}{FOOTNOTE.get((task, method), '')}"
