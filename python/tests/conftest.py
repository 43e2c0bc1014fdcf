"""Shared fixtures: the repository, the `ridx` CLI binary (the expected
outputs come from it, run in the same test session), the optional shared
captures."""

from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def _cli_binary() -> Path:
    given = os.environ.get("RIDX_BIN")
    if given:
        return Path(given)
    # Build (or find up to date) the CLI of this checkout.
    subprocess.run(["cargo", "build", "-q", "-p", "ridx-cli", "--bin", "ridx"], cwd=ROOT, check=True)
    target = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    return target / "debug" / "ridx"


class Cli:
    def __init__(self, binary: Path):
        self.binary = binary

    def run(self, *args: str, stdin: str | None = None, check: bool = True) -> subprocess.CompletedProcess:
        result = subprocess.run(
            [str(self.binary), *args], input=stdin, capture_output=True, text=True, cwd=ROOT, timeout=600
        )
        if check and result.returncode not in (0, 1):
            raise AssertionError(f"ridx {' '.join(args)} failed ({result.returncode}): {result.stderr}")
        return result

    def json_lines(self, *args: str, stdin: str | None = None) -> list:
        out = self.run(*args, stdin=stdin).stdout
        return [json.loads(line) for line in out.splitlines() if line.strip()]


@pytest.fixture(scope="session")
def cli() -> Cli:
    return Cli(_cli_binary())


@pytest.fixture(scope="session")
def root() -> Path:
    return ROOT


@pytest.fixture(scope="session")
def reference_vectors() -> list:
    path = ROOT / "tests" / "data" / "reference_dev.jsonl"
    return [json.loads(line) for line in path.read_text().splitlines() if line.strip()]


@pytest.fixture(scope="session")
def shared_captures() -> Path:
    shared = Path(os.environ.get("RIDX_SHARED", ROOT.parent / "shared"))
    captures = Path(os.environ.get("RIDX_CAPTURES", shared / "captures"))
    if not (captures / "odid_wifi_sample.pcap").is_file():
        pytest.skip(f"{captures}/odid_wifi_sample.pcap is absent (shared data, not part of a clone)")
    return captures
