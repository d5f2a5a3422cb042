"""What the tests share: the surveil binary they compare against, temporary
folders, and metrics without the wall-clock keys."""

from __future__ import annotations

import atexit
import json
import os
import shutil
import subprocess
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
from surveil._core import TIMING_KEYS as TIMING


def binary() -> str:
    """The surveil binary: $SURVEIL_BIN, else the release build of this repository."""
    b = os.environ.get("SURVEIL_BIN") or str(ROOT / "target" / "release" / "surveil")
    if not os.access(b, os.X_OK):
        raise RuntimeError(f"no surveil binary at {b}: cargo build --release first, or set SURVEIL_BIN")
    return b


def surveil(*args: str, check: bool = True) -> subprocess.CompletedProcess:
    return subprocess.run([binary(), *args], capture_output=True, text=True, check=check)


def untimed(m: dict) -> dict:
    return {k: v for k, v in m.items() if k not in TIMING}


_made: list[Path] = []


def tmpdir() -> Path:
    """A scratch directory, removed when the tests end (kept with SURVEIL_KEEP_TMP=1)."""
    d = Path(tempfile.mkdtemp(prefix="surveil-py-"))
    _made.append(d)
    return d


@atexit.register
def _remove_scratch() -> None:
    if os.environ.get("SURVEIL_KEEP_TMP") != "1":
        for d in _made:
            shutil.rmtree(d, ignore_errors=True)


def read_json(path: Path) -> dict:
    return json.loads(Path(path).read_text())
