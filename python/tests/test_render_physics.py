"""render() gives H x W x 3 uint8 frames from the OSMesa renderer that change as the robot
moves and repeat for the same state; physics access follows the C++ layer's order."""
import numpy as np
import pytest

import skillbridge


@pytest.mark.parametrize("task", ["walker-forward", "jaco-pick"])
def test_render_changes_with_the_state(task):
    env = skillbridge.make(task, render_mode="rgb_array", width=96, height=64)
    env.reset(seed=1)
    first = env.render()
    assert first.shape == (64, 96, 3) and first.dtype == np.uint8
    assert first.std() > 5, "a real picture, not a blank frame"
    rng = np.random.default_rng(0)
    for _ in range(25):
        _, _, terminated, truncated, _ = env.step(rng.uniform(-1, 1, env.spec.act_dim))
        if terminated or truncated:
            break
    later = env.render()
    assert np.abs(later.astype(int) - first).sum() > 0
    assert later.tobytes() == env.render().tobytes(), "same state, same pixels"


def test_render_bad_camera():
    env = skillbridge.make("walker-forward", render_mode="rgb_array", camera="nope")
    env.reset(seed=1)
    with pytest.raises(skillbridge.InputError, match="camera"):
        env.render()


def test_physics_state_round_trip():
    env = skillbridge.make("walker-forward")
    env.reset(seed=1)
    ph = env.physics
    robot = ph.robot
    assert len(ph.qpos) == robot["nq"] == len(robot["joints"]) and len(ph.qvel) == robot["nv"]
    assert len(robot["actuators"]) == env.spec.act_dim == robot["nu"]
    assert robot["mass"] == pytest.approx(sum(link["mass"] for link in robot["links"]))
    poses = ph.link_poses()
    assert poses.shape == (len(robot["links"]), 7)
    assert np.allclose(np.linalg.norm(poses[:, 3:], axis=1), 1.0)
    q = ph.qpos + 0.01
    v = np.linspace(-0.1, 0.1, robot["nv"])
    ph.set_state(q, v)
    assert ph.qpos.tobytes() == q.tobytes() and ph.qvel.tobytes() == v.tobytes()
    for _ in range(40):
        env.step(np.zeros(env.spec.act_dim))
    names = {b for c in ph.contacts() for b in (c["body_a"], c["body_b"])}
    assert names, "the walker touches the floor"
    for c in ph.contacts():
        assert c["position"].shape == (3,) and c["normal"].shape == (3,)
