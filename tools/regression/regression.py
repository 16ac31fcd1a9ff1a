#!/usr/bin/env python3
"""The regression tier: a whole `hgmf run` whose key figures are pinned.

A regression case is a folder (tests/regression/<name>/) with case.toml and
reference.csv, one row per figure:

    figure,source,stroke_mm,window_mm,value,tolerance

`source` is a column of history.csv at `stroke_mm`: the mean of the recorded rows within
`window_mm` of it, or with window 0 the value there (linear between the rows); or
`summary:<key>`, a number of summary.json.  A figure is its mean over the bed seeds of
the check (--seeds, 1-8 by default): the bed of one seed scatters too much for a 10 %
drift to stand out.  The tolerances come from the seed-to-seed scatter (scatter.csv,
written by `scatter`; tests/regression/README.md gives the rule).

    regression.py check  --hgmf build/hgmf --case-dir DIR --out OUT
        run the case with each seed, compare every figure's mean with its reference;
        exit 1 if one is outside its tolerance
    regression.py check ... --update-reference
        the same runs; write their means as the new reference values (tolerances kept)
    regression.py check ... --set KEY=VALUE
        the same with an override, e.g. a 10 % stiffer sheet, to see the check fail
    regression.py scatter --hgmf build/hgmf --case-dir DIR --out OUT --seeds 1-16
        run the case with each seed, write scatter.csv (mean and standard deviation of
        each figure over the seeds), and with --write-tolerances set each tolerance from
        it for the check's seed count
Only the standard library: the check runs where the plots' packages are missing.
"""
import argparse
import concurrent.futures
import csv
import json
import math
import os
import statistics
import subprocess
import sys

DETECTABLE_DRIFT = 0.10  # a 10 % drift must fail (tests/regression/README.md)


def read_reference(case_dir):
    with open(os.path.join(case_dir, "reference.csv"), newline="") as stream:
        return list(csv.DictReader(stream))


def write_reference(case_dir, rows):
    path = os.path.join(case_dir, "reference.csv")
    with open(path, "w", newline="") as stream:
        writer = csv.DictWriter(
            stream, ["figure", "source", "stroke_mm", "window_mm", "value", "tolerance"],
            lineterminator="\n")
        writer.writeheader()
        writer.writerows(rows)


def run_case(hgmf, case_dir, out, overrides=()):
    """Runs `hgmf run` on the case into `out`; returns (history rows, summary)."""
    # One thread per run, runs side by side: the small bed steps on one thread anyway, and
    # the results do not depend on the thread count.
    command = [hgmf, "run", os.path.join(case_dir, "case.toml"), "--out", out, "--force",
               "--quiet", "--threads", "1"]
    for assignment in overrides:
        command += ["--set", assignment]
    # The plots are not part of the figures: skip them (HGMF_PYTHON runs the plot scripts).
    environment = dict(os.environ, HGMF_PYTHON="true")
    result = subprocess.run(command, env=environment, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"hgmf run failed ({result.returncode}): {' '.join(command)}\n"
                 f"{result.stdout}{result.stderr}")
    with open(os.path.join(out, "history.csv"), newline="") as stream:
        history = list(csv.DictReader(stream))
    with open(os.path.join(out, "summary.json")) as stream:
        summary = json.load(stream)
    return history, summary


def at_stroke(history, column, stroke_mm):
    """`column` of history.csv at `stroke_mm`, linear between the neighbouring rows."""
    strokes = [float(row["stroke_mm"]) for row in history]
    values = [float(row[column]) for row in history]
    if not strokes or stroke_mm < strokes[0] or stroke_mm > strokes[-1]:
        sys.exit(f"stroke {stroke_mm} mm is outside the run ({strokes[0]} - {strokes[-1]} mm)")
    for k in range(1, len(strokes)):
        if stroke_mm <= strokes[k]:
            span = strokes[k] - strokes[k - 1]
            weight = (stroke_mm - strokes[k - 1]) / span if span > 0 else 1.0
            return values[k - 1] + weight * (values[k] - values[k - 1])
    return values[-1]


def window_mean(history, column, stroke_mm, window_mm):
    """Mean of `column` over the rows within `window_mm` of `stroke_mm`."""
    values = [float(row[column]) for row in history
              if abs(float(row["stroke_mm"]) - stroke_mm) <= window_mm + 1e-6]
    if len(values) < 2:
        sys.exit(f"fewer than two rows within {window_mm} mm of {stroke_mm} mm")
    return statistics.fmean(values)


def figure_value(row, history, summary):
    source = row["source"]
    if source.startswith("summary:"):
        return float(summary[source[len("summary:"):]])
    window = float(row["window_mm"] or 0.0)
    if window > 0.0:
        return window_mean(history, source, float(row["stroke_mm"]), window)
    return at_stroke(history, source, float(row["stroke_mm"]))


