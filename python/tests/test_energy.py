"""Endurance from Python (docs/MODEL.md §9d): `Simulation.state()` gains
each flying UAV's store and state with `[energy]`, and the environments'
observations count a UAV that is away (outbound, returning, holding) as
not flying."""

import pathlib
import tempfile
import unittest

import numpy as np
import surveil
from surveil.envs.common import flying_rows


def watch(hours: float, wh: float = 30.0) -> surveil.Scenario:
    """watch-24h cut to `hours`, with packs of `wh` (sorties of minutes)."""
    text = surveil.Scenario("watch-24h").to_toml()
    assert "battery_wh = 148.0" in text, text
    d = pathlib.Path(tempfile.mkdtemp())
    (d / "watch.toml").write_text(text.replace("battery_wh = 148.0", f"battery_wh = {wh}"))
    return surveil.Scenario(str(d / "watch.toml")).replace(duration=hours * 3600.0)


class EnergyStateTest(unittest.TestCase):
    def test_state_gains_energy_and_state_columns_only_with_energy(self):
        self.assertEqual(
            surveil.Simulation(surveil.Scenario("paper-two-obstacles")).state_columns,
            ["v", "theta", "x", "y"],
        )
        sim = surveil.Simulation(watch(0.5))
        self.assertEqual(sim.state_columns, ["v", "theta", "x", "y", "energy", "state"])
        s = sim.state()
        self.assertEqual(s.shape, (6, 6))
        self.assertTrue(np.all((s[:, 4] > 0) & (s[:, 4] <= 1)))
        # Staggered: UAV k holds more than UAV k - 1.
        self.assertTrue(np.all(np.diff(s[:, 4]) > 0), s[:, 4])
        self.assertTrue(np.all(s[:, 5] == 0))

    def test_a_uav_going_home_reads_returning_and_not_flying_in_the_observation(self):
        sim = surveil.Simulation(watch(0.5))
        seen = False
        while not sim.finished:
            sim.step(50)
            s = sim.state()
            away = s[:, 5] != 0
            if away.any():
                rows = flying_rows(sim, sim.scenario.speed, (2000.0, 2000.0))
                np.testing.assert_array_equal(rows[:, 5], (~away).astype(float))
                self.assertTrue(set(s[away, 5]) <= {1.0, 2.0, 3.0})
                seen = True
        self.assertTrue(seen, "no UAV went home or out in half an hour of 30 Wh packs")
        kinds = {e["kind"] for e in sim.events()}
        self.assertTrue({"returning", "launched", "landed"} <= kinds, kinds)


if __name__ == "__main__":
    unittest.main()
