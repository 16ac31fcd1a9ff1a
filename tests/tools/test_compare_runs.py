#!/usr/bin/env python3
"""tools/compare_runs.py on two synthetic run folders whose figures are known:
- the punch force 2 kN per mm of stroke (so 20 kN at 10 mm), interpolated between rows;
- a uniform bead pressure of 3 MPa in one run: every radial band's mean is 3 MPa;
- p = r (MPa per mm) in the other: the ring-weighted mean over a band [a, b] is
  (2/3)(b^3 - a^3)/(b^2 - a^2), which the tool's midpoint sum approaches at 0.05 mm spacing;
- the stage nearest each asked forming height.

    python3 tests/tools/test_compare_runs.py tools/compare_runs.py WORK_DIR
"""
import json
import pathlib
import subprocess
import sys


def write_run(folder, pressure_of_r, label):
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "summary.json").write_text(json.dumps({
        "forming_height_mm": 31.0, "stop_reason": "fracture", "particles": 100,
        "min_thickness_mm": 0.8, "flange_diameter_ratio": 0.85, "bed_geometry": label}))
    with open(folder / "history.csv", "w") as out:
        out.write("stroke_mm,punch_force_kN\n")
        for k in range(0, 41, 4):
            out.write(f"{k},{2.0 * k}\n")
    with open(folder / "pressure.csv", "w") as out:
        out.write("stage,forming_height_mm,r_mm,pressure_mean_MPa\n")
        for stage, height in ((1, 12.0), (2, 19.0), (3, 31.0)):
            for i in range(900):
                r = 0.025 + 0.05 * i
                out.write(f"{stage},{height},{r},{pressure_of_r(r)}\n")


def band_mean_of_r(a, b):
    return 2.0 / 3.0 * (b**3 - a**3) / (b**2 - a**2)


def main():
    tool, work = sys.argv[1], pathlib.Path(sys.argv[2])
    write_run(work / "uniform", lambda r: 3.0, "slice")
    write_run(work / "linear", lambda r: r, "sector")
    result = subprocess.run([sys.executable, tool, "--strokes", "10,50", "--heights", "20,30",
                             "--bands", "0,9,18,45", f"uniform={work / 'uniform'}",
                             f"linear={work / 'linear'}"], capture_output=True, text=True)
    print(result.stdout, result.stderr)
    assert result.returncode == 0, result.returncode
    lines = result.stdout.splitlines()
    force = next(line for line in lines if line.startswith("| punch force at 10 mm"))
    assert force.split("|")[2].strip() == "20" and force.split("|")[3].strip() == "20", force
    beyond = next(line for line in lines if line.startswith("| punch force at 50 mm"))
    assert beyond.split("|")[2].strip() == "-", beyond  # past the last row: not extrapolated
    rows = [line.split("|")[1:-1] for line in lines if line.startswith(("| uniform", "| linear"))]
    assert len(rows) == 4, rows
    for cells in rows:
        label, stage, height = cells[0].strip(), int(cells[1]), float(cells[2])
        assert (stage, height) in ((2, 19.0), (3, 31.0)), cells
        means = [float(c) for c in cells[3:]]
        for (a, b), mean in zip(((0, 9), (9, 18), (18, 45)), means):
            expected = 3.0 if label == "uniform" else band_mean_of_r(a, b)
            assert abs(mean / expected - 1.0) < 2e-3, (label, a, b, mean, expected)
    missing = subprocess.run([sys.executable, tool, f"none={work / 'missing'}"],
                             capture_output=True, text=True)
    assert missing.returncode == 2 and "missing" in missing.stderr, missing
    print("compare_runs ok")


if __name__ == "__main__":
    main()
