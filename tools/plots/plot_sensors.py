#!/usr/bin/env python3
"""Plots of the DEM pressure-transfer test: wall (radial) and bottom (axial) sensor pressures
per load, with Janssen's exponential fitted to the wall pressures.

    python3 tools/plots/plot_sensors.py sensors.csv [--out DIR] [--diameter-mm D]

sensors.csv (docs/outputs.md): load_MPa,sensor,kind,position_mm,pressure_MPa; kind `radial` =
wall sensor at height position_mm above the bottom, `axial` = bottom sensor at distance
position_mm from the axis.  Janssen: p(z) = p0 exp(-4 mu K z / D) at depth z below the
loaded top; with height h = H - z above the bottom, ln p is linear in h with slope
+4 mu K / D, so a least-squares line through (h, ln p) gives 4 mu K / D without knowing the
bed height H.  Prints one line per load:
    janssen load_MPa=<v> four_mu_K_over_D_per_mm=<v> p_at_top_sensor_MPa=<v> [mu_K=<v>]
(mu_K with --diameter-mm, the cylinder's inner diameter).  Writes sensors.png into --out
(default: the CSV's folder).
"""
import argparse
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import plot_common as pc  # noqa: E402
from plot_common import np, plt  # noqa: E402

COLUMNS = ("load_MPa", "sensor", "kind", "position_mm", "pressure_MPa")


def janssen_fit(height_mm, pressure_MPa):
    """(4 mu K / D [1/mm], ln p intercept) of ln p = a + b h over the positive pressures, or
    None when fewer than two remain."""
    keep = pressure_MPa > 0
    if np.count_nonzero(keep) < 2 or np.ptp(height_mm[keep]) == 0:
        return None
    slope, intercept = np.polyfit(height_mm[keep], np.log(pressure_MPa[keep]), 1)
    return slope, intercept


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("sensors", type=pathlib.Path)
    parser.add_argument("--out", type=pathlib.Path)
    parser.add_argument("--diameter-mm", type=float, help="cylinder inner diameter, to print mu*K")
    args = parser.parse_args()
    table = pc.read_table(args.sensors, COLUMNS)
    if not isinstance(table["kind"], list):
        raise pc.PlotInputError(f"{args.sensors}: column kind must hold radial/axial")
    kinds = np.array(table["kind"])
    unknown = sorted(set(kinds) - {"radial", "axial"})
    if unknown:
        raise pc.PlotInputError(f"{args.sensors}: unknown sensor kind(s) {', '.join(unknown)}; "
                                "expected radial or axial")
    loads = np.unique(table["load_MPa"])
    colours = [f"C{i % 10}" for i in range(len(loads))]
    fig, (wall, bottom) = plt.subplots(1, 2, figsize=(12.0, 4.8))
    for load, colour in zip(loads, colours):
        rows = (table["load_MPa"] == load) & (kinds == "radial")
        height, pressure = table["position_mm"][rows], table["pressure_MPa"][rows]
        order = np.argsort(height)
        wall.plot(height[order], pressure[order], "o", color=colour, label=f"P = {load:g} MPa")
        fit = janssen_fit(height, pressure)
        if fit is not None:
            slope, intercept = fit
            line = np.linspace(height.min(), height.max(), 100)
            wall.plot(line, np.exp(intercept + slope * line), "-", color=colour, lw=1.0,
                      label=f"Janssen fit, 4μK/D = {slope:.4g} 1/mm")
            text = (f"janssen load_MPa={load:g} four_mu_K_over_D_per_mm={slope:.6g} "
                    f"p_at_top_sensor_MPa={np.exp(intercept + slope * height.max()):.6g}")
            if args.diameter_mm:
                text += f" mu_K={slope * args.diameter_mm / 4:.6g}"
            print(text)
        else:
            print(f"janssen load_MPa={load:g}: fewer than two positive wall pressures, no fit")
        rows = (table["load_MPa"] == load) & (kinds == "axial")
        order = np.argsort(table["position_mm"][rows])
        bottom.plot(table["position_mm"][rows][order], table["pressure_MPa"][rows][order], "s-",
                    color=colour, lw=1.0, label=f"P = {load:g} MPa")
    wall.set_xlabel("sensor height above the bottom (mm)")
    wall.set_ylabel("radial (wall) pressure (MPa)")
    wall.set_title("Wall pressure against height, Janssen fit")
    bottom.set_xlabel("sensor distance from the axis (mm)")
    bottom.set_ylabel("axial (bottom) pressure (MPa)")
    bottom.set_title("Bottom pressure against radius")
    for ax in (wall, bottom):
        ax.legend(loc="best")
    written = []
    pc.save(fig, args.out or args.sensors.parent, "sensors.png", written)
    return written


if __name__ == "__main__":
    pc.run_main(main)
