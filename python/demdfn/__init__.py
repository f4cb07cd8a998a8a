"""demdfn: coupled DEM-DFN models of fractured rock from Python (docs/python.md).

    import demdfn
    config = demdfn.Config.from_file("examples/hex_compression_small.toml")
    model = demdfn.Model(config)
    model.run()
    print(model.state_hash, model.particles["x"].shape)

Configuration errors raise demdfn.ConfigError (a ValueError) with the program's message
'source:line:column: key: rule'; every other error of the library raises demdfn.Error.
Figures: demdfn.plot (matplotlib); studies: demdfn.run_study, demdfn.study.read_tables.
"""
from ._demdfn import (  # noqa: F401
    Config,
    ConfigError,
    CoordinationMap,
    Domain,
    Error,
    FractureSet,
    Model,
    WindowSweep,
    __version__,
    import_fractures,
    run_study,
    set_threads,
    threads,
)
from .config import load_config  # noqa: F401
from . import plot, study  # noqa: F401,E402
