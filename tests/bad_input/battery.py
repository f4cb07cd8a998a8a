#!/usr/bin/python3
"""The bad-input battery: every case runs the program on one bad input and checks the exit
code and the words of its message (issue "bad input never crashes").

Usage: battery.py DEMDFN WORKDIR [TABLE.tsv ...]   (default: every cli_*.tsv beside this file)

A table line is   EXIT <TAB> WORDS <TAB> INPUT
  EXIT   the expected exit code (0 for inputs that must be accepted)
  WORDS  words the output must hold, separated by ' ; ' (case-sensitive); '-' for none
  INPUT  cli tables: the arguments (shell words), with {w} the work folder of fixtures;
         config tables (name config_*.tsv): a TOML text with \\n for new lines, written to a
         file and checked with `demdfn validate FILE`
Every case also fails when the program dies of a signal, runs past 60 s, or prints
"internal error" (a bug, never the user's input). Lines starting with '#' are comments.
"""
import concurrent.futures
import os
import shlex
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
TIMEOUT_S = 60


def make_fixtures(demdfn, w):
    """Files that are not what they seem, and a few good ones to point at."""
    w.mkdir(parents=True, exist_ok=True)
    (w / "folder").mkdir(exist_ok=True)
    (w / "folder.txt").mkdir(exist_ok=True)
    (w / "folder.toml").mkdir(exist_ok=True)
    (w / "folder.bin").mkdir(exist_ok=True)
    (w / "folder.png").mkdir(exist_ok=True)
    for name in ["empty.txt", "empty.csv", "empty.json", "empty.geojson", "empty.toml",
                 "empty.bin", "empty.png", "empty.jpg", "empty.shp", "empty.gpkg", "empty.tif"]:
        (w / name).write_bytes(b"")
    noise = bytes((k * 7919 + 13) % 256 for k in range(4096))
    for name in ["noise.txt", "noise.csv", "noise.json", "noise.geojson", "noise.bin",
                 "noise.png", "noise.jpg", "noise.toml", "noise.shp", "noise.gpkg", "noise.tif"]:
        (w / name).write_bytes(noise)
    (w / "blank.txt").write_text("\n\n  \n\n")
    (w / "header.csv").write_text("x1,y1,x2,y2\n")
    png = (HERE.parent.parent / "examples" / "images" / "case1_crossed.png").read_bytes()
    (w / "good.png").write_bytes(png)
    (w / "half.png").write_bytes(png[: len(png) // 2])
    (w / "head.png").write_bytes(png[:40])
    (w / "png_as.jpg").write_bytes(png)
    (w / "text_as.png").write_text("P2\n2 2\n255\n0 0 0 0\n")
    jpg = (HERE / "fixtures" / "crossed.jpg").read_bytes()
    (w / "good.jpg").write_bytes(jpg)
    (w / "half.jpg").write_bytes(jpg[: len(jpg) // 2])
    (w / "traces.txt").write_text("0.1 0.1 0.5 0.5\n0.2 0.8 0.9 0.1\n")
    (w / "one.csv").write_text("x1,y1,x2,y2\n0.002,0.002,0.008,0.008\n")
    (w / "far.csv").write_text("x1,y1,x2,y2\n50,50,60,60\n")
    (w / "json_as.txt").write_text('{"type": "FeatureCollection", "features": []}\n')
    (w / "empty_fc.geojson").write_text('{"type": "FeatureCollection", "features": []}\n')
    (w / "cut.geojson").write_text('{"type": "FeatureCollection", "features": [{"type": ')
    (w / "out_file").write_text("a file where a folder is wanted\n")
    (w / "state_dir").mkdir(exist_ok=True)
    (w / "state_dir" / "state.bin").mkdir(exist_ok=True)
    for name, text in CONFIGS.items():
        (w / name).write_text(text)
    make_state(demdfn, w)
    # Run folders to resume whose checkpoint is damaged, or a folder.
    for name, damage in [("resume_noise", "noise"), ("resume_dir", "dir"), ("resume_half", "half")]:
        d = w / name
        d.mkdir(exist_ok=True)
        (d / "config.toml").write_text((w / "tiny_run" / "config.toml").read_text())
        cp = d / "checkpoint.bin"
        if damage == "dir":
            cp.mkdir(exist_ok=True)
        elif damage == "noise":
            cp.write_bytes(noise)
        else:
            cp.write_bytes((w / "state_half.bin").read_bytes())


def make_state(demdfn, w):
    """A saved model state of a tiny run (measure / invert need one), and its folder."""
    cfg = w / "tiny.toml"
    cfg.write_text(TINY)
    run = w / "tiny_run"
    if not (run / "checkpoint.bin").exists():
        subprocess.run([demdfn, "run", str(cfg), "--out", str(run), "--quiet"], check=True,
                       capture_output=True, timeout=120)
    data = (run / "checkpoint.bin").read_bytes()
    (w / "state.bin").write_bytes(data)
    (w / "state_half.bin").write_bytes(data[: len(data) // 2])
    (w / "state_head.bin").write_bytes(data[:20])
    flipped = bytearray(data)
    flipped[len(flipped) // 2] ^= 0xFF
    (w / "state_flip.bin").write_bytes(bytes(flipped))


# Configurations the cli tables name ({w}/NAME).
CONFIGS = {
    "empty.toml": "",
    "threads.toml": "[solver]\nthreads = 100000\n",
    "radius_1e-12.toml": "[sample]\nwidth = 1.0\nheight = 1.0\n[packing]\nradius = 1e-12\n",
    "radius_1e-6.toml": "[sample]\nwidth = 1.0\nheight = 1.0\n[packing]\nradius = 1e-6\n",
    "width_1e308.toml": "[sample]\nwidth = 1e308\n",
    "dfn_missing.toml": '[[dfn]]\nkind = "file"\npath = "missing.csv"\n',
    "dfn_noise.toml": '[[dfn]]\nkind = "file"\npath = "noise.csv"\n',
    "dfn_folder.toml": '[[dfn]]\nkind = "file"\npath = "folder.txt"\n',
    "dfn_far.toml": '[[dfn]]\nkind = "file"\npath = "far.csv"\n',
    "dfn_empty.toml": '[[dfn]]\nkind = "file"\npath = "empty.csv"\n',
    "dfn_image_half.toml": '[[dfn]]\nkind = "image"\npath = "half.png"\n',
    "dfn_image_noise.toml": '[[dfn]]\nkind = "image"\npath = "noise.png"\n',
    "dfn_image_missing.toml": '[[dfn]]\nkind = "image"\npath = "nothere.png"\n',
    "steps_big.toml": "[solver]\nsteps = 1000000000001\n",
    "work_big.toml": "[sample]\nwidth = 0.1\nheight = 0.1\n[packing]\nradius = 0.5e-4\n"
                     "[solver]\nsteps = 1000000000000\n",
}

TINY = """[sample]
width = 0.01
height = 0.01
[packing]
radius = 0.5e-3
[solver]
steps = 10
[output]
vtk_interval = 0
"""


def tables(args):
    if args:
        return [Path(a) for a in args]
    return sorted(HERE.glob("cli_*.tsv"))


def run_case(demdfn, w, table, number, line):
    parts = line.split("\t")
    if len(parts) != 3:
        return f"{table.name}:{number}: expected 3 tab-separated columns, got {len(parts)}"
    code, words, text = int(parts[0]), parts[1].strip(), parts[2]
    if table.name.startswith("config_"):
        cfg = w / f"{table.stem}_{number}.toml"
        cfg.write_text(text.replace("\\n", "\n").replace("{w}", str(w)))
        argv = ["validate", str(cfg)]
    else:
        argv = [a.replace("{w}", str(w)) for a in shlex.split(text)]
    try:
        p = subprocess.run([demdfn] + argv, capture_output=True, text=True, errors="replace",
                           timeout=TIMEOUT_S, cwd=w)
    except subprocess.TimeoutExpired:
        return f"{table.name}:{number}: ran past {TIMEOUT_S} s: {text}"
    out = p.stdout + p.stderr
    where = f"{table.name}:{number}: {text}\n    exit {p.returncode}, output: {out.strip()[:600]}"
    if p.returncode < 0:
        return f"killed by signal {-p.returncode}: {where}"
    if "internal error" in out:
        return f"internal error: {where}"
    if p.returncode != code:
        return f"expected exit {code}: {where}"
    if words != "-":
        missing = [x for x in words.split(" ; ") if x not in out]
        if missing:
            return f"missing {missing}: {where}"
    return None


def main():
    demdfn, w = str(Path(sys.argv[1]).resolve()), Path(sys.argv[2]).resolve()
    make_fixtures(demdfn, w)
    jobs, per_table = [], {}
    for table in tables(sys.argv[3:]):
        lines = [(number, line) for number, line in
                 enumerate(table.read_text().splitlines(), start=1)
                 if line.strip() and not line.startswith("#")]
        per_table[table.name] = len(lines)
        jobs += [(table, number, line) for number, line in lines]
    count = len(jobs)
    # Two at a time: each case is a short process, mostly start-up.
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        results = pool.map(lambda j: run_case(demdfn, w, *j), jobs)
        failures = [f for f in results if f]
    for name, n in per_table.items():
        print(f"{name}: {n} cases")
    print(f"{count} cases, {len(failures)} failed")
    for f in failures:
        print("FAIL", f)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
