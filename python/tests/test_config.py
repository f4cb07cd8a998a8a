"""demdfn.Config: the same validation and messages from a dict, TOML text or a file."""
import pathlib

import pytest

import demdfn
from conftest import EXAMPLES


def example(name="hex_compression_small.toml"):
    return demdfn.Config.from_file(EXAMPLES / name)


@pytest.mark.parametrize("name", sorted(p.name for p in EXAMPLES.glob("*.toml")))
def test_dict_and_toml_round_trips_give_the_same_config(name):
    config = example(name)
    assert demdfn.Config.from_dict(config.to_dict()) == config
    assert demdfn.Config.from_toml(config.to_toml()) == config
    assert demdfn.load_config(EXAMPLES / name) == config
    assert demdfn.load_config(config.to_dict()) == config


def test_the_dict_holds_every_key_of_every_section_of_the_schema():
    resolved = example().to_dict()
    schema = demdfn.Config.schema()
    arrays = [s["path"] for s in schema if s["array"]]
    for section in schema:
        if any(section["path"] == a or section["path"].startswith(a + ".") for a in arrays):
            continue
        table = resolved
        for part in section["path"].split("."):
            table = table[part]
        for key in section["keys"]:
            if key["default"]:
                assert key["name"] in table, (section["path"], key["name"])


def test_defaults_and_updates():
    default = demdfn.Config()
    assert demdfn.Config.from_dict({}) == default
    changed = default.updated({"solver": {"steps": 17}, "packing": {"radius": 1e-3}})
    assert changed.to_dict()["solver"]["steps"] == 17
    assert changed.to_dict()["packing"]["radius"] == 1e-3
    assert default.to_dict()["solver"]["steps"] != 17  # a copy
    with pytest.raises(demdfn.ConfigError) as e:
        default.updated({"packing": {"radius": -1.0}})
    assert e.value.key == "packing.radius"


# The kinds of bad input the command line is tested with: a value out of its domain, a wrong
# type, an unknown key or table, a bad choice; the dict and the TOML text give the same rule.
BAD = [
    ({"material": {"density": -3.0}}, "[material]\ndensity = -3.0\n", "material.density"),
    ({"sample": {"width": "wide"}}, "[sample]\nwidth = \"wide\"\n", "sample.width"),
    ({"sample": {"widht": 0.1}}, "[sample]\nwidht = 0.1\n", "sample.widht"),
    ({"packing": {"type": "cubic"}}, "[packing]\ntype = \"cubic\"\n", "packing.type"),
    ({"solver": {"steps": -1}}, "[solver]\nsteps = -1\n", "solver.steps"),
    ({"nonsense": {"a": 1}}, "[nonsense]\na = 1\n", "nonsense"),
]


@pytest.mark.parametrize("values,text,key", BAD)
def test_bad_values_raise_config_error_with_the_programs_message(values, text, key):
    with pytest.raises(demdfn.ConfigError) as from_dict:
        demdfn.Config.from_dict(values)
    with pytest.raises(demdfn.ConfigError) as from_text:
        demdfn.Config.from_toml(text, "bad.toml")
    d, t = from_dict.value, from_text.value
    assert d.key == key and t.key == key
    assert d.rule == t.rule and d.rule
    assert str(d) == f"<dict>: {key}: {d.rule}"
    assert t.source == "bad.toml" and t.line >= 1
    assert str(t) == f"bad.toml:{t.line}:{t.column}: {key}: {t.rule}"
    assert isinstance(d, ValueError) and isinstance(d, demdfn.Error)


def test_values_of_no_toml_type_and_bad_documents():
    with pytest.raises(demdfn.ConfigError, match="sample.width"):
        demdfn.Config.from_dict({"sample": {"width": None}})
    with pytest.raises(demdfn.ConfigError, match="keys are strings"):
        demdfn.Config.from_dict({"sample": {1: 2}})
    with pytest.raises(demdfn.ConfigError, match="invalid TOML") as e:
        demdfn.Config.from_toml("[sample\nwidth = 1", "broken.toml")
    assert e.value.line == 1
    with pytest.raises(demdfn.Error, match="no such config file"):
        demdfn.Config.from_file("/nonexistent/x.toml")
    with pytest.raises(TypeError):
        demdfn.load_config(3)


def test_numpy_scalars_are_numbers():
    np = pytest.importorskip("numpy")
    config = demdfn.Config.from_dict({"packing": {"radius": np.float64(7e-4)},
                                      "solver": {"steps": np.int64(12)}})
    assert config.to_dict()["packing"]["radius"] == 7e-4
    assert config.to_dict()["solver"]["steps"] == 12


def test_config_file_errors_name_the_file(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text("[sample]\nwidth = 0.02\n\n[material]\ndensity = -1\n")
    with pytest.raises(demdfn.ConfigError) as e:
        demdfn.Config.from_file(pathlib.Path(path))
    assert e.value.source == str(path) and e.value.line == 5
    assert str(e.value).startswith(f"{path}:5:")
