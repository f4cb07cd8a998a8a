"""The paper's studies from Python: run one (demdfn.run_study) and read its tables.

    import demdfn
    demdfn.run_study("single-crack", "runs/sc", quick=True, lengths=[0.015], dips=[0])
    tables = demdfn.study.read_tables("runs/sc")
    curves = tables["error_curves"]          # a numpy structured array, one field per column
    print(curves["ratio"], curves["dfn_error"])

docs/studies.md lists every table and its columns.
"""
import json
import pathlib

import numpy as np

from ._demdfn import run_study  # noqa: F401


def read_table(path):
    """A CSV table of a study (or of a run) as a numpy structured array: one field per
    column, numbers as float or int, text as str, empty cells as NaN (numbers) or ''."""
    table = np.genfromtxt(path, delimiter=",", names=True, dtype=None, encoding="utf-8",
                          autostrip=True, missing_values="", filling_values=np.nan)
    return np.atleast_1d(table)


def read_tables(folder):
    """Every table of a study folder: {'error_curves': array, 'optimal_windows': array,
    'models': array, ..., 'summary': dict (summary.json)}."""
    folder = pathlib.Path(folder)
    if not folder.is_dir():
        raise FileNotFoundError(f"no study folder '{folder}'")
    tables = {p.stem: read_table(p) for p in sorted(folder.glob("*.csv"))}
    summary = folder / "summary.json"
    if summary.exists():
        tables["summary"] = json.loads(summary.read_text())
    return tables
