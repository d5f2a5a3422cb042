"""The core from Python: scenarios, simulations, sweeps, against the CLI."""

from __future__ import annotations

import json
import math
import unittest

import numpy as np

import surveil
from helpers import read_json, surveil as cli, tmpdir, untimed


class ScenarioTests(unittest.TestCase):
    def test_a_bad_file_raises_the_clis_message(self):
        d = tmpdir()
        bad = d / "bad.toml"
        bad.write_text('name = "bad"\nscheme = "composite"\n\n[swarm]\nuavs = 6\nspeed_mps = 500\n')
        with self.assertRaises(surveil.ScenarioError) as e:
            surveil.Scenario(str(bad))
        run = cli("run", str(bad), "--no-viz", check=False)
        self.assertNotEqual(run.returncode, 0)
        self.assertIn(f"error: {e.exception}", run.stderr)
        self.assertIn("bad.toml:6", str(e.exception))
        self.assertIn("swarm.speed_mps", str(e.exception))

    def test_a_bad_override_names_the_keyword_and_the_cli_the_flag(self):
        with self.assertRaises(surveil.ScenarioError) as e:
            surveil.Scenario("paper-two-obstacles", speed=1000)
        python = str(e.exception)
        self.assertTrue(python.startswith("speed=1000: "), python)
        self.assertNotIn("--", python)
        run = cli("run", "paper-two-obstacles", "--speed", "1000", "--no-viz", check=False)
        # The same message but for the spelling of the override.
        rest = python.removeprefix("speed=1000: ")
        self.assertIn(f"error: --speed 1000: {rest}", run.stderr)
        with self.assertRaises(surveil.ScenarioError) as e:
            surveil.Scenario("paper-two-obstacles", scheme="spiral")
        self.assertTrue(str(e.exception).startswith("scheme='spiral': unknown scheme"), str(e.exception))
        with self.assertRaises(surveil.ScenarioError) as e:
            surveil.Scenario("paper-two-obstacles", params="no-such-profile")
        self.assertTrue(str(e.exception).startswith("params='no-such-profile': no such file"), str(e.exception))
        with self.assertRaises(surveil.ScenarioError) as e:
            surveil.Scenario("paper-two-obstacles", duration=100, lose=[(1, 500)])
        self.assertTrue(str(e.exception).startswith("lose=[(1, 500)]: "), str(e.exception))

    def test_unknown_names_list_the_built_ins(self):
        with self.assertRaises(surveil.ScenarioError) as e:
            surveil.Scenario("no-such-layout")
        self.assertIn("paper-two-obstacles", str(e.exception))
        with self.assertRaises(surveil.ScenarioError):
            surveil.Scenario("paper-two-obstacles", scheme="spiral")

    def test_a_dict_is_a_scenario_file(self):
        sc = surveil.Scenario({"name": "mine", "scheme": "quarter", "duration_s": 120, "swarm": {"uavs": 3}})
        self.assertEqual((sc.name, sc.scheme, sc.uavs, sc.duration), ("mine", "quarter", 3, 120.0))
        with self.assertRaises(surveil.ScenarioError) as e:
            surveil.Scenario({"name": "mine", "swarm": {"uavs": 0}})
        self.assertIn("swarm.uavs", str(e.exception))

    def test_a_dicts_errors_name_the_key_and_no_place_in_text_never_written(self):
        cases = [
            ({"name": "x", "swarm": {"speed_mps": "fast"}}, "dict: `swarm.speed_mps`: invalid type"),
            # The keyword is duration=, the file's key duration_s: the message says so.
            ({"name": "x", "duration": 60}, "did you mean `duration_s`?"),
            ({"name": "x", "swarm": {"speed": 12}}, "expected one of `uavs`, `speed_mps`"),
            ({"name": "x", "obstacles": [{"vertices": [[0, 0], [1, 0]], "colour": 1}]}, "`obstacles[0].colour`"),
        ]
        for d, want in cases:
            with self.assertRaises(surveil.ScenarioError, msg=str(d)) as e:
                surveil.Scenario(d)
            text = str(e.exception)
            self.assertIn(want, text)
            self.assertNotIn("line", text)
            self.assertNotIn("column", text)

    def test_a_negative_step_count_is_refused_with_a_message(self):
        sim = surveil.Simulation(surveil.Scenario(duration=60))
        with self.assertRaises(surveil.SteerError) as e:
            sim.step(-5)
        self.assertIn("step(-5)", str(e.exception))
        self.assertEqual(sim.step(0), 0)
        self.assertEqual(sim.steps, 0)

    def test_the_fitted_profile_is_the_default_and_reconstruction_is_a_choice(self):
        # The default profile (`article`) fills what a scenario leaves out:
        # a name, a dict and the CLI agree; params="reconstruction" flies the
        # first reconstruction's 10 m/s.
        d = tmpdir()
        cli("run", "--duration", "60", "--no-viz", "-q", "--metrics", str(d / "m.json"))
        fitted = read_json(d / "m.json")["speed_mps"]
        self.assertNotEqual(fitted, 10.0)
        self.assertEqual(surveil.Scenario().speed, fitted)
        self.assertEqual(surveil.Scenario({"name": "mine"}).speed, fitted)
        self.assertEqual(surveil.Scenario({"name": "mine", "swarm": {"speed_mps": 7.0}}).speed, 7.0)
        self.assertEqual(surveil.Scenario(params="reconstruction").speed, 10.0)


