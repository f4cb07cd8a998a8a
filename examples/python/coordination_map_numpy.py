"""A coordination map into numpy and matplotlib: one crack in a bonded sample, the map of
one window size as a 2D array with its grid, and the error curve of the window sweep.

    /usr/bin/python3 examples/python/coordination_map_numpy.py --ratio 0.9 --out map.png
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import demdfn  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", type=float, default=0.05, help="sample width and height (m)")
    parser.add_argument("--length", type=float, default=0.02, help="crack length (m)")
    parser.add_argument("--dip", type=float, default=30.0, help="crack dip (degrees)")
    parser.add_argument("--ratio", type=float, default=0.9, help="window size R_w / 2R")
    parser.add_argument("--phases", type=int, default=4, help="grid phases of the sweep")
    parser.add_argument("--out", default="coordination_map.png", help="figure (PNG)")
    args = parser.parse_args()

    model = demdfn.Model({
        "sample": {"width": args.size, "height": args.size},
        "packing": {"type": "hexagonal", "radius": 0.5e-3},
        "solver": {"steps": 1},
        "dfn": [{"kind": "single", "length": args.length, "dip": args.dip}]})
    print(model, "-", model.coupling["removed_links"], "links removed by the crack")

    cmap = model.coordination_map(args.ratio, invert=True)
    values = cmap.values  # (ny, nx) numpy array; cmap.x, cmap.y: the window centres
    print(f"map {values.shape}: mean {np.nanmean(values):.3f}, min {np.nanmin(values):.3f}, "
          f"R_w = {cmap.radius * 1e3:.2f} mm")
    inside = np.where(cmap.usable == 1, values, np.nan)  # windows clear of the boundary
    lowest = np.unravel_index(np.nanargmin(inside), values.shape)
    print(f"lowest window at x = {cmap.x[lowest]:.4f} m, y = {cmap.y[lowest]:.4f} m")
    print(f"this map's crack length error: {cmap.inversion['dfn_relative_length_error']:.3f}")
    np.save(args.out.rsplit(".", 1)[0] + ".npy", values)

    sweep = model.window_sweep(measure={"window_ratios": [0.6, 0.8, 1.0, 1.2, 1.4],
                                        "grid_phases": args.phases})
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.5))
    demdfn.plot.coordination_map(cmap, ax=left, fractures=model.fractures)
    demdfn.plot.error_curve(sweep, ax=right)
    print(f"optimal window R_w/2R: {sweep.optimal['tolerance_ratio']:.2f}")
    fig.savefig(args.out, dpi=120, bbox_inches="tight")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
