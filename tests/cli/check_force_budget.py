#!/usr/bin/env python3
"""The punch-force budget of a run's history.csv (docs/forming_limit.md): the bed's load on
the free and on the tool-backed sheet add up to the sheet's load at every record point, the
free sheet carries load once forming has begun, and punch + weight = sheet + chamber +
unbalanced closes by construction.

    python3 check_force_budget.py RESULT_DIR
"""
import csv
import pathlib
import sys

rows = list(csv.DictReader(open(pathlib.Path(sys.argv[1]) / "history.csv")))
worst = 0.0
free_seen = False
for row in rows:
    free = float(row["bed_on_free_sheet_kN"])
    backed = float(row["bed_on_backed_sheet_kN"])
    sheet = float(row["sheet_load_kN"])
    worst = max(worst, abs(free + backed - sheet) / max(abs(sheet), 1e-3))
    free_seen = free_seen or (float(row["forming_height_mm"]) > 1.0 and free > 0.0)
if not rows or worst > 1e-9 or not free_seen:
    print(f"budget does not close: {len(rows)} rows, worst relative gap {worst:.3g}, "
          f"free sheet loaded: {free_seen}")
    sys.exit(1)
print(f"budget ok: {len(rows)} rows, worst relative gap {worst:.3g}")
