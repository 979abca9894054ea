"""The monoscan Python module against the command line (docs/python.md): its scans equal
`monoscan scan`'s to the float, its metrics `monoscan eval --json`'s, bad arrays raise
exceptions naming what is wrong, and long calls release the GIL."""

import json
import math
import threading

import numpy as np
import pytest

import monoscan
from conftest import run_monoscan


def cli_records(scans):
    with open(scans / "scans.jsonl") as f:
        return [json.loads(line) for line in f]


def as_float32(values):
    """scans.jsonl's numbers as float32: "inf" -> +inf, null -> NaN."""
    return np.array([math.inf if v == "inf" else math.nan if v is None else v for v in values],
                    dtype=np.float32)


def same_floats(a, b):
    a, b = np.asarray(a), np.asarray(b)
    return a.shape == b.shape and bool(np.all((a == b) | (np.isnan(a) & np.isnan(b))))


def test_scans_equal_the_cli_to_the_float(lab):
    dataset = monoscan.read_dataset(lab["data"])
    scanner = monoscan.Scanner(lab["model"], lab["data"], columns=33)
    records = cli_records(lab["scans"])
    assert len(records) == 6
    for rec in records:
        frame = dataset.frame(rec["frame"])
        result = scanner.scan(dataset.image(rec["frame"]), frame["stamp"])
        assert result["ranges"].dtype == np.float32
        assert len(result["ranges"]) == 33
        assert same_floats(result["ranges"], as_float32(rec["ranges"])), rec["frame"]
        assert same_floats(result["sigmas"], as_float32(rec["sigmas"])), rec["frame"]
        assert same_floats(result["boundary"], as_float32(rec["boundary"])), rec["frame"]
        assert list(result["columns"]) == rec["columns"]
        assert abs(result["confidence"] - rec["confidence"]) <= 5e-5  # scans.jsonl: 4 decimals
        assert result["angle_min"] == rec["angle_min"]
        assert result["angle_increment"] == rec["angle_increment"]
        assert result["range_max"] == rec["range_max"]
    # Some beams see an obstacle: the comparison is not of empty scans.
    assert any(np.isfinite(as_float32(r["ranges"])).any() for r in records)


def test_scan_dataset_writes_the_clis_files(lab, tmp_path):
    report = monoscan.scan_dataset(lab["model"], lab["data"], tmp_path / "s", columns=33,
                                   threads=1)
    assert report["frames"] == 6 and report["beams"] == 33
    for name in ("scans.jsonl", "scans.carmen"):
        assert (tmp_path / "s" / name).read_bytes() == (lab["scans"] / name).read_bytes(), name


def test_evaluate_returns_eval_json(lab, tmp_path):
    out = tmp_path / "metrics.json"
    run_monoscan("eval", "--dataset", lab["data"], "--scans", lab["scans"], "--model",
                 lab["model"], "--json", out, "--no-pictures")
    expected = json.loads(out.read_text())
    got = monoscan.evaluate(lab["data"], lab["scans"], model=lab["model"])
    assert got == expected
    assert got["frames"] == 6 and "boundary_px_mean" in got and "confusion" in got
    assert monoscan.evaluate(lab["data"], lab["scans"], frames="0:2")["frames"] == 2


def test_datasets_and_models(lab):
    dataset = monoscan.read_dataset(lab["data"])
    assert len(dataset) == 6
    assert dataset.camera["width"] == 160 and dataset.camera["height"] == 120
    frame = dataset.frame(2)
    assert frame["index"] == 2 and frame["stamp"] == 2.0
    assert len(frame["gt_pose"]) == 3 and len(frame["odom"]) == 3
    image = dataset.image(2)
    assert image.dtype == np.uint8 and image.shape == (120, 160, 3)
    with pytest.raises(IndexError, match="frame 6"):
        dataset.frame(6)
    model = monoscan.read_model(lab["model"])
    assert model["dims"] > 0 and model["traversable_samples"] > 0
    assert (model["image_width"], model["image_height"]) == (160, 120)
    with pytest.raises(monoscan.Error, match="none.yaml"):
        monoscan.read_model(lab["root"] / "none.yaml")


def test_wrong_arrays_raise_naming_the_problem(lab):
    scanner = monoscan.Scanner(lab["model"], lab["data"])
    good = monoscan.read_dataset(lab["data"]).image(0)
    with pytest.raises(TypeError, match="image: expected dtype uint8, got float32"):
        scanner.scan(good.astype(np.float32))
    with pytest.raises(ValueError, match=r"got shape \(120, 160\)"):
        scanner.scan(good[:, :, 0])
    with pytest.raises(ValueError, match=r"got shape \(60, 160, 3\)"):
        scanner.scan(good[::2])
    with pytest.raises(ValueError, match="160x120"):
        scanner.scan(np.zeros((240, 320, 3), np.uint8))
    # A non-contiguous view of the right shape is fine, and scans as its copy does.
    view = np.ascontiguousarray(good[:, ::-1])[:, ::-1]
    assert same_floats(scanner.scan(view)["ranges"], scanner.scan(good.copy())["ranges"])
    with pytest.raises(TypeError, match="columns"):
        monoscan.Scanner(lab["model"], lab["data"], columns=3.5)
    with pytest.raises(ValueError, match="--columns"):
        monoscan.Scanner(lab["model"], lab["data"], columns=0)


def test_long_calls_release_the_gil(lab, tmp_path):
    done = threading.Event()
    # Long enough for the counting loop below to run many times while it works.
    worker = threading.Thread(target=lambda: (
        [monoscan.evaluate(lab["data"], lab["scans"], model=lab["model"], threads=1)
         for _ in range(3)], done.set()))
    counted = 0
    worker.start()
    while not done.is_set():
        counted += 1
    worker.join()
    # With the GIL held the loop would stand still for the whole call.
    assert counted > 100000, counted


def test_render_one_pose():
    frame = monoscan.render("lab", 1.0, 1.0, 0.3)
    image, mask = frame["image"], frame["mask"]
    assert image.dtype == np.uint8 and image.ndim == 3 and image.shape[2] == 3
    h, w = image.shape[:2]
    assert mask.shape == (h, w) and set(np.unique(mask)) <= {0, 128, 255}
    assert frame["depth_mm"].dtype == np.uint16 and frame["depth_mm"].shape == (h, w)
    assert frame["boundary_row"].shape == (w,) and frame["floor_range_m"].shape == (w,)
    assert (mask == 255).any() and (mask == 0).any()  # floor and obstacles in view
    again = monoscan.Renderer("lab").render(1.0, 1.0, 0.3)
    assert np.array_equal(again["image"], image)  # deterministic for a seed
    other = monoscan.Renderer("lab", seed=7).render(1.0, 1.0, 0.3)
    assert np.array_equal(other["mask"], mask)  # the truth does not depend on the noise