class SimulationTests(unittest.TestCase):
    def test_the_time_series_is_the_file_the_cli_writes(self):
        # The contract of docs/ARCHITECTURE.md §5.2 is written by the core:
        # Python's text is the CLI's --timeseries file, byte for byte.
        d = tmpdir()
        sim = surveil.Simulation(surveil.Scenario("paper-five-obstacles", duration=300), seed=3)
        while not sim.finished:
            sim.step(500)
        cli("run", "paper-five-obstacles", "--duration", "300", "--seed", "3", "--no-viz", "-q",
            "--timeseries", str(d / "t.csv"))
        text = sim.timeseries_csv()
        self.assertEqual(text, (d / "t.csv").read_text())
        self.assertTrue(text.startswith("t_s,coverage,"), text[:80])
        self.assertEqual(len(text.splitlines()), 1 + 300 // 10, text[-200:])

    def test_the_same_scenario_and_seed_give_the_cli_metrics(self):
        d = tmpdir()
        for scheme in ("composite", "age-seeking", "cell-based"):
            sim = surveil.Simulation(surveil.Scenario("paper-two-obstacles", duration=300, scheme=scheme), seed=7)
            while not sim.finished:
                sim.step(777)
            cli("run", "paper-two-obstacles", "--duration", "300", "--scheme", scheme, "--seed", "7",
                "--no-viz", "-q", "--metrics", str(d / "m.json"))
            self.assertEqual(untimed(sim.metrics()), untimed(read_json(d / "m.json")), scheme)

    def test_state_and_ages_are_copies_of_the_right_shape(self):
        sim = surveil.Simulation(surveil.Scenario("paper-five-obstacles", duration=60))
        sim.step(100)
        s = sim.state()
        self.assertEqual(s.shape, (6, 4))
        s[:] = 0.0
        self.assertFalse(np.all(sim.state() == 0.0))
        a = sim.ages()
        blocked = int(np.isnan(a).sum())
        self.assertGreater(blocked, 0)
        self.assertTrue(np.all(a[~np.isnan(a)] >= 0))
        self.assertAlmostEqual(float(np.nanmean(a)), sim.mean_age(), places=3)
        a[:] = 1e9
        self.assertLess(np.nanmax(sim.ages()), 1e9)
        c = sim.coarse_ages(4)
        self.assertEqual(c.shape, (4, 4))

    def test_events_and_losses(self):
        sim = surveil.Simulation(surveil.Scenario("paper-two-obstacles", duration=120))
        sim.step(100)
        sim.lose(2)
        self.assertEqual(sim.uav_ids, [0, 1, 3, 4, 5])
        self.assertEqual(sim.state().shape, (5, 4))
        with self.assertRaises(surveil.SteerError):
            sim.lose(2)
        sim.step(10_000)
        kinds = [e["kind"] for e in sim.events()]
        self.assertIn("uav_lost", kinds)
        self.assertEqual(sim.metrics()["uavs_lost"], 1)
        self.assertTrue(sim.finished)

    def test_the_goal_is_set_only_under_external_and_inside_the_roi(self):
        sim = surveil.Simulation(surveil.Scenario("paper-two-obstacles", duration=60))
        with self.assertRaises(surveil.SteerError) as e:
            sim.set_goal(100, 100)
        self.assertIn("external", str(e.exception))
        ext = surveil.Simulation(surveil.Scenario("paper-two-obstacles", duration=60, scheme="external"))
        with self.assertRaises(surveil.SteerError):
            ext.set_goal(-5, 100)
        with self.assertRaises(surveil.SteerError):
            ext.set_goal(math.nan, 100)
        with self.assertRaises(surveil.SteerError):
            ext.set_goal_on_side("up", 0.5)
        ext.set_goal_on_side("north", 0.25)
        w, h = ext.scenario.roi
        self.assertEqual(ext.goal, (w * 0.75, h))
        self.assertEqual(ext.side, "north")

    def test_an_external_goal_steers_the_swarm(self):
        sc = surveil.Scenario("paper-two-obstacles", duration=600, scheme="external")
        w, h = sc.roi
        for side, (gx, gy) in (("north", (w / 2, h)), ("south", (w / 2, 0.0))):
            sim = surveil.Simulation(sc)
            sim.set_goal(gx, gy)
            steps, arrived = sim.fly_leg(500)
            self.assertTrue(arrived, side)
            centroid = sim.state()[:, 2:].mean(axis=0)
            self.assertLess(abs(centroid[1] - gy), sc.arrive_distance + 1e-9, side)


class SweepTests(unittest.TestCase):
    def test_a_sweep_gives_the_clis_lines(self):
        grid = {"scenarios": ["paper-two-obstacles"], "schemes": ["quarter", "age-seeking"],
                "seeds": [1, 2], "duration": 120}
        rows = surveil.sweep(grid, threads=2)
        self.assertEqual([r["run"] for r in rows], [0, 1, 2, 3])
        d = tmpdir()
        cli("sweep", "paper-two-obstacles", "--schemes", "quarter,age-seeking", "--seeds", "1,2",
            "--duration", "120", "-q", "--out", str(d / "runs.jsonl"))
        theirs = surveil.read_runs(d / "runs.jsonl")
        self.assertEqual([untimed(r) for r in rows], [untimed(r) for r in theirs])
        try:
            import pandas  # noqa: F401
        except ImportError:
            return
        df = surveil.read_runs(d / "runs.jsonl", as_frame=True)
        self.assertEqual(list(df["scheme"]), ["quarter", "quarter", "age-seeking", "age-seeking"])


class InterruptTests(unittest.TestCase):
    def test_ctrl_c_stops_a_sweep_without_waiting_for_its_runs(self):
        import signal
        import time

        raised = {}

        def handler(signum, frame):
            raised["at"] = time.monotonic()
            raise KeyboardInterrupt

        old = signal.signal(signal.SIGALRM, handler)
        try:
            signal.setitimer(signal.ITIMER_REAL, 0.3)
            # About 40 s of runs on two cores: far longer than the margin below.
            grid = {"scenarios": ["paper-two-obstacles"], "schemes": ["composite"], "seeds": list(range(400))}
            with self.assertRaises(KeyboardInterrupt):
                surveil.sweep(grid, threads=2)
            # Raised while the sweep ran, not after it ended (the runs in flight finish first).
            self.assertLess(time.monotonic() - raised["at"], 5.0)
        finally:
            signal.setitimer(signal.ITIMER_REAL, 0)
            signal.signal(signal.SIGALRM, old)


if __name__ == "__main__":
    unittest.main()
