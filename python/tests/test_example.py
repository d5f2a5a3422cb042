"""The examples run and print their tables (their verdicts are not asserted):
the age-greedy policy, the baselines, and PPO where Stable-Baselines3 is
installed."""

from __future__ import annotations

import importlib.util
import subprocess
import sys
import unittest

from helpers import ROOT


class ExampleTests(unittest.TestCase):
    def test_the_age_greedy_table_is_printed(self):
        out = subprocess.run(
            [sys.executable, str(ROOT / "python" / "examples" / "age_greedy.py"), "--seeds", "2", "--duration", "900"],
            capture_output=True, text=True, check=True,
        ).stdout
        rows = [l for l in out.splitlines() if l.startswith("| paper-")]
        self.assertEqual(len(rows), 2 * 5)
        for policy in ("to-and-fro", "quarter", "composite", "age-greedy (Python)", "age-seeking"):
            self.assertEqual(sum(f"| {policy} |" in r for r in rows), 2, policy)
        self.assertIn("mean age (s) | revisit gap p95 (s) | coverage", out)


    def example(self, script, *args):
        return subprocess.run(
            [sys.executable, str(ROOT / "python" / "examples" / script), *args],
            capture_output=True, text=True, check=True,
        ).stdout

    def test_the_baselines_tables_are_printed(self):
        out = self.example("baselines.py", "--seeds", "2", "--train-seeds", "1", "--iterations", "1", "--population", "2")
        self.assertEqual(out.count("### paper-"), 2)
        for policy in ("random", "to-and-fro", "quarter", "composite", "age-seeking", "loop", "lawnmower",
                       "learned (features, CEM)"):
            self.assertEqual(out.count(f"| {policy} |"), 2, policy)

    @unittest.skipIf(importlib.util.find_spec("stable_baselines3") is None, "stable-baselines3 is not installed")
    def test_ppo_trains_and_is_judged_on_the_held_out_seeds(self):
        out = self.example("ppo_schedule.py", "--timesteps", "1024", "--seeds", "2")
        self.assertEqual(out.count("| PPO |"), 2)
        self.assertEqual(out.count("PPO beats") + out.count("PPO does not beat"), 4)


if __name__ == "__main__":
    unittest.main()
