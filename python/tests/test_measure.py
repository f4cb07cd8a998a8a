"""Measurements from Python: counts, global coordination, windows, maps, inversion, sweeps,
lab results and a study, checked against brute-force numpy oracles and the program."""
import math

import numpy as np
import pytest

import demdfn
from conftest import EXAMPLES, golden_hashes

CRACKED = {"sample": {"width": 0.03, "height": 0.03},
           "packing": {"type": "hexagonal", "radius": 0.5e-3},
           "solver": {"steps": 10},
           "dfn": [{"kind": "single", "length": 0.012, "dip": 0.0}]}
SWEEP = {"window_ratios": [0.7, 0.9, 1.1], "grid_phases": 2}


@pytest.fixture(scope="module")
def cracked():
    model = demdfn.Model(CRACKED)
    model.run()
    return model


def test_global_coordination_matches_the_bond_table(cracked):
    p, b = cracked.particles, cracked.bonds
    n = len(p["x"])
    intact = np.count_nonzero(b["state"] == 0)
    bonds_only = cracked.coordination("bonds-only")
    assert bonds_only["particles"] == n and bonds_only["contact_sum"] == 2 * intact
    assert bonds_only["itasca"] == pytest.approx(2 * intact / n)
    counts = cracked.contact_counts("bonds-only")
    oracle = np.bincount(np.concatenate([b["i"][b["state"] == 0], b["j"][b["state"] == 0]]),
                         minlength=n)
    assert np.array_equal(counts, oracle)
    ones, zeros = np.count_nonzero(counts == 1), np.count_nonzero(counts == 0)
    assert bonds_only["thornton"] == pytest.approx((counts.sum() - ones) / (n - ones - zeros))


@pytest.mark.parametrize("fx,fy,ratio", [(0.5, 0.5, 0.9), (0.3, 0.6, 1.5), (0.8, 0.2, 0.6)])
def test_a_window_counts_its_members_and_their_contacts(cracked, fx, fy, ratio):
    p = cracked.particles
    cx, cy = 0.03 * fx, 0.03 * fy
    radius = ratio * 2 * 0.5e-3
    w = cracked.window(cx, cy, radius)
    inside = (p["x"] - cx) ** 2 + (p["y"] - cy) ** 2 <= radius ** 2
    assert w["members"] == np.count_nonzero(inside)
    counts = cracked.contact_counts()
    assert w["value"] == pytest.approx(counts[inside].sum() / np.count_nonzero(inside))
    assert 0.0 <= w["porosity"] < 1.0
    with pytest.raises(ValueError):
        cracked.window(cx, cy, radius, form="nonsense")


def test_a_map_is_a_grid_of_windows(cracked):
    m = cracked.coordination_map(0.9)
    ny, nx = m.shape
    assert m.values.shape == (ny, nx) == m.x.shape == m.flags.shape
    assert m.values.dtype == np.float64 and m.layout == "square"
    assert m.radius == pytest.approx(0.9e-3) and m.spacing == pytest.approx(1.8e-3)
    assert np.allclose(np.diff(m.x, axis=1), m.spacing)
    # every window's value is the window measured alone
    for j, i in [(0, 0), (ny // 2, nx // 2), (ny - 1, nx - 2)]:
        w = cracked.window(m.x[j, i], m.y[j, i], m.radius)
        if w["value"] is None:
            assert math.isnan(m.values[j, i])
        else:
            assert m.values[j, i] == pytest.approx(w["value"])
    # the crack lowers the values along y = 0.015
    row = np.argmin(np.abs(m.y[:, 0] - 0.015))
    usable = m.usable.astype(bool)
    assert np.nanmean(m.values[row][usable[row]]) < np.nanmean(m.values[usable])
    hexagonal = cracked.coordination_map(0.9, measure={"layout": "hexagonal"})
    assert hexagonal.layout == "hexagonal"
    with pytest.raises(demdfn.ConfigError, match="measure.layout"):
        cracked.coordination_map(0.9, measure={"layout": "triangular"})


def test_inversion_and_sweep(cracked):
    m = cracked.coordination_map(0.9, invert=True)
    inv = m.inversion
    assert inv is not None and inv["true_total_length_m"] == pytest.approx(0.012)
    assert inv["dfn_relative_length_error"] == pytest.approx(
        abs(inv["estimated_total_length_m"] - 0.012) / 0.012)
    sweep = cracked.window_sweep(measure=SWEEP)
    assert list(sweep.ratios) == pytest.approx([0.7, 0.9, 1.1])
    assert sweep.errors.shape == (3,) and all(len(d) == 2 for d in sweep.draws)
    assert sweep.errors == pytest.approx([np.mean(d) for d in sweep.draws])
    assert sweep.optimal["tolerance_ratio"] in list(sweep.ratios)
    as_dict = sweep.to_dict()
    assert isinstance(as_dict, dict) and as_dict
    no_truth = demdfn.Model({"solver": {"steps": 1}})
    with pytest.raises(ValueError, match="no true fractures"):
        no_truth.window_sweep(measure=SWEEP)
    with pytest.raises(demdfn.ConfigError, match="measure.grid_phases"):
        cracked.window_sweep(measure={"grid_phases": -1})


def test_a_lab_test_records_its_curve_and_results():
    base = demdfn.Config.from_file(EXAMPLES / "paper_single_crack_tension.toml")
    model = demdfn.Model(base.updated({"solver": {"steps": 1500},
                                       "sample": {"width": 0.02, "height": 0.02},
                                       "dfn": [{"kind": "single", "length": 0.006, "dip": 0.0}]}))
    model.run()
    curve = model.curve
    assert curve is not None and len(curve["step"]) > 2
    assert np.all(np.diff(curve["step"]) > 0) and curve["axial_stress"].dtype == np.float64
    assert [s["name"] for s in model.stages][:1] == ["initial"]
    results = model.test_results()
    assert results is not None and "peak_reached" in results


def test_a_study_gives_the_programs_models(tmp_path):
    out = tmp_path / "sc"
    result = demdfn.run_study("single-crack", out, quick=True, lengths=[0.015], dips=[0.0],
                              jobs=2)
    assert result["models"] == 1 and result["failed"] == 0 and not result["stopped"]
    tables = demdfn.study.read_tables(out)
    curves = tables["error_curves"]
    assert len(curves) > 0 and "dfn_error" in curves.dtype.names
    assert np.all(np.isfinite(curves["ratio"]))
    assert "summary" in tables
    summary = demdfn.study.read_tables(out / "models" / "single_L15_dip0")["summary"]
    assert int(summary["state_hash"], 16) == golden_hashes()["quick/single-crack/single_L15_dip0"]
    with pytest.raises(ValueError, match="unknown study"):
        demdfn.run_study("nonsense", out)
