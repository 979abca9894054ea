"""scripts/dask-eval: the merged metrics table of a 2-worker LocalCluster run equals the serial
run's, row for row and digit for digit, on small simulated datasets."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import simulate

pytest.importorskip("dask")
pytest.importorskip("distributed")

SCRIPT = Path(os.environ.get("MONOSCAN_SOURCE_DIR", Path(__file__).parents[2])) / "scripts" / \
    "dask-eval"


def dask_eval(*args):
    r = subprocess.run([sys.executable, str(SCRIPT), *[str(a) for a in args]],
                       capture_output=True, text=True, timeout=240)
    assert r.returncode == 0, r.stderr
    return r.stdout


def test_local_cluster_table_equals_serial(lab, tmp_path):
    datasets = [lab["data"]] + [simulate(tmp_path / f"d{s}", 3, seed=s) for s in (2, 3)]
    serial = dask_eval("--model", lab["model"], "--out", tmp_path / "serial", "--serial",
                       "--columns", "17", *datasets)
    parallel = dask_eval("--model", lab["model"], "--out", tmp_path / "dask", "--workers", "2",
                         "--columns", "17", *datasets)
    table = (tmp_path / "serial" / "metrics.csv").read_text()
    assert table == (tmp_path / "dask" / "metrics.csv").read_text()
    lines = table.splitlines()
    assert len(lines) == 4 and lines[0].startswith("dataset,frames,columns")
    assert [line.split(",")[1] for line in lines[1:]] == ["6", "3", "3"]  # frames, in order
    assert "(serial)" in serial and "LocalCluster, 2 workers" in parallel


def test_bad_arguments_are_refused(lab, tmp_path):
    r = subprocess.run([sys.executable, str(SCRIPT), "--model", str(lab["model"]), "--out",
                        str(tmp_path), str(tmp_path / "nothing")], capture_output=True, text=True)
    assert r.returncode == 2 and "not a dataset folder" in r.stderr
