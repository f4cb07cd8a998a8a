"""A micro-parameter sweep: the bonds' tensile strength against the sample's tensile response.

Each value is one model of the paper's single-crack tension sample without its crack (the
config of examples/paper_single_crack_tension.toml with the strength replaced), run in this
process; the table gives the peak stress reached and Young's modulus, and the figure overlays
the stress-strain curves.

    /usr/bin/python3 examples/python/micro_parameter_sweep.py --steps 20000 --out sweep.png
"""
import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import demdfn  # noqa: E402

EXAMPLES = pathlib.Path(__file__).resolve().parents[1]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--strengths", type=float, nargs="+", default=[10e6, 20e6, 30e6],
                        help="bond tensile strengths (Pa)")
    parser.add_argument("--steps", type=int, default=20000, help="steps per model")
    parser.add_argument("--size", type=float, default=0.02, help="sample width and height (m)")
    parser.add_argument("--out", default="micro_parameter_sweep.png", help="figure (PNG)")
    args = parser.parse_args()

    base = demdfn.Config.from_file(EXAMPLES / "paper_single_crack_tension.toml").updated({
        "sample": {"width": args.size, "height": args.size},
        "solver": {"steps": args.steps},
        "dfn": [], "stage": []})
    ax = plt.figure(figsize=(6, 4)).add_subplot()
    print(f"{'strength (MPa)':>15} {'max stress (MPa)':>17} {'E (GPa)':>9} {'cracks':>7}")
    for strength in args.strengths:
        model = demdfn.Model(base.updated({"material": {"bond": {"tensile_strength": strength}}}))
        model.run()
        results = model.test_results()
        print(f"{strength * 1e-6:15.1f} {results['max_stress_pa'] * 1e-6:17.3f} "
              f"{results['youngs_modulus_pa'] * 1e-9:9.2f} {len(model.cracks['x']):7d}")
        demdfn.plot.stress_strain(model, ax=ax, label=f"sigma_c = {strength * 1e-6:g} MPa")
    ax.set_title("bond tensile strength sweep")
    ax.figure.savefig(args.out, dpi=120, bbox_inches="tight")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
