"""The planned patterns' missions (docs/MODEL.md §4d) as a ground station
reads them: every file `surveil run --export-mission` writes loads in
pymavlink's waypoint loader (mavwp, which reads QGC WPL 110 as Mission
Planner and MAVProxy do), its points are the `.plan`'s, it loops back to
its first waypoint, and that waypoint is where its UAV began flying."""

import json
import math
import pathlib
import tempfile
import unittest

from helpers import surveil

try:
    from pymavlink import mavwp
except ImportError:  # pragma: no cover - the `mission` extra
    mavwp = None

PLACE = "\n[place]\ncentre_lon_deg = 7.45\ncentre_lat_deg = 46.95\n"


def metres(a, b):
    """Distance between two (lon, lat) points, m (flat Earth, small spans)."""
    lat = math.radians(0.5 * (a[1] + b[1]))
    dx = math.radians(b[0] - a[0]) * 6_371_000 * math.cos(lat)
    dy = math.radians(b[1] - a[1]) * 6_371_000
    return math.hypot(dx, dy)


@unittest.skipIf(mavwp is None, "pymavlink (the mission extra) is not installed")
class MissionTest(unittest.TestCase):
    def test_every_mission_loads_in_pymavlink_and_is_the_plan_flown(self):
        with tempfile.TemporaryDirectory() as d:
            d = pathlib.Path(d)
            dump = surveil("scenarios", "--dump", "paper-two-obstacles").stdout
            scenario = d / "placed.toml"
            scenario.write_text(dump + PLACE)
            for scheme in ("loop", "lawnmower"):
                out = d / scheme
                surveil("run", str(scenario), "--scheme", scheme, "--duration", "20", "--no-viz",
                        "-q", "--export-mission", str(out), "--export-paths", str(out / "flown.geojson"))
                flown = json.loads((out / "flown.geojson").read_text())
                starts = {f["properties"]["uav"]: f["geometry"]["coordinates"][0] for f in flown["features"]}
                plans = sorted(out.glob("uav-*.plan"))
                self.assertEqual(len(plans), 6, scheme)
                for plan_file in plans:
                    uav = int(plan_file.stem.split("-")[1])
                    items = json.loads(plan_file.read_text())["mission"]["items"]
                    loader = mavwp.MAVWPLoader()
                    n = loader.load(str(plan_file.with_suffix(".waypoints")))
                    # Home, the waypoints, the jump back.
                    self.assertEqual(n, len(items) + 1, plan_file)
                    self.assertGreater(n, 20, "a pattern has more than a few waypoints")
                    for k, item in enumerate(items[:-1]):
                        wp = loader.wp(k + 1)
                        self.assertEqual((wp.command, wp.frame), (16, 3))
                        lat, lon, alt = item["params"][4:7]
                        self.assertAlmostEqual(wp.x, lat, places=7)
                        self.assertAlmostEqual(wp.y, lon, places=7)
                        self.assertAlmostEqual(wp.z, alt, places=2)
                        self.assertEqual(alt, 100.0, "a 2D scenario's missions at 100 m")
                    jump = loader.wp(n - 1)
                    self.assertEqual((jump.command, jump.param1, jump.param2), (177, 1, -1))
                    # The mission begins where its UAV began: its slot on the plan.
                    first = (loader.wp(1).y, loader.wp(1).x)
                    self.assertLess(metres(first, starts[uav][:2]), 0.5, (scheme, uav))
                    # And it closes: the last waypoint is the first.
                    last = (loader.wp(n - 2).y, loader.wp(n - 2).x)
                    self.assertLess(metres(first, last), 0.01, (scheme, uav))

    def test_a_scheme_with_no_plan_or_a_scenario_with_no_place_is_refused(self):
        with tempfile.TemporaryDirectory() as d:
            r = surveil("run", "--scheme", "composite", "--duration", "10", "--no-viz", "-q",
                        "--export-mission", d, check=False)
            self.assertNotEqual(r.returncode, 0)
            self.assertIn("no place on the Earth", r.stderr)
            dump = surveil("scenarios", "--dump", "paper-two-obstacles").stdout
            scenario = pathlib.Path(d) / "placed.toml"
            scenario.write_text(dump + PLACE)
            r = surveil("run", str(scenario), "--duration", "10", "--no-viz", "-q",
                        "--export-mission", d, check=False)
            self.assertNotEqual(r.returncode, 0)
            self.assertIn("flies no plan; only loop and lawnmower do", r.stderr)


if __name__ == "__main__":
    unittest.main()
