"""Scenarios at altitude from Python: the state's 3D columns, the metrics
the CLI writes, and the environments and sweeps flying them unchanged."""

from __future__ import annotations

import unittest
import warnings

import numpy as np

import surveil
from helpers import read_json, surveil as cli, tmpdir, untimed

try:
    import gymnasium
except ImportError:
    gymnasium = None


class AltitudeTests(unittest.TestCase):
    def test_a_2d_state_keeps_its_columns_and_a_3d_one_adds_two(self):
        flat = surveil.Simulation(surveil.Scenario("paper-two-obstacles", duration=30))
        self.assertEqual(flat.state_columns, ["v", "theta", "x", "y"])
        self.assertEqual(flat.state().shape, (6, 4))
        sim = surveil.Simulation(surveil.Scenario("hills", duration=120))
        sim.step(600)
        self.assertEqual(sim.state_columns, ["v", "theta", "x", "y", "z", "agl"])
        s = sim.state()
        self.assertEqual(s.shape, (6, 6))
        z, agl = s[:, 4], s[:, 5]
        self.assertTrue(np.all(agl >= 30.0), agl)
        self.assertTrue(np.all(z >= agl - 1e-9), "the ground is at or above the datum here")
        m = sim.metrics()
        self.assertGreaterEqual(m["min_agl_m"], 30.0)
        self.assertEqual(m["terrain_contacts"], 0)

    def test_a_3d_run_gives_the_clis_metrics(self):
        d = tmpdir()
        sim = surveil.Simulation(surveil.Scenario("city", duration=300), seed=3)
        while not sim.finished:
            sim.step(500)
        cli("run", "city", "--duration", "300", "--seed", "3", "--no-viz", "-q", "--metrics", str(d / "m.json"))
        self.assertEqual(untimed(sim.metrics()), untimed(read_json(d / "m.json")))

    def test_a_sweep_flies_3d_scenarios(self):
        rows = surveil.sweep({"scenarios": ["debug-ridge", "hills"], "schemes": ["quarter"], "duration": 120}, threads=2)
        self.assertEqual([r["scenario"] for r in rows], ["debug-ridge", "hills"])
        self.assertTrue(all("min_agl_m" in r for r in rows))


@unittest.skipIf(gymnasium is None, "gymnasium is not installed (the gym extra)")
class EnvironmentsAtAltitudeTests(unittest.TestCase):
    def test_both_environments_fly_a_3d_scenario(self):
        from gymnasium.utils.env_checker import check_env

        sc = surveil.Scenario("hills", duration=600)
        env = gymnasium.make("surveil/Schedule-v0", scenario=sc).unwrapped
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            check_env(env)
        obs, _ = env.reset(seed=1)
        done = False
        while not done:
            obs, r, terminated, truncated, info = env.step(env.action_space.sample())
            done = terminated or truncated
        self.assertGreaterEqual(env.sim.metrics()["min_agl_m"], 30.0)
        from surveil.envs import swarm_v0

        par = swarm_v0.parallel_env(scenario=surveil.Scenario("city", duration=300))
        obs, _ = par.reset(seed=2)
        while par.agents:
            obs, *_ = par.step({a: par.action_space(a).sample() for a in par.agents})
