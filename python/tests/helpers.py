"""What the tests share: the surveil binary they compare against, temporary
folders, and metrics without the wall-clock keys."""

from __future__ import annotations

import json
import os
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


def tmpdir() -> Path:
    return Path(tempfile.mkdtemp(prefix="surveil-py-"))


def read_json(path: Path) -> dict:
    return json.loads(Path(path).read_text())
