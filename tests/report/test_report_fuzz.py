#!/usr/bin/env python3
"""Fuzzing of tools/report/make_report.py with generated result folders: summary.json of any
JSON shape or none (bytes, deep nesting, wrong types), sweep.csv with random cells, bytes
that are not UTF-8 in files and file names, PNGs that are not images, folders named like
files, dangling and looping links, damaged manifests.  Every outcome is exit 0 with a
report.html, or exit 2 with a one-line message and no report.html written; never an
exception (a Python traceback).  Seeded; at least MIN_TRIALS folders, then more until
HGMF_FUZZ_SECONDS (default 1 s) have passed.

    python3 tests/report/test_report_fuzz.py WORK_DIR
"""
import contextlib
import importlib.util
import io
import json
import os
import pathlib
import random
import shutil
import sys
import time
import traceback

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent
spec = importlib.util.spec_from_file_location("make_report", ROOT / "tools" / "report" / "make_report.py")
make_report = importlib.util.module_from_spec(spec)
spec.loader.exec_module(make_report)

MIN_TRIALS = 200
PNG = bytes.fromhex("89504e470d0a1a0a0000000d4948445200000001000000010806000000"
                    "1f15c4890000000d49444154789c6360000002000154a24f5d0000000049454e44ae426082")
KEYS = ["forming_height_mm", "stroke_mm", "punch_force_max_kN", "fracture", "coupling",
        "wall_time_s", "particles", "elements", "predicted", "zone", "status", "case",
        "fracture_predicted", "process.temperature", "x\udcff"]


def random_json(rng, depth=0):
    kind = rng.randrange(9 if depth < 6 else 5)
    if kind == 0:
        return rng.choice([0, -1, 1e308, -1e-308, 2 ** 70, float("nan"), float("inf")])
    if kind == 1:
        return rng.choice(["", "abc", "cone", "\u00e9\u4e2d", "NaN", "1e400", "<script>"])
    if kind == 2:
        return rng.choice([True, False, None])
    if kind == 3:
        return rng.random() * 100
    if kind == 4:
        return rng.randrange(-10, 10 ** 6)
    if kind in (5, 6):
        return {rng.choice(KEYS).replace("\udcff", "y"): random_json(rng, depth + 1)
                for _ in range(rng.randrange(6))}
    return [random_json(rng, depth + 1) for _ in range(rng.randrange(4))]


def random_bytes(rng, n):
    return bytes(rng.randrange(256) for _ in range(n))


def summary_bytes(rng):
    kind = rng.randrange(6)
    if kind == 0:
        return random_bytes(rng, rng.randrange(1, 200))
    if kind == 1:
        return b"[" * rng.randrange(1, 100000)
    if kind == 2:
        good = {"forming_height_mm": 40.0, "fracture": {"predicted": False, "zone": None},
                "coupling": "concurrent", "wall_time_s": 12.5, "particles": 10, "elements": 5}
        key = rng.choice(list(good))
        good[key] = random_json(rng)
        return json.dumps(good, allow_nan=True).encode()
    text = json.dumps(random_json(rng), allow_nan=True).encode()
    if kind == 3 and text:
        position = rng.randrange(len(text))
        text = text[:position] + random_bytes(rng, 1) + text[position + 1:]
    return text


def sweep_bytes(rng):
    columns = rng.sample(["case", "status", "process.temperature", "forming_height_mm",
                          "wall_time_s", "fracture_predicted", "fracture_zone", "particles"],
                         rng.randrange(1, 8))
    cells = ["", "1", "-2.5", "nan", "inf", "abc", "ok", "failed", "true", "\"q,\"", "1e400",
             "\xe9", "\x00", "\r", "\"unterminated"]
    lines = [",".join(columns)]
    for _ in range(rng.randrange(6)):
        lines.append(",".join(rng.choice(cells) for _ in range(rng.randrange(len(columns) + 2))))
    text = "\n".join(lines).encode("utf-8", "surrogateescape")
    if rng.randrange(5) == 0:
        text = random_bytes(rng, rng.randrange(1, 100))
    return text


def make_folder(rng, folder: pathlib.Path):
    shutil.rmtree(folder, ignore_errors=True)
    folder.mkdir(parents=True)
    if rng.randrange(3):
        (folder / "summary.json").write_bytes(summary_bytes(rng))
    if rng.randrange(3) == 0:
        (folder / "sweep.csv").write_bytes(sweep_bytes(rng))
    if rng.randrange(4) == 0:
        (folder / "history.csv").write_bytes(random_bytes(rng, 40))
    if rng.randrange(3) == 0:
        (folder / "run.log").write_bytes(random_bytes(rng, 300) + b"\nwarning: x\n")
    if rng.randrange(3) == 0:
        (folder / "case.toml").write_bytes(random_bytes(rng, 100))
    for k in range(rng.randrange(3)):
        (folder / f"figure{k}.png").write_bytes(PNG if rng.randrange(2) else random_bytes(rng, 50))
    if rng.randrange(4) == 0:
        (folder / "directory.png").mkdir()
    if rng.randrange(4) == 0:
        name = b"name_\xff\xfe.png" if rng.randrange(2) else b"caf\xc3\xa9_\xed\xa0\x80.txt"
        with open(os.path.join(os.fsencode(str(folder)), name), "wb") as stream:
            stream.write(PNG)
    if rng.randrange(4) == 0:
        os.symlink("does-not-exist", folder / "dangling.png")
    if rng.randrange(5) == 0:
        os.symlink(".", folder / "loop")
    if rng.randrange(4) == 0:
        case = folder / "000_case"
        case.mkdir()
        (case / "report.html").write_text("<html></html>")
    if rng.randrange(4) == 0:
        (folder / ".hgmf-manifest").write_bytes(
            rng.choice([b"command = run\n", random_bytes(rng, 30), b"file = x\n"]))


def run_report(folder: pathlib.Path):
    output = io.StringIO()
    saved = sys.argv
    sys.argv = ["make_report.py", str(folder)]
    try:
        with contextlib.redirect_stdout(output), contextlib.redirect_stderr(output):
            status = make_report.main()
    except BaseException:  # noqa: BLE001 - any escape is a traceback for the user
        return None, traceback.format_exc()
    finally:
        sys.argv = saved
    return status, output.getvalue()


def main():
    work = pathlib.Path(sys.argv[1])
    seconds = float(os.environ.get("HGMF_FUZZ_SECONDS") or 1.0)
    rng = random.Random(20240607)
    failures = []
    outcomes = {0: 0, 2: 0}
    start = time.monotonic()
    trial = 0
    while trial < MIN_TRIALS or time.monotonic() - start < seconds:
        folder = work / "folder"
        make_folder(rng, folder)
        status, output = run_report(folder)
        report = (folder / "report.html")
        if status not in (0, 2):
            failures.append(f"trial {trial}: status {status}\n{output}")
        elif status == 0 and not report.is_file():
            failures.append(f"trial {trial}: exit 0 without report.html")
        elif status == 2 and (report.exists() or output.count("\n") != 1):
            failures.append(f"trial {trial}: exit 2 but report.html written or not one line:\n{output}")
        else:
            outcomes[status] += 1
        trial += 1
        if len(failures) >= 5:
            break
    shutil.rmtree(work / "folder", ignore_errors=True)
    for failure in failures:
        print(f"FAIL: {failure}")
    print(f"report fuzz: {trial} folders in {time.monotonic() - start:.1f} s, "
          f"{outcomes[0]} reports, {outcomes[2]} refusals")
    if outcomes[0] == 0 or outcomes[2] == 0:
        print("FAIL: the generator made only one kind of outcome")
        return 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
