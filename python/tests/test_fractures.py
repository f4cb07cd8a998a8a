"""demdfn.FractureSet and Domain: generate, import/export every format, statistics, coupling."""
import math
import pathlib

import numpy as np
import pytest

import demdfn
from conftest import EXAMPLES, SOURCE, run_program

SHARED = SOURCE.parent / "shared" / "data"
BOX = demdfn.Domain.rectangle(0.0, 0.0, 0.1, 0.1)


def test_domains():
    assert BOX.area == pytest.approx(0.01) and BOX.shape == "rectangle"
    disc = demdfn.Domain.circle(0.05, 0.05, 0.02)
    assert disc.area == pytest.approx(math.pi * 4e-4) and disc.contains(0.05, 0.06)
    assert not disc.contains(0.0, 0.0)
    square_with_hole = demdfn.Domain.polygon([[(0, 0), (1, 0), (1, 1), (0, 1)],
                                              [(0.25, 0.25), (0.75, 0.25), (0.75, 0.75),
                                               (0.25, 0.75)]])
    assert square_with_hole.area == pytest.approx(0.75)
    assert not square_with_hole.contains(0.5, 0.5)
    with pytest.raises(demdfn.Error):
        demdfn.Domain.polygon([[(0, 0), (1, 0)]])


@pytest.mark.parametrize("dip", [0.0, 30.0, 90.0, 135.0])
def test_a_single_crack_has_its_length_and_dip(dip):
    s = demdfn.FractureSet.generate({"kind": "single", "length": 0.03, "dip": dip}, BOX)
    assert len(s) == 1 and s.lengths[0] == pytest.approx(0.03)
    assert s.orientations[0] == pytest.approx(dip % 180.0, abs=1e-9)
    segments, owner = s.segments()
    assert segments.shape == (1, 4) and list(owner) == [0]
    mid = (segments[0, :2] + segments[0, 2:]) / 2
    assert mid == pytest.approx([0.05, 0.05])


def test_generation_is_the_programs(program, tmp_path):
    entry = {"kind": "baecher", "count": 25, "length": {"distribution": "constant", "value": 0.01}}
    s = demdfn.FractureSet.generate([entry], BOX, seed=7)
    assert len(s) == 25
    spec = tmp_path / "spec.toml"
    spec.write_text('[domain]\nrectangle = [0.0, 0.0, 0.1, 0.1]\n[[dfn]]\nkind = "baecher"\n'
                    'count = 25\n[dfn.length]\ndistribution = "constant"\n'
                    'value = 0.01\n')
    out = tmp_path / "net.json"
    done = run_program(program, "dfn", "generate", spec, "--seed", 7, "--out", out)
    assert done.returncode == 0, done.stderr
    theirs = demdfn.FractureSet.read(out)
    assert np.array_equal(theirs.segments()[0], s.segments()[0])


def test_bad_entries_raise_config_errors():
    with pytest.raises(demdfn.ConfigError) as e:
        demdfn.FractureSet.generate({"kind": "single", "length": -1.0}, BOX)
    assert "length" in e.value.key
    with pytest.raises(demdfn.ConfigError):
        demdfn.FractureSet.generate({"kind": "nonsense"}, BOX)
    with pytest.raises(demdfn.ConfigError):
        demdfn.FractureSet.generate({"kind": "single", "lenght": 0.01}, BOX)


@pytest.mark.parametrize("suffix", [".csv", ".json", ".geojson", ".txt", ".gpkg", ".shp"])
def test_every_format_writes_and_reads_back(tmp_path, suffix):
    s = demdfn.FractureSet.generate(
        {"kind": "baecher", "count": 12, "seed": 3, "length": 0.02}, BOX)
    path = tmp_path / f"set{suffix}"
    s.write(path)
    back, report = demdfn.import_fractures(path)
    assert len(back) == len(s) and report["fractures"] == len(s)
    assert report["format"] in {"csv", "json", "geojson", "fracpaq", "geopackage", "shapefile"}
    if suffix == ".txt":  # FracPaQ files are pixels, y down: compare lengths only
        assert np.sort(back.lengths) == pytest.approx(np.sort(s.lengths), rel=1e-6)
    else:
        assert back.segments()[0] == pytest.approx(s.segments()[0], rel=1e-9, abs=1e-12)
    assert s.to_text("vtp").startswith("<?xml")


def test_bad_files_raise_errors_naming_them(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("x1,y1,x2,y2\n0,0,1,1\n0,0,zero,1\n")
    with pytest.raises(demdfn.Error, match="bad.csv"):
        demdfn.FractureSet.read(bad)
    kept, report = demdfn.import_fractures(bad, skip_invalid=True)
    assert len(kept) == 1 and report["skipped"] == 1 and report["skipped_reasons"]
    with pytest.raises(demdfn.Error):
        demdfn.FractureSet.read(tmp_path / "missing.geojson")
    with pytest.raises(demdfn.Error):
        demdfn.FractureSet.read(bad, format="nonsense")


def test_statistics_of_a_known_set():
    # two crossing unit-length fractures in a 2 x 2 box: P21 = 2 / 4, one X node
    s = demdfn.FractureSet.from_segments(np.array([[0.5, 1.0, 1.5, 1.0], [1.0, 0.5, 1.0, 1.5]]),
                                         demdfn.Domain.rectangle(0, 0, 2, 2))
    stats = s.statistics()
    assert stats["p21"] == pytest.approx(0.5)
    assert stats["p20"] == pytest.approx(0.5)
    flat = repr(stats)
    assert "topology" in flat or "nodes" in flat


def test_a_gis_map_reads_with_its_crs():
    traces = SHARED / "fractopo" / "KB7_traces.geojson"
    if not traces.exists():
        pytest.skip(f"shared data absent: {traces}")
    s, report = demdfn.import_fractures(traces)
    assert len(s) == 240 and report["crs"] and "3067" in report["crs"]
    fitted = s.transformed(fit=(0.05, 0.05))
    assert fitted.crs is None
    xy = fitted.segments()[0]
    assert xy.min() >= -1e-12 and xy.max() <= 0.05 + 1e-12
    assert fitted.total_length / s.total_length == pytest.approx(
        fitted.lengths[0] / s.lengths[0])


def test_coupling_into_a_model():
    config = demdfn.Config.from_file(EXAMPLES / "hex_compression_small.toml")
    model = demdfn.Model(config.updated({"solver": {"steps": 10}}))
    crack = demdfn.FractureSet.generate({"kind": "single", "length": 0.008, "dip": 0},
                                        demdfn.Domain.rectangle(0, 0, 0.02, 0.02))
    before = model.bonds["state"].copy()
    report = model.couple(crack)
    assert report["removed_links"] > 0
    removed = np.count_nonzero((model.bonds["state"] == 3) & (before == 0))
    assert removed == report["removed_links"]
    # the same crack as a [[dfn]] entry: the same links removed at build
    built = demdfn.Model(config.updated({"solver": {"steps": 10},
                                         "dfn": [{"kind": "single", "length": 0.008,
                                                  "dip": 0.0}]}))
    assert built.coupling["removed_links"] == report["removed_links"]
    assert np.array_equal(built.bonds["state"], model.bonds["state"])
    assert len(built.fractures) == 1
