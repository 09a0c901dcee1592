"""Shared paths: the seed's reference derivation (tests/reference) and the `twolinks` CLI."""

import os
import sys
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