def run_seeds(args, reference, seeds):
    """Each figure for each seed: {figure: [value per seed]} (runs side by side)."""
    def one(seed):
        history, summary = run_case(args.hgmf, args.case_dir,
                                    os.path.join(args.out, f"seed_{seed}"),
                                    [f"bed.seed={seed}"] + list(args.set or []))
        return [figure_value(row, history, summary) for row in reference]
    workers = max(1, min(len(seeds), os.cpu_count() or 1))
    with concurrent.futures.ThreadPoolExecutor(workers) as pool:
        per_seed = list(pool.map(one, seeds))
    samples = {row["figure"]: [values[k] for values in per_seed]
               for k, row in enumerate(reference)}
    for seed, values in zip(seeds, per_seed):
        print(f"seed {seed}: " + ", ".join(f"{row['figure']} {value:.6g}"
                                            for row, value in zip(reference, values)))
    return samples


def check(args):
    reference = read_reference(args.case_dir)
    samples = run_seeds(args, reference, parse_seeds(args.seeds))
    means = {figure: statistics.fmean(values) for figure, values in samples.items()}
    if args.update_reference:
        for row in reference:
            row["value"] = repr(means[row["figure"]])
        write_reference(args.case_dir, reference)
        print(f"wrote {os.path.join(args.case_dir, 'reference.csv')}")
        return 0
    failed = 0
    print(f"{'figure (mean over the seeds)':<32} {'value':>12} {'reference':>12} "
          f"{'tolerance':>10}")
    for row in reference:
        value = means[row["figure"]]
        expected = float(row["value"])
        tolerance = float(row["tolerance"])
        ok = abs(value - expected) <= tolerance
        failed += not ok
        print(f"{row['figure']:<32} {value:12.6g} {expected:12.6g} {tolerance:10.3g}  "
              f"{'ok' if ok else 'OUT OF TOLERANCE'}")
    if failed:
        print(f"{failed} figure(s) outside their tolerance; if the change is meant, see "
              "tests/regression/README.md (--update-reference)")
        return 1
    print("regression figures ok")
    return 0


def parse_seeds(text):
    first, _, last = text.partition("-")
    return list(range(int(first), int(last or first) + 1))


def scatter(args):
    reference = read_reference(args.case_dir)
    samples = run_seeds(args, reference, parse_seeds(args.seeds))
    n_check = len(parse_seeds(args.check_seeds))
    path = os.path.join(args.case_dir, "scatter.csv")
    with open(path, "w", newline="") as stream:
        writer = csv.writer(stream, lineterminator="\n")
        writer.writerow(["figure", "mean", "sd", "relative_sd", "n_seeds", "seeds"])
        for row in reference:
            values = samples[row["figure"]]
            mean = statistics.fmean(values)
            sd = statistics.stdev(values)
            writer.writerow([row["figure"], repr(mean), repr(sd), f"{sd / abs(mean):.4g}",
                             len(values), args.seeds])
            # The check compares a mean over n_check seeds with the reference mean over the
            # same seeds: after a change that draws every bed afresh, their difference has
            # the standard deviation sqrt(2 / n_check) sd.
            sd_difference = math.sqrt(2.0 / n_check) * sd
            tolerance = 3.0 * sd_difference
            margin = tolerance + 2.0 * sd_difference
            note = "" if margin <= DETECTABLE_DRIFT * abs(mean) else \
                "  (a 10 % drift may pass: the scatter is too large)"
            print(f"{row['figure']}: mean {mean:.6g}, sd {sd:.3g} ({sd / abs(mean):.2%}), "
                  f"tolerance {tolerance:.3g} ({tolerance / abs(mean):.2%}), tolerance + 2 sd "
                  f"of the difference {margin / abs(mean):.2%}{note}")
            if args.write_tolerances:
                row["tolerance"] = f"{tolerance:.3g}"
    print(f"wrote {path}")
    if args.write_tolerances:
        write_reference(args.case_dir, reference)
        print(f"wrote the tolerances into {os.path.join(args.case_dir, 'reference.csv')}")
    return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    commands = parser.add_subparsers(dest="command", required=True)
    for name in ("check", "scatter"):
        command = commands.add_parser(name)
        command.add_argument("--hgmf", required=True, help="the hgmf executable")
        command.add_argument("--case-dir", required=True, help="tests/regression/<name>")
        command.add_argument("--out", required=True, help="folder for the run(s)")
        command.add_argument("--set", action="append", metavar="KEY=VALUE",
                             help="an override on top of case.toml (to see what the check "
                                  "catches); repeatable")
    commands.choices["check"].add_argument("--update-reference", action="store_true",
                                           help="write the runs' means as the reference")
    commands.choices["check"].add_argument("--seeds", default="1-8",
                                           help="bed seeds of the check, e.g. 1-8")
    commands.choices["scatter"].add_argument("--seeds", default="1-16",
                                             help="bed seeds of the scatter, e.g. 1-16")
    commands.choices["scatter"].add_argument("--check-seeds", default="1-8",
                                             help="the check's seeds (for its tolerance)")
    commands.choices["scatter"].add_argument("--write-tolerances", action="store_true",
                                             help="set the tolerances from the scatter")
    args = parser.parse_args()
    return check(args) if args.command == "check" else scatter(args)


if __name__ == "__main__":
    sys.exit(main())
