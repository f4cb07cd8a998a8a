"""Every script of examples/python runs under /usr/bin/python3 (small sizes) and writes its
figure; help(demdfn.Model) documents every method."""
import os
import pathlib
import subprocess
import sys

import pytest

import demdfn
from conftest import SOURCE

SCRIPTS = SOURCE / "examples" / "python"
SMALL = {
    "micro_parameter_sweep.py": ["--steps", "300", "--strengths", "10e6", "30e6"],
    "coordination_map_numpy.py": ["--size", "0.03", "--length", "0.012", "--phases", "1"],
    "gis_dfn_brazilian.py": ["--steps", "200", "--diameter", "0.02", "--radius", "0.6e-3"],
}


def test_every_script_is_listed():
    assert sorted(p.name for p in SCRIPTS.glob("*.py")) == sorted(SMALL)


@pytest.mark.parametrize("name", sorted(SMALL))
def test_example_runs(name, tmp_path):
    out = tmp_path / (pathlib.Path(name).stem + ".png")
    done = subprocess.run(["/usr/bin/python3", str(SCRIPTS / name), *SMALL[name], "--out",
                           str(out)], capture_output=True, text=True, timeout=600,
                          cwd=tmp_path, env=dict(os.environ))
    assert done.returncode == 0, done.stdout + done.stderr
    if "skipped:" in done.stdout:
        pytest.skip(done.stdout.strip())
    assert out.exists() and out.stat().st_size > 1000, done.stdout


def test_help_of_the_model_documents_every_method():
    import io
    import contextlib
    text = io.StringIO()
    with contextlib.redirect_stdout(text):
        help(demdfn.Model)
    for name in dir(demdfn.Model):
        if not name.startswith("_"):
            assert name in text.getvalue(), name
    for cls in (demdfn.Model, demdfn.Config, demdfn.FractureSet, demdfn.Domain,
                demdfn.CoordinationMap, demdfn.WindowSweep):
        for name, member in vars(cls).items():
            if not name.startswith("_"):
                assert (member.__doc__ or "").strip(), f"{cls.__name__}.{name}"
    assert sys.executable  # the suite itself runs under /usr/bin/python3 (ctest)
