"""The example policy's table is produced (its verdict is not asserted)."""

from __future__ import annotations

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


if __name__ == "__main__":
    unittest.main()
