#!/usr/bin/env python3
"""Plot of the confined uniaxial compression of the bed: axial stress against axial strain,
the simulated curve with the measured and the fitted ones, and the porosity.

    python3 tools/plots/plot_compression.py compression.csv [--fitted FILE] [--measured FILE]
                                            [--out DIR]

compression.csv (docs/outputs.md): axial_strain,axial_stress_MPa,porosity.  --fitted (the curve
of the calibrated kn, ks) and --measured (the user's test) need axial_strain,axial_stress_MPa.
Writes compression.png into --out (default: the CSV's folder).
"""
import argparse
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import plot_common as pc  # noqa: E402
from plot_common import np, plt  # noqa: E402

CURVE = ("axial_strain", "axial_stress_MPa")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("compression", type=pathlib.Path)
    parser.add_argument("--fitted", type=pathlib.Path, help="fitted curve (CSV)")
    parser.add_argument("--measured", type=pathlib.Path, help="measured curve (CSV)")
    parser.add_argument("--out", type=pathlib.Path)
    args = parser.parse_args()
    simulated = pc.read_table(args.compression, CURVE)
    has_porosity = isinstance(simulated.get("porosity"), np.ndarray)
    fig, axes = plt.subplots(1, 2 if has_porosity else 1, figsize=(12.0 if has_porosity else 7.5, 4.8),
                             squeeze=False)
    curve = axes[0, 0]
    curve.plot(simulated["axial_strain"], simulated["axial_stress_MPa"], "C0-", lw=1.8,
               label=f"DEM ({args.compression.name})")
    if args.fitted:
        fitted = pc.read_table(args.fitted, CURVE)
        curve.plot(fitted["axial_strain"], fitted["axial_stress_MPa"], "C1--", lw=1.6,
                   label=f"fitted ({args.fitted.name})")
    if args.measured:
        measured = pc.read_table(args.measured, CURVE)
        curve.plot(measured["axial_strain"], measured["axial_stress_MPa"], "ko", ms=4,
                   label=f"measured ({args.measured.name})")
    curve.set_xlabel("axial strain (-)")
    curve.set_ylabel("axial stress (MPa)")
    curve.set_title("Confined uniaxial compression of the bed")
    curve.legend(loc="upper left")
    if has_porosity:
        porosity = axes[0, 1]
        porosity.plot(simulated["axial_strain"], simulated["porosity"], "C2-", lw=1.6, label="DEM")
        porosity.set_xlabel("axial strain (-)")
        porosity.set_ylabel("porosity (-)")
        porosity.set_title("Porosity of the bed")
        porosity.legend(loc="best")
    written = []
    pc.save(fig, args.out or args.compression.parent, "compression.png", written)
    return written


if __name__ == "__main__":
    pc.run_main(main)
