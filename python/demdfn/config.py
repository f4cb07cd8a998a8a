"""Reading a configuration from whatever a script holds."""
import os

from ._demdfn import Config


def load_config(value, source=None):
    """A demdfn.Config from a Config, a dict, a path (str or os.PathLike to a .toml file) or
    TOML text; bad keys or values raise demdfn.ConfigError."""
    if isinstance(value, Config):
        return value
    if isinstance(value, dict):
        return Config.from_dict(value, source or "<dict>")
    if isinstance(value, os.PathLike) or (
            isinstance(value, str) and "\n" not in value and value.endswith(".toml")):
        return Config.from_file(os.fspath(value))
    if isinstance(value, str):
        return Config.from_toml(value, source or "<string>")
    raise TypeError(f"expected a Config, dict, path or TOML text, got {value!r}")
