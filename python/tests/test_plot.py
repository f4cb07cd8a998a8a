"""demdfn.plot returns Axes that can be restyled and combined, for every kind of object."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

import demdfn  # noqa: E402
from conftest import EXAMPLES  # noqa: E402


@pytest.fixture(scope="module")
def cracked():
    return demdfn.Model({"sample": {"width": 0.02, "height": 0.02},
                         "packing": {"type": "hexagonal", "radius": 0.5e-3},
                         "solver": {"steps": 1},
                         "dfn": [{"kind": "single", "length": 0.008, "dip": 20.0}]})


def test_coordination_maps_square_and_hexagonal(cracked, tmp_path):
    fig, (a, b) = plt.subplots(1, 2)
    m = cracked.coordination_map(1.0)
    ax = demdfn.plot.coordination_map(m, ax=a, fractures=cracked.fractures)
    assert ax is a and len(a.images) == 1
    assert np.array_equal(np.ma.filled(a.images[0].get_array(), np.nan), m.values,
                          equal_nan=True)
    assert len(a.collections) == 1  # the fractures
    h = cracked.coordination_map(1.0, measure={"layout": "hexagonal"})
    demdfn.plot.coordination_map(h, ax=b, colorbar=False)
    assert len(b.collections[0].get_paths()) == h.values.size
    fig.savefig(tmp_path / "maps.png")
    assert (tmp_path / "maps.png").stat().st_size > 1000
    plt.close(fig)


def test_error_curve_stress_strain_and_the_model(cracked, tmp_path):
    sweep = cracked.window_sweep(measure={"window_ratios": [0.8, 1.0, 1.2], "grid_phases": 1})
    ax = demdfn.plot.error_curve(sweep)
    assert list(ax.lines[0].get_xdata()) == pytest.approx([0.8, 1.0, 1.2])
    base = demdfn.Config.from_file(EXAMPLES / "paper_single_crack_tension.toml")
    model = demdfn.Model(base.updated({"sample": {"width": 0.02, "height": 0.02},
                                       "solver": {"steps": 300}, "dfn": []}))
    model.run()
    ax = demdfn.plot.stress_strain(model, label="tension")
    x, y = ax.lines[0].get_data()
    assert np.array_equal(x, model.curve["axial_strain"])
    assert np.allclose(y, model.curve["axial_stress"] * 1e-6)
    ax = demdfn.plot.model(cracked)
    assert len(ax.collections) >= 2  # the disks and the fracture
    assert len(ax.collections[0].get_offsets()) == len(cracked.particles["x"])
    ax.figure.savefig(tmp_path / "model.png")
    with pytest.raises(ValueError):
        demdfn.plot.stress_strain(cracked)
    plt.close("all")
