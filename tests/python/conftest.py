"""Shared fixtures of the Python tests: a tiny simulated lab dataset and a model trained on it,
made with the monoscan binary (MONOSCAN_BIN, set by tests/python/CMakeLists.txt)."""

import os
import subprocess

import pytest


def run_monoscan(*args):
    """Runs `monoscan -q ARGS`; returns its stdout, failing the test on a non-zero exit."""
    binary = os.environ.get("MONOSCAN_BIN")
    if not binary:
        pytest.skip("MONOSCAN_BIN is not set (run the tests through ctest)")
    r = subprocess.run([binary, "-q", *[str(a) for a in args]], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return r.stdout


def simulate(out, frames, seed=1):
    run_monoscan("sim", "--world", "lab", "--out", out, "--frames", frames, "--size", "160x120",
                 "--rate", "1", "--seed", seed, "--no-sweep", "--sheet-frames", "0")
    return out


@pytest.fixture(scope="session")
def lab(tmp_path_factory):
    """A 6-frame 160x120 lab dataset, a model trained on frames 0:3 and the CLI's scans of all
    six frames at 33 columns."""
    root = tmp_path_factory.mktemp("lab")
    data = simulate(root / "data", 6)
    model = root / "model.yaml"
    run_monoscan("train", "--dataset", data, "--frames", "0:3", "--features", "paper", "--out",
                 model)
    scans = root / "cli-scans"
    run_monoscan("scan", "--model", model, "--dataset", data, "--columns", "33", "--out", scans)
    return {"root": root, "data": data, "model": model, "scans": scans}
