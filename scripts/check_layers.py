#!/usr/bin/python3
"""Checks that no #include runs up the layers of src/ (ARCHITECTURE.md, "Layers").

Each folder of src/ sits in one layer; a file may include its own folder and the folders of
lower layers, never a folder of its own layer or of a higher one, so no folder cycle can form.
apps/, tests/, bench/ and python/ sit above everything. A folder of src/ that is not in LAYERS is an
error too: a new folder gets its place here (and in ARCHITECTURE.md) when it is made.

Usage: scripts/check_layers.py [--edges] [--root DIR]
  --edges  print the folder edges (includes from one folder into another) and their counts
  --root   check the tree at DIR instead of this repository
Exit status 1 with one line per violation: "FILE:LINE: includes FOLDER/... (layer ...)".
"""
import pathlib
import re
import sys

# Lowest first. Folders in one layer do not include each other.
LAYERS = [
    ["core"],                       # vectors, errors, rng, hashing, CSR, columns, threads, grid
    ["io", "plot", "raster"],       # formats, figures and rasters that know nothing of the model
    ["dfn", "particles"],           # fracture networks; disks and regular packings
    ["bonds", "dfn_figures"],       # bond store, law and creation; figures of fracture networks
    ["contact"],                    # contact lists, laws, walls, joint set, contact parameters
    ["measure"],                    # coordination numbers and windows on a model's stores
    ["solver", "inversion", "imaging"],  # the model and its step; map inversion; image -> DFN
    ["coupling", "lab"],            # DFN inserted into a model; laboratory tests
    ["output"],                     # writers of models, maps, sweeps, curves; stage measurement
    ["config"],                     # typed configuration: descriptors, reader, writer, docs
    ["job"],                        # one run into a folder
    ["study"],                      # the paper's studies
]
TOP = {"apps", "tests", "bench", "python"}  # may include any folder of src/

INCLUDE = re.compile(r'^\s*#\s*include\s+"([a-z_0-9]+)/')


def layer_of():
    rank = {}
    for level, folders in enumerate(LAYERS):
        for folder in folders:
            rank[folder] = level
    return rank


def source_files(root):
    for top in ["src", "apps", "tests", "bench", "python"]:
        base = root / top
        if not base.is_dir():
            continue
        for path in sorted(base.rglob("*")):
            if path.suffix in {".hpp", ".cpp", ".h", ".in"} and path.is_file():
                yield path


def owner(root, path):
    rel = path.relative_to(root).parts
    if rel[0] == "src":
        return rel[1] if len(rel) > 2 else None
    return rel[0]


def main():
    root = pathlib.Path(__file__).resolve().parent.parent
    args = sys.argv[1:]
    if "--root" in args:
        root = pathlib.Path(args[args.index("--root") + 1]).resolve()
    rank = layer_of()
    errors, edges = [], {}
    for folder in sorted(p.name for p in (root / "src").iterdir() if p.is_dir()):
        if folder not in rank:
            errors.append(f"src/{folder}/: folder has no layer (add it to scripts/check_layers.py)")
    for path in source_files(root):
        me = owner(root, path)
        if me is None:
            continue
        for number, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
            match = INCLUDE.match(line)
            if not match:
                continue
            target = match.group(1)
            if target not in rank or target == me:
                continue  # a system-style path, a sibling file, or the folder itself
            edges[(me, target)] = edges.get((me, target), 0) + 1
            if me in TOP:
                continue
            if me not in rank:
                continue  # reported above
            if rank[target] >= rank[me]:
                where = path.relative_to(root)
                errors.append(
                    f"{where}:{number}: includes {target}/ (layer {rank[target]}) from {me}/ "
                    f"(layer {rank[me]}): an include may only run down the layers")
    if "--edges" in args:
        for (a, b), n in sorted(edges.items()):
            print(f"{a} -> {b}: {n}")
    for e in errors:
        print(e)
    if errors:
        print(f"check_layers: {len(errors)} violation(s); the layers are listed in "
              "scripts/check_layers.py and ARCHITECTURE.md")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
