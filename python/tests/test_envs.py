"""The environments: the Gymnasium, Stable-Baselines3 and PettingZoo
checkers, the reward against the metric, the minimum leg, seeds, spaces that
stay, the end, the spaces' errors, rendering, and replays of their episodes
by the binary."""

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
try:
    import stable_baselines3
except ImportError:  # pragma: no cover
    stable_baselines3 = None


def short(name="paper-two-obstacles", duration=600.0):
    return surveil.Scenario(name, duration=duration)


@unittest.skipIf(gymnasium is None, "gymnasium is not installed (the gym extra)")
class ScheduleTests(unittest.TestCase):
    def make(self, **kw):
        kw.setdefault("scenario", short())
        return gymnasium.make("surveil/Schedule-v0", **kw).unwrapped

    def episode(self, env, seed, policy=None):
        """(rewards, infos) of a whole episode under `policy(obs)` (sampled when None)."""
        obs, _ = env.reset(seed=seed)
        env.action_space.seed(seed)
        rewards, infos, truncated = [], [], False
        while not truncated:
            a = env.action_space.sample() if policy is None else policy(obs)
            obs, r, terminated, truncated, info = env.step(a)
            self.assertFalse(terminated)
            rewards.append(r)
            infos.append(info)
        return rewards, infos

    def test_check_env_passes_for_each_action_and_observation_type(self):
        from gymnasium.utils.env_checker import check_env

        for kw in ({}, {"action_type": "dict", "obs_type": "dict"}, {"obs_type": "dict"}):
            env = self.make(render_mode="rgb_array", **kw)
            with warnings.catch_warnings():
                warnings.simplefilter("error")
                check_env(env)

    @unittest.skipIf(stable_baselines3 is None, "stable-baselines3 is not installed (the rl extra)")
    def test_stable_baselines3_check_env_passes(self):
        from stable_baselines3.common.env_checker import check_env

        with warnings.catch_warnings():
            warnings.simplefilter("error")
            check_env(self.make(), warn=True)

    def test_the_default_environment_is_made_with_its_step_limit(self):
        env = gymnasium.make("surveil/Schedule-v0")
        obs, info = env.reset(seed=1)
        self.assertTrue(env.observation_space.contains(obs))
        self.assertEqual(env.action_space, gymnasium.spaces.Discrete(12))
        self.assertEqual(env.spec.max_episode_steps, env.unwrapped.max_episode_steps)
        self.assertEqual(env.unwrapped.max_episode_steps, int(np.ceil(4800 / env.unwrapped.min_leg_s)))
        # The types may be named as gym-pybullet-drones names them.
        from surveil.envs.schedule import ActionType, ObservationType

        typed = self.make(action_type=ActionType.DICT, obs_type=ObservationType.FLAT)
        self.assertIsInstance(typed.action_space, gymnasium.spaces.Dict)
        self.assertEqual(typed.action_type, "dict")
        # surveil.envs.make gives the scenario's own bound.
        made = surveil.envs.make("surveil/Schedule-v0", scenario=short(duration=1200), min_leg_s=100)
        self.assertEqual(made.spec.max_episode_steps, 12)

    def test_the_return_is_the_headline_metric(self):
        env = self.make(scenario=short(duration=1500))
        rewards, infos = self.episode(env, seed=5)
        m = infos[-1]["episode"]["age_mean_time_avg_s"]
        want = -m * 1500 / env.reward_scale
        self.assertAlmostEqual(sum(rewards), want, delta=1e-9 * abs(want))
        self.assertAlmostEqual(sum(i["seconds"] for i in infos), 1500, delta=1e-6)
        # A step of min_leg_s is worth about -1 per 1,000 s of mean age.
        self.assertEqual(env.reward_scale, 1000 * env.min_leg_s)
        # The old reward, still an option, sums to minus the final mean age instead.
        old = self.make(scenario=short(duration=1500), reward="age_change")
        r_old, i_old = self.episode(old, seed=5)
        self.assertAlmostEqual(sum(r_old), -i_old[-1]["metrics"]["age_mean_s"], delta=1e-6)

    def test_no_decision_lasts_less_than_the_minimum_leg(self):
        # Always the entry side (west): the swarm is there at once, and yet
        # each leg lasts min_leg_s.
        env = self.make(scenario=short(duration=1200), random_starts=False, min_leg_s=120)
        west = 3 * env.positions + 1
        rewards, infos = self.episode(env, seed=3, policy=lambda obs: west)
        self.assertEqual(len(infos), 10)
        self.assertTrue(infos[0]["arrived"])
        for info in infos:
            self.assertGreaterEqual(info["seconds"], 120 - 1e-6)
        # Random legs too, but the last, cut by the end.
        env = self.make(scenario=short(duration=1500))
        _, infos = self.episode(env, seed=8)
        self.assertTrue(all(i["seconds"] >= env.min_leg_s - 1e-6 for i in infos[:-1]))
        self.assertLessEqual(len(infos), env.max_episode_steps)

    def test_the_seed_draws_the_starts_and_the_same_seed_the_same_episode(self):
        env = self.make()
        starts = {}
        for seed in (1, 999, 7, 8):
            _, info = env.reset(seed=seed)
            starts[seed] = info["starts"]
        self.assertEqual(len({tuple(s) for s in starts.values()}), 4, "four seeds, four starts")
        a, _ = self.episode(env, seed=7, policy=lambda obs: 4)
        b, _ = self.episode(env, seed=8, policy=lambda obs: 4)
        c, _ = self.episode(env, seed=7, policy=lambda obs: 4)
        self.assertEqual(a, c)
        self.assertNotEqual(a, b)
        self.assertEqual(env.reset(seed=7)[1]["starts"], starts[7])

    def test_the_spaces_stay_what_they_were_made(self):
        env = self.make()
        space = env.observation_space
        env.reset(seed=0)
        with self.assertRaises(ValueError) as e:
            env.reset(seed=0, options={"scenario": "debug-head-on"})
        self.assertIn("fixed at construction", str(e.exception))
        self.assertIs(env.observation_space, space)
        self.assertEqual(env.observation_space.shape, space.shape)
        obs, _ = env.reset(seed=0, options={"scenario": short("paper-five-obstacles")})
        self.assertTrue(space.contains(obs))

    def test_stepping_after_the_end_raises(self):
        env = self.make(scenario=short(duration=300))
        self.episode(env, seed=2)
        with self.assertRaises(RuntimeError) as e:
            env.step(0)
        self.assertIn("reset()", str(e.exception))

    def test_the_flat_observation_holds_time_side_goal_and_unseen_blocks(self):
        env = self.make(grid=4)
        obs, _ = env.reset(seed=4)
        n = env.n
        self.assertEqual(obs.shape, (7 + 2 * 16 + 6 * n,))
        self.assertEqual(obs[0], 1.0)  # all the time left
        self.assertTrue(np.all(obs[7 + 16 : 7 + 32] == 1.0), "nothing seen at the start")
        rows = obs[7 + 32 :].reshape(n, 6)  # per UAV: x/W, y/H, cos θ, sin θ, v/v_c, flies
        w, h = env.scenario.roi
        starts = np.array(env.scenario.starts)
        np.testing.assert_allclose(rows[:, 0], starts[:, 0] / w, rtol=1e-6)
        np.testing.assert_allclose(rows[:, 1], starts[:, 1] / h, rtol=1e-6)
        np.testing.assert_allclose(rows[:, 2], np.cos(np.radians(starts[:, 2])), atol=1e-6)
        self.assertTrue(np.all(rows[:, 5] == 1.0))
        obs, _, _, _, info = env.step(2 * env.positions + 1)  # north's midpoint
        self.assertAlmostEqual(obs[0], 1 - info["time"] / env.scenario.duration, places=6)
        self.assertEqual(list(obs[1:5]), [0, 0, 1, 0])
        self.assertAlmostEqual(obs[5], 0.5, places=6)
        self.assertAlmostEqual(obs[6], 1.0, places=6)
        self.assertLess(obs[7 + 16 : 7 + 32].min(), 1.0, "some block seen")

    def test_a_wrong_action_names_the_space(self):
        env = self.make()
        env.reset(seed=0)
        for bad in (12, -1, 0.5, [1], "north"):
            with self.assertRaises(ValueError) as e:
                env.step(bad)
            self.assertIn("Discrete(12)", str(e.exception))
        env.step(np.int64(5))
        env = self.make(action_type="dict")
        env.reset(seed=0)
        for bad in ({"side": 4, "position": [0.5]}, {"side": 1, "position": [1.5]}, [1, 0.5], {"side": 1}):
            with self.assertRaises(ValueError) as e:
                env.step(bad)
            self.assertIn("'side': Discrete(4)", str(e.exception))
        env.step({"side": 2, "position": 0.5})

    def test_an_episode_ends_truncated_with_its_metrics_and_replays_bit_for_bit(self):
        d = tmpdir()
        env = self.make(scenario=short(duration=1500), render_mode="rgb_array")
        _, infos = self.episode(env, seed=5)
        info = infos[-1]
        self.assertGreater(len(infos), 3)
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
                   {"reward": "fun"}, {"render_mode": "ansi"}, {"action_type": "box"},
                   {"obs_type": "image"}, {"positions": 0}, {"min_leg_s": -1},
                   {"min_leg_s": 900, "leg_s": 300}, {"reward_scale": 0}, {"random_starts": "yes"}):
            with self.assertRaises(ValueError, msg=str(kw)):
                self.make(**kw)

    def test_swarm_v0_is_not_a_gymnasium_env_and_says_where_it_is(self):
        with self.assertRaises(gymnasium.error.Error) as e:
            gymnasium.make("surveil/Swarm-v0")
        self.assertIn("surveil.envs import swarm_v0", str(e.exception))


