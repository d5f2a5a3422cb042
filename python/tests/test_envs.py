"""The environments: the Gymnasium and PettingZoo checkers, the spaces'
errors, rendering, and replays of their episodes by the binary."""

from __future__ import annotations

import unittest
import warnings

import numpy as np

import surveil
from helpers import read_json, surveil as cli, tmpdir, untimed

try:
    import gymnasium
except ImportError:  # pragma: no cover
    gymnasium = None
try:
    import pettingzoo
except ImportError:  # pragma: no cover
    pettingzoo = None


def short(name="paper-two-obstacles", duration=600.0):
    return surveil.Scenario(name, duration=duration)


@unittest.skipIf(gymnasium is None, "gymnasium is not installed (the gym extra)")
class ScheduleTests(unittest.TestCase):
    def test_check_env_passes(self):
        from gymnasium.utils.env_checker import check_env

        env = gymnasium.make("surveil/Schedule-v0", scenario=short(), render_mode="rgb_array")
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            check_env(env.unwrapped)

    def test_the_default_environment_is_made(self):
        env = gymnasium.make("surveil/Schedule-v0")
        obs, info = env.reset(seed=1)
        self.assertTrue(env.observation_space.contains(obs))

    def test_a_wrong_action_names_the_space(self):
        env = gymnasium.make("surveil/Schedule-v0", scenario=short()).unwrapped
        env.reset(seed=0)
        for bad in ({"side": 4, "position": [0.5]}, {"side": 1, "position": [1.5]}, [1, 0.5], {"side": 1}):
            with self.assertRaises(ValueError) as e:
                env.step(bad)
            self.assertIn("Dict(", str(e.exception))
            self.assertIn("'side': Discrete(4)", str(e.exception))
        env.step({"side": 2, "position": 0.5})

    def test_an_episode_ends_truncated_with_its_metrics_and_replays_bit_for_bit(self):
        d = tmpdir()
        env = gymnasium.make("surveil/Schedule-v0", scenario=short(duration=1500), render_mode="rgb_array").unwrapped
        env.reset(seed=5)
        env.action_space.seed(5)
        total, truncated, legs = 0.0, False, 0
        while not truncated:
            obs, r, terminated, truncated, info = env.step(env.action_space.sample())
            self.assertFalse(terminated)
            total += r
            legs += 1
        self.assertGreater(legs, 3)
        for k in ("coverage_final", "age_mean_time_avg_s", "collisions"):
            self.assertIn(k, info["episode"])
        frame = env.render()
        self.assertEqual(frame.dtype, np.uint8)
        self.assertEqual(frame.ndim, 3)
        self.assertGreater(len(np.unique(frame.reshape(-1, 3), axis=0)), 10)
        env.save_actions(d / "ep.jsonl")
        cli("replay", str(d / "ep.jsonl"), "--no-viz", "-q", "--metrics", str(d / "m.json"))
        self.assertEqual(info["metrics"], untimed(read_json(d / "m.json")))
        self.assertEqual(untimed(surveil.replay(d / "ep.jsonl")), info["metrics"])
        cli("replay", str(d / "ep.jsonl"), "-q", "--save", str(d / "ep.rrd"))
        self.assertGreater((d / "ep.rrd").stat().st_size, 100_000)

    def test_bad_options_are_refused(self):
        for kw in ({"leg_s": 0}, {"leg_s": float("nan")}, {"leg_s": "long"}, {"grid": 0},
                   {"reward": "fun"}, {"render_mode": "ansi"}):
            with self.assertRaises(ValueError, msg=str(kw)):
                gymnasium.make("surveil/Schedule-v0", scenario=short(), **kw).unwrapped

    def test_reset_is_deterministic(self):
        env = gymnasium.make("surveil/Schedule-v0", scenario=short()).unwrapped
        a = {"side": 1, "position": np.array([0.3], np.float32)}
        runs = []
        for _ in range(2):
            env.reset(seed=11)
            runs.append([env.step(a)[1] for _ in range(3)])
        self.assertEqual(runs[0], runs[1])


@unittest.skipIf(pettingzoo is None, "pettingzoo is not installed (the pettingzoo extra)")
class SwarmTests(unittest.TestCase):
    def make(self, **kw):
        from surveil.envs.swarm import SwarmEnv

        return SwarmEnv(**kw)

    def test_the_parallel_api_and_seed_tests_pass(self):
        from pettingzoo.test import parallel_api_test, parallel_seed_test

        parallel_api_test(self.make(scenario=short(duration=120)), num_cycles=200)
        parallel_api_test(self.make(scenario=surveil.Scenario("incident-loss", duration=1900)), num_cycles=2000)
        parallel_seed_test(lambda: self.make(scenario=short(duration=60)))

    def test_bad_options_are_refused(self):
        for kw in ({"decision_s": 0}, {"decision_s": float("nan")}, {"grid": 65}, {"render_mode": "ansi"}):
            with self.assertRaises(ValueError, msg=str(kw)):
                self.make(scenario=short(duration=60), **kw)

    def test_a_lost_uav_leaves_the_agents(self):
        env = self.make(scenario=short(duration=100))
        env.reset(seed=2)
        self.assertEqual(env.agents, [f"uav_{i}" for i in range(6)])
        env.step({a: env.action_space(a).sample() for a in env.agents})
        env.lose("uav_3")
        obs, r, term, trunc, info = env.step({a: np.array([0.5, 0.5], np.float32) for a in env.agents})
        self.assertTrue(term["uav_3"])
        self.assertNotIn("uav_3", env.agents)
        self.assertEqual(len(env.agents), 5)

    def test_a_wrong_shaped_action_names_the_space(self):
        env = self.make(scenario=short(duration=60))
        env.reset(seed=0)
        acts = {a: np.array([0.5, 0.5], np.float32) for a in env.agents}
        acts["uav_1"] = np.array([0.5, 0.5, 0.5])
        with self.assertRaises(ValueError) as e:
            env.step(acts)
        self.assertIn("uav_1", str(e.exception))
        self.assertIn("Box(", str(e.exception))
        acts["uav_1"] = np.array([0.5, 1.5])
        with self.assertRaises(ValueError):
            env.step(acts)

    def test_an_episode_with_a_loss_replays_bit_for_bit(self):
        d = tmpdir()
        env = self.make(scenario=short(duration=200))
        env.reset(seed=9)
        for k in range(200):
            if k == 50:
                env.lose("uav_0")
            _, _, _, trunc, info = env.step({a: env.action_space(a).sample() for a in env.agents})
        self.assertTrue(all(trunc.values()))
        episode = next(iter(info.values()))["metrics"]
        self.assertEqual(episode["uavs_lost"], 1)
        env.save_actions(d / "ep.jsonl")
        cli("replay", str(d / "ep.jsonl"), "--no-viz", "-q", "--metrics", str(d / "m.json"))
        self.assertEqual(episode, untimed(read_json(d / "m.json")))


if __name__ == "__main__":
    unittest.main()
