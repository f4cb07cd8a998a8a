"""demdfn.Model: the program's bits, numpy views, Ctrl-C, checkpoints and errors."""
import _thread
import gc
import threading

import numpy as np
import pytest

import demdfn
from conftest import EXAMPLES, golden_hashes, run_program, summary_of


def small(steps=300, name="hex_compression_small.toml"):
    return demdfn.Config.from_file(EXAMPLES / name).updated({"solver": {"steps": steps}})


@pytest.mark.parametrize("name", ["hex_compression_small", "hex_tension_grips"])
def test_a_whole_example_run_gives_the_golden_state_hash(name):
    model = demdfn.Model(demdfn.Config.from_file(EXAMPLES / f"{name}.toml"), threads=2)
    model.run()
    assert model.state_hash == golden_hashes()[f"example/{name}"]
    assert model.summary()["state_hash"] == f"{model.state_hash:016x}"


def test_results_equal_the_programs_on_the_same_config(program, tmp_path):
    config = small(250, "polydisperse_disc.toml")
    path = tmp_path / "config.toml"
    path.write_text(config.to_toml())
    done = run_program(program, "run", path, "--out", tmp_path / "run", "--threads", 1)
    assert done.returncode == 0, done.stderr
    expected = summary_of(tmp_path / "run")
    model = demdfn.Model(demdfn.Config.from_file(path), threads=1)
    model.run()
    assert f"{model.state_hash:016x}" == expected["state_hash"]
    got = model.summary()
    for key in ("particles", "bonds", "cracks", "energy"):
        assert got[key] == expected[key], key
    assert model.step_count == 250


def test_steps_in_chunks_threads_and_callbacks_give_the_same_bits():
    one = demdfn.Model(small(), threads=1)
    one.run()
    chunks = demdfn.Model(small(), threads=2)
    for _ in range(3):
        chunks.step(100)
    assert chunks.step_count == 300 and chunks.state_hash == one.state_hash
    seen = []
    called = demdfn.Model(small(), threads=2)
    called.run(callback=lambda m: seen.append(m.step_count), every=70)
    assert seen == [70, 140, 210, 280, 300] and called.state_hash == one.state_hash
    stopped = demdfn.Model(small())
    assert stopped.run(callback=lambda m: m.step_count < 100, every=50) == 100


def test_particle_and_bond_fields_are_read_only_live_views():
    model = demdfn.Model(small())
    p, b = model.particles, model.bonds
    n, m = model.summary()["particles"], model.summary()["bonds"]
    for name, array in p.items():
        assert array.shape == (n,), name
        assert not array.flags.writeable and not array.flags.owndata, name
    for name, array in b.items():
        assert array.shape == (m,), name
    assert p["x"].dtype == np.float64 and p["type"].dtype == np.uint8
    assert p["group"].dtype == np.int32 and b["i"].dtype == np.int32
    assert b["state"].dtype == np.uint8 and set(np.unique(b["state"])) <= {0}
    with pytest.raises(ValueError):
        p["x"][0] = 1.0
    # zero-copy: two reads are the same memory, and they follow the model as it steps
    assert np.shares_memory(p["x"], model.particles["x"])
    y0 = np.array(p["y"])
    model.step(50)
    assert not np.array_equal(y0, p["y"])
    assert np.array_equal(p["y"], model.particles["y"])
    # the radii are the packing's, the bonds join distinct particles
    assert np.all(p["radius"] > 0) and np.all(b["i"] != b["j"])
    assert np.all((b["i"] >= 0) & (b["i"] < n))


def test_views_keep_the_model_alive():
    model = demdfn.Model(small())
    model.step(20)
    x = model.particles["x"]
    expected = np.array(x)
    del model
    gc.collect()
    junk = [np.ones(len(expected)) for _ in range(50)]  # reuse freed memory, if any
    assert np.array_equal(x, expected) and len(junk) == 50


def test_copies_contacts_cracks_curve_walls():
    model = demdfn.Model(small(600))
    model.run()
    c = model.contacts
    assert c["i"].dtype == np.int32 and c["fn"].dtype == np.float64
    assert c["fn"].flags.owndata and len({len(v) for v in c.values()}) == 1
    assert np.all(c["i"] < c["j"])
    cracks = model.cracks
    assert len(cracks["x"]) == model.summary()["cracks"]["total"]
    walls = model.walls
    assert [w["name"] for w in walls] == ["bottom", "top"]
    assert model.curve is None  # this example has walls, no [test]
    counts = model.contact_counts()
    assert counts.dtype == np.int32 and counts.shape == (model.summary()["particles"],)
    assert np.all(model.contact_counts("bonds-only") <= counts)
    with pytest.raises(ValueError, match="unknown count rule"):
        model.contact_counts("nonsense")
    energy = model.energy()
    assert energy["kinetic"] >= 0 and energy["boundary_work"] != 0


def test_ctrl_c_stops_a_run_which_then_continues_bit_for_bit():
    model = demdfn.Model(small(10**9))
    timer = threading.Timer(0.3, _thread.interrupt_main)
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        model.run(every=50)
    timer.join()
    stopped_at = model.step_count
    assert 0 < stopped_at < 10**9 and stopped_at % 50 == 0  # between chunks
    model.step(30)
    fresh = demdfn.Model(small(10**9))
    fresh.run(until=stopped_at + 30)
    assert fresh.state_hash == model.state_hash


def test_checkpoint_and_resume_continue_bit_for_bit(tmp_path, program):
    straight = demdfn.Model(small(400))
    straight.run()
    first = demdfn.Model(small(400))
    first.run(until=200)
    first.checkpoint(tmp_path / "half")
    resumed = demdfn.Model.resume(tmp_path / "half")
    assert resumed.step_count == 200
    resumed.run()
    assert resumed.state_hash == straight.state_hash
    # the program continues the same checkpoint to the same bits
    done = run_program(program, "run", "--resume", tmp_path / "half", "--threads", 2)
    assert done.returncode == 0, done.stderr
    assert summary_of(tmp_path / "half")["state_hash"] == f"{straight.state_hash:016x}"


def test_bad_input_raises_python_exceptions(tmp_path):
    with pytest.raises(demdfn.ConfigError, match="packing.radius"):
        demdfn.Model({"packing": {"radius": -1e-3}})
    with pytest.raises(TypeError):
        demdfn.Model(42)
    with pytest.raises(demdfn.Error, match="not a demdfn run folder"):
        demdfn.Model.resume(tmp_path / "nothing")
    folder = tmp_path / "corrupt"
    demdfn.Model(small()).checkpoint(folder)
    data = (folder / "checkpoint.bin").read_bytes()
    (folder / "checkpoint.bin").write_bytes(data[: len(data) // 2])
    with pytest.raises(demdfn.Error, match="checkpoint"):
        demdfn.Model.resume(folder)
    other = tmp_path / "other"
    demdfn.Model(small()).checkpoint(other)
    (other / "config.toml").write_text(small(999).to_toml())
    with pytest.raises(demdfn.Error, match="checkpoint"):
        demdfn.Model.resume(other)


def test_help_documents_every_method():
    for name, member in vars(demdfn.Model).items():
        if name.startswith("_"):
            continue
        assert member.__doc__ and member.__doc__.strip(), name
    assert "zero-copy" in demdfn.Model.__doc__