@unittest.skipIf(pettingzoo is None, "pettingzoo is not installed (the pettingzoo extra)")
class SwarmTests(unittest.TestCase):
    def make(self, **kw):
        from surveil.envs import swarm_v0

        return swarm_v0.parallel_env(**kw)

    def test_the_parallel_api_and_seed_tests_pass(self):
        from pettingzoo.test import parallel_api_test, parallel_seed_test

        parallel_api_test(self.make(scenario=short(duration=120)), num_cycles=200)
        parallel_api_test(self.make(scenario=surveil.Scenario("incident-loss", duration=1900)), num_cycles=2000)
        parallel_seed_test(lambda: self.make(scenario=short(duration=60)))

    def test_the_aec_env_passes_api_test_and_is_named_as_pettingzoo_names(self):
        from pettingzoo.test import api_test

        from surveil.envs import swarm_v0

        aec = swarm_v0.env(scenario=short(duration=60))
        api_test(aec, num_cycles=100)
        self.assertEqual(aec.metadata["name"], "swarm_v0")
        self.assertEqual(swarm_v0.raw_env(scenario=short(duration=60)).metadata["name"], "swarm_v0")

    def test_the_return_is_the_headline_metric_and_seeds_draw_the_starts(self):
        returns, starts = {}, {}
        for seed in (3, 4, 3):
            env = self.make(scenario=short(duration=300))
            env.reset(seed=seed)
            starts.setdefault(seed, env.scenario.starts)
            self.assertEqual(env.scenario.starts, starts[seed])
            total, done = 0.0, False
            while not done:
                _, r, _, trunc, info = env.step({a: np.array([0.3, 0.6], np.float32) for a in env.agents})
                total += r["uav_0"]
                done = all(trunc.values())
            m = info["uav_0"]["metrics"]["age_mean_time_avg_s"]
            self.assertAlmostEqual(total, -m * 300 / env.reward_scale, delta=1e-9 * m)
            self.assertAlmostEqual(info["uav_0"]["seconds"], 1.0)
            returns.setdefault(seed, total)
            self.assertEqual(total, returns[seed])
        self.assertNotEqual(starts[3], starts[4])
        self.assertNotEqual(returns[3], returns[4])

    def test_stepping_after_the_end_raises(self):
        env = self.make(scenario=short(duration=5))
        env.reset(seed=0)
        for _ in range(5):
            _, _, _, trunc, _ = env.step({a: np.array([0.5, 0.5], np.float32) for a in env.agents})
        self.assertTrue(all(trunc.values()))
        self.assertEqual(env.agents, [])
        with self.assertRaises(RuntimeError):
            env.step({})

    def test_each_uavs_own_goal_is_drawn(self):
        env = self.make(scenario=short(duration=60), render_mode="rgb_array")
        env.reset(seed=1)
        goals = {a: np.array([0.1 + 0.15 * k, 0.8], np.float32) for k, a in enumerate(env.agents)}
        env.step(goals)
        img = env.render()
        h, w = img.shape[:2]
        red = (img[..., 0] == 230) & (img[..., 1] == 40) & (img[..., 2] == 40)
        for g in goals.values():
            i, j = int(g[0] * w), int((1 - g[1]) * h)
            self.assertTrue(red[j - 1 : j + 2, i - 1 : i + 2].any(), f"goal {g} drawn")
        gx, gy = env.sim.goal
        i, j = int(gx / env.scenario.roi[0] * w), int((1 - gy / env.scenario.roi[1]) * h)
        self.assertFalse(red[max(j - 1, 0) : j + 2, max(i - 1, 0) : i + 2].any(), "not the swarm's goal")

    def test_bad_options_are_refused(self):
        for kw in ({"decision_s": 0}, {"decision_s": float("nan")}, {"grid": 65}, {"render_mode": "ansi"},
                   {"reward_scale": -1}, {"random_starts": 1}):
            with self.assertRaises(ValueError, msg=str(kw)):
                self.make(scenario=short(duration=60), **kw)
        env = self.make(scenario=short(duration=60))
        with self.assertRaises(ValueError):
            env.reset(options={"scenario": "debug-head-on"})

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
