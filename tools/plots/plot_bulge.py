#!/usr/bin/env python3
"""Plots of `hgmf bulge`: pressure and pole thickness against pole height.

    python3 tools/plots/plot_bulge.py history.csv --out DIR [--clamp-radius-mm 40]

Writes DIR/bulge_pressure.png (pressure against pole height) and DIR/bulge_thickness.png
(pole thickness against pole height, with Hill's (1950) membrane relation for an isotropic
sheet clamped at radius a: t/t0 = (1 + (h/a)^2)^-2).  numpy + matplotlib (Agg) only.
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("history")
    parser.add_argument("--out", required=True)
    parser.add_argument("--clamp-radius-mm", type=float, default=40.0)
    args = parser.parse_args()
    data = np.genfromtxt(args.history, delimiter=",", names=True)
    height = data["pole_height_mm"]
    os.makedirs(args.out, exist_ok=True)

    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    ax.plot(height, data["pressure_MPa"], color="tab:blue")
    ax.set_xlabel("pole height h [mm]")
    ax.set_ylabel("pressure p [MPa]")
    ax.set_title("Bulge: pressure against pole height")
    ax.grid(alpha=0.4)
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "bulge_pressure.png"), dpi=130)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    t0 = data["pole_thickness_mm"][0]
    ax.plot(height, data["pole_thickness_mm"] / t0, color="tab:blue", label="hgmf")
    h = np.linspace(0.0, max(height.max(), 1e-9), 200)
    ax.plot(h, (1.0 + (h / args.clamp_radius_mm) ** 2) ** -2, "--", color="0.3",
            label=f"Hill 1950, a = {args.clamp_radius_mm:g} mm")
    ax.set_xlabel("pole height h [mm]")
    ax.set_ylabel("pole thickness t / t0")
    ax.set_title("Bulge: pole thinning")
    ax.grid(alpha=0.4)
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "bulge_thickness.png"), dpi=130)
    plt.close(fig)


if __name__ == "__main__":
    main()
