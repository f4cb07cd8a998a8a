"""A DFN from a GIS file coupled into a Brazilian test.

The traces of a GIS map (default: fractopo's KB7 map, EPSG:3067, at ../shared/data/fractopo/
relative to the repository, or any file given with --traces: .geojson, .gpkg, .shp) are
scaled into the disc, written as a demdfn JSON file and inserted as a [[dfn]] entry
(kind = "file", clipped to the disc); the disc is then loaded between two platens.

    /usr/bin/python3 examples/python/gis_dfn_brazilian.py --steps 20000 --out brazilian.png
"""
import argparse
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import demdfn  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]
KB7 = ROOT.parent / "shared" / "data" / "fractopo" / "KB7_traces.geojson"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--traces", default=str(KB7), help="GIS trace map")
    parser.add_argument("--diameter", type=float, default=0.05, help="disc diameter (m)")
    parser.add_argument("--radius", type=float, default=0.5e-3, help="particle radius (m)")
    parser.add_argument("--steps", type=int, default=20000)
    parser.add_argument("--out", default="gis_dfn_brazilian.png", help="figure (PNG)")
    args = parser.parse_args()
    traces = pathlib.Path(args.traces)
    if not traces.exists():
        print(f"skipped: no trace map at {traces} (give --traces FILE)")
        return 0

    network, report = demdfn.import_fractures(traces)
    print(f"read {report['fractures']} traces from {traces.name}, CRS {report['crs']}")
    stats = network.statistics()
    print(f"map P21 = {stats['p21']:.3g} 1/m over {stats['area_source']}")
    d = args.diameter
    fitted = network.transformed(fit=(d, d))
    dfn_file = pathlib.Path(args.out).with_suffix(".dfn.json").resolve()
    fitted.write(dfn_file)

    model = demdfn.Model({
        "sample": {"shape": "disc", "diameter": d},
        "packing": {"type": "hexagonal", "radius": args.radius},
        "material": {"density": 2650.0,
                     "contact": {"modulus": 20e9, "stiffness_ratio": 2.5, "friction": 0.5},
                     "bond": {"modulus": 20e9, "stiffness_ratio": 2.5,
                              "tensile_strength": 20e6, "cohesion": 40e6}},
        "dfn": [{"kind": "file", "path": str(dfn_file), "clip": True}],
        "test": {"type": "brazilian"},
        "solver": {"steps": args.steps}})
    print(model, "-", len(model.fractures), "fractures in the disc,",
          model.coupling["removed_links"], "links removed")
    model.run()
    results = model.test_results()
    print(f"after {model.step_count} steps: max stress {results['max_stress_pa'] * 1e-6:.3f} MPa, "
          f"{len(model.cracks['x'])} bond breaks")

    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 5))
    demdfn.plot.model(model, ax=left)
    demdfn.plot.stress_strain(model, ax=right)
    right.set_title("Brazilian test: sigma_t = 2F / (pi D t)")
    fig.savefig(args.out, dpi=120, bbox_inches="tight")
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
