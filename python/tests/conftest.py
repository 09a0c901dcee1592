"""Shared paths: the seed's reference derivation (tests/reference) and the `twolinks` CLI."""

import _thread
import contextlib
import os
import sys
import threading
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
REFERENCE = ROOT / "tests" / "reference"
sys.path.insert(0, str(REFERENCE))


@pytest.fixture(scope="session")
def twolinks_cli():
    """The CLI binary: $TWOLINKS_CLI (as scripts/test.sh sets it), else target/debug/twolinks."""
    target = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    path = Path(os.environ.get("TWOLINKS_CLI", target / "debug" / "twolinks"))
    if not path.is_absolute():
        path = ROOT / path
    if not path.exists():
        pytest.fail(f"{path} is missing: cargo build -p twolinks-cli, or set TWOLINKS_CLI")
    return path


@contextlib.contextmanager
def interrupted_soon(after_secs=0.3, within_secs=5.0):
    """Expects the block to raise KeyboardInterrupt from a Ctrl-C sent after `after_secs`,
    within `within_secs` of the start (the block's work must take far longer than that)."""
    timer = threading.Timer(after_secs, _thread.interrupt_main)
    started = time.perf_counter()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            yield
    finally:
        timer.cancel()
    assert time.perf_counter() - started < within_secs
