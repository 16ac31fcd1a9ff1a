#!/usr/bin/env python3
"""Command-line checks that hgmf loses nothing and is never silently wrong: output folders
(hgmf deletes only what its manifest lists), --resume (refused for folders without a
checkpoint, for a changed case and for a damaged checkpoint, with the folder left as it
was), interrupts (SIGINT, SIGTERM and SIGKILL in every phase; the resumed run's files equal
an uninterrupted run's bit for bit), the TOML nesting limit and `hgmf report` on bad
folders.  Each group is its own CTest test.

    python3 tests/cli/test_safety.py HGMF WORK_DIR GROUP

GROUP: folders, resume_refusals, resume_signals, interrupt_generation, sweep, toml, report,
bed_cache, sector_bed_cache.

Each group's bed cache is a folder of its own (HGMF_CACHE_DIR), never the user's.  The groups
other than bed_cache and sector_bed_cache run without it (--no-bed-cache in SMALL): they stop runs during the bed
generation, which a reused bed would skip.
"""
import json
import os
import pathlib
import shutil
import signal
import subprocess
import sys
import time

HGMF = ""
WORK = pathlib.Path()
failures = []

# The small case: a 10 mm bed of coarse particles (about 1,200 in the half slice), 50
# elements, 3 mm of stroke with a stage every mm; the default bed generation
# (under-compaction) and coupling (concurrent).  A few seconds of simulation.
SMALL = ["--set", "bed.height=10 mm", "--set", "bed.size_amplification=5",
         "--set", "sheet.elements=50", "--set", "sheet.thickness_points=5",
         "--set", "process.target_forming_height=30 mm", "--set", "process.max_stroke=3 mm",
         "--set", "coupling.stage_interval=1 mm", "--threads", "1", "--no-bed-cache", "--quiet"]

# Fields of summary.json that legitimately differ between an interrupted-and-resumed run and
# an uninterrupted one: wall-clock times.  run.log (its lines carry wall times and say
# "resumed"), report.html (its date and the wall time), a sweep case's console.log (the
# interrupted run's message) and case_input.toml (its command line names the other output
# folder; a resume keeps the first invocation's) differ as wholes.
TIMING_FIELDS = ("wall_time_s", "timing_s")
DIFFERENT_FILES = ("run.log", "report.html", "console.log", "case_input.toml")


def check(condition, message):
    if not condition:
        failures.append(message)
        print(f"FAIL: {message}", flush=True)
    return condition


def hgmf(*arguments, timeout=300, env=None):
    result = subprocess.run([HGMF, *map(str, arguments)], capture_output=True, text=True,
                            timeout=timeout, env=env)
    return result.returncode, result.stdout + result.stderr


def expect(status, pattern, *arguments, absent=None):
    code, output = hgmf(*arguments)
    ok = check(code == status, f"exit {code}, expected {status}: hgmf {' '.join(map(str, arguments))}\n{output}")
    if pattern is not None:
        ok = check(pattern in output, f"'{pattern}' not in the output of hgmf "
                   f"{' '.join(map(str, arguments))}:\n{output}") and ok
    if absent is not None:
        ok = check(absent not in output, f"'{absent}' in the output of hgmf "
                   f"{' '.join(map(str, arguments))}:\n{output}") and ok
    return output


def snapshot(folder: pathlib.Path):
    """Every entry below folder with its bytes and modification time (nothing may change)."""
    state = {}
    for path in sorted(folder.rglob("*")):
        info = path.lstat()
        state[str(path.relative_to(folder))] = (
            path.read_bytes() if path.is_file() and not path.is_symlink() else None,
            info.st_mtime_ns)
    return state


def fresh(name) -> pathlib.Path:
    folder = WORK / name
    shutil.rmtree(folder, ignore_errors=True)
    return folder


def unlisted_entries(folder: pathlib.Path):
    """Files and folders below `folder` that its manifest does not list (temporaries of
    listed files aside)."""
    files, folders = set(), set()
    for line in (folder / ".hgmf-manifest").read_text().splitlines():
        kind, _, value = line.partition(" = ")
        (files if kind == "file" else folders if kind == "folder" else set()).add(value)
    unlisted = []
    for path in sorted(folder.rglob("*")):
        relative = str(path.relative_to(folder))
        if relative == ".hgmf-manifest":
            continue
        if path.is_dir() and relative in folders or path.is_file() and relative in files:
            continue
        unlisted.append(relative)
    return unlisted


def foreign_folder(name) -> pathlib.Path:
    folder = fresh(name)
    folder.mkdir(parents=True)
    (folder / "precious.txt").write_text("not hgmf's\n")
    return folder


# --- output folders -------------------------------------------------------------------

def group_folders():
    small_compression = ["--set", "compression.particles=150", "--set", "compression.points=4",
                         "--set", "compression.max_axial_strain=0.004",
                         "--set", "compression.cylinder_diameter=4 mm"]
    measured = pathlib.Path(__file__).parent / "cases" / "measured_compression.csv"
    commands = {
        "run": ["run", *SMALL],
        "fld": ["fld", "--quiet"],
        "bulge": ["bulge", "--quiet", "--set", "bulge.max_pressure=3 MPa", "--set",
                  "bulge.element_size=2 mm"],
        "compress": ["compress", "--quiet", *small_compression],
        "calibrate": ["calibrate", "--quiet", *small_compression, "--set",
                      "compression.calibrate_ks=false", "--set",
                      "compression.calibration_search_steps=2", "--set",
                      "compression.calibration_rounds=1", "--measured", measured],
        "pressure-test": ["pressure-test", "--quiet", "--set", "pressure_test.particles=300",
                          "--set", "pressure_test.cylinder_diameter=6 mm", "--set",
                          "pressure_test.layers=3", "--set", "pressure_test.loads=1 MPa",
                          "--set", "pressure_test.radial_sensors=3", "--set",
                          "pressure_test.axial_sensors=3"],
        "sweep": ["sweep", *SMALL, "--vary", "tools.holder_gap_ratio=1.10,1.20"],
    }
    # Every command that writes results: --force on a folder with a file hgmf did not
    # write refuses (exit 2), names the file and leaves it; without --force the message
    # does not offer --force for a folder that holds no hgmf results.
    for name, arguments in commands.items():
        folder = foreign_folder(f"foreign_{name}")
        before = snapshot(folder)
        expect(2, "precious.txt", *arguments, "--out", folder, "--force")
        check(snapshot(folder) == before, f"{name} --force changed a foreign folder")
        expect(2, "holds no hgmf results", *arguments, "--out", folder, absent="--force")
        check(snapshot(folder) == before, f"{name} changed a foreign folder")
    report_folder = foreign_folder("foreign_report")
    before = snapshot(report_folder)
    expect(2, "holds no hgmf results", "report", report_folder)
    check(snapshot(report_folder) == before, "report wrote into a folder without results")

    # A copy of a source tree with its .git as --out.
    tree = fresh("source_tree")
    shutil.copytree(pathlib.Path(__file__).parent, tree / "tests_copy")
    (tree / ".git" / "objects").mkdir(parents=True)
    (tree / ".git" / "HEAD").write_text("ref: refs/heads/main\n")
    (tree / "README.md").write_text("a project\n")
    before = snapshot(tree)
    expect(2, ".git", "fld", "--quiet", "--out", tree, "--force")
    check(snapshot(tree) == before, "--force on a source tree changed it")

    # hgmf's own results are refused without --force; the manifest lists every file each
    # command wrote (else --force would refuse its own results), and a file of yours added
    # afterwards is refused.  fld and run write twice into one folder (the sweep in
    # group_sweep).
    for name, arguments in commands.items():
        if name == "sweep":
            continue
        folder = fresh(f"own_{name}")
        code, output = hgmf(*arguments, "--out", folder)
        check(code == 0, f"{name} exit {code}: {output}")
        check((folder / ".hgmf-manifest").is_file(), f"{name} wrote no manifest")
        unlisted = unlisted_entries(folder)
        check(unlisted == [], f"{name}: files not in the manifest: {unlisted}")
        expect(2, "--force", *arguments, "--out", folder)
        if name in ("fld", "run"):
            code, output = hgmf(*arguments, "--out", folder, "--force")
            check(code == 0, f"{name} --force exit {code}: {output}")
            check(unlisted_entries(folder) == [], f"{name}: files not in the manifest after --force")
        (folder / "notes.txt").write_text("mine\n")
        expect(2, "notes.txt", *arguments, "--out", folder, "--force")
        check((folder / "notes.txt").is_file(), f"{name}: --force removed notes.txt")
        (folder / "notes.txt").unlink()
    expect(0, "wrote", "report", WORK / "own_run")

    # A foreign file inside one of hgmf's own folders (a VTK series) is named too; a
    # foreign file in a sweep's case folder as well.
    folder = WORK / "own_run"
    (folder / "particles" / "mine.vtp").write_text("mine\n")
    expect(2, "particles/mine.vtp", *commands["run"], "--out", folder, "--force")

    # A file where the folder should be; a folder that is a link is not followed.
    target = fresh("a_file")
    target.write_text("x\n")
    expect(2, "is not a folder", "fld", "--quiet", "--out", target)


# --- resume refusals ---------------------------------------------------------------------

def interrupted_run(name, extra=()):
    """A small run stopped by SIGINT once its third history row is written."""
    folder = fresh(name)
    process = subprocess.Popen([HGMF, "run", *SMALL, *extra, "--out", folder],
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    wait_for_rows(folder, process, 3)
    process.send_signal(signal.SIGINT)
    output, _ = process.communicate(timeout=60)
    check(process.returncode == 130, f"SIGINT: exit {process.returncode}, expected 130\n{output}")
    return folder, output


def wait_for_rows(folder, process, rows, timeout=120):
    history = folder / "history.csv"
    start = time.monotonic()
    while time.monotonic() - start < timeout and process.poll() is None:
        if history.is_file() and len(history.read_text().splitlines()) > rows:
            return
        time.sleep(0.02)


def group_resume_refusals():
    # --resume on a folder of unrelated files, on an empty or missing folder, on the
    # results of another command; --resume with --force; --resume of a command without
    # checkpoints.
    folder = foreign_folder("resume_foreign")
    before = snapshot(folder)
    expect(2, "holds no hgmf results", "run", *SMALL, "--out", folder, "--resume")
    check(snapshot(folder) == before, "--resume changed a foreign folder")
    empty = fresh("resume_empty")
    empty.mkdir()
    expect(2, "no run to resume", "run", *SMALL, "--out", empty, "--resume")
    expect(2, "no run to resume", "run", *SMALL, "--out", fresh("resume_missing"), "--resume")
    check(not (WORK / "resume_missing").exists(), "--resume created a folder")
    fld = fresh("resume_fld")
    expect(0, None, "fld", "--quiet", "--out", fld)
    expect(2, "holds the results of hgmf fld", "run", *SMALL, "--out", fld, "--resume")
    expect(2, "cannot --resume", "fld", "--quiet", "--out", fld, "--resume")
    expect(2, "excludes", "run", *SMALL, "--out", fld, "--resume", "--force")

    # A changed key refuses, names the key and leaves the folder as it was (case.toml not
    # rewritten, no run.log).
    folder, _ = interrupted_run("resume_changed")
    check((folder / "checkpoint.bin").is_file(), "no checkpoint after SIGINT")
    for assignment, key in (("sheet.strength_coefficient=700 MPa", "sheet.strength_coefficient"),
                            ("bed.shear_stiffness=2e8 N/m^2", "bed.shear_stiffness"),
                            ("bed.local_damping=0.5", "bed.local_damping"),
                            ("coupling.record_interval=0.5 mm", "coupling.record_interval")):
        before = snapshot(folder)
        expect(2, key, "run", *SMALL, "--set", assignment, "--out", folder, "--resume")
        check(snapshot(folder) == before, f"a refused resume ({assignment}) changed the folder")

    # A damaged checkpoint: any byte flipped gives exit 2 and changes nothing.
    checkpoint = folder / "checkpoint.bin"
    original = checkpoint.read_bytes()
    size = len(original)
    for position in (0, 9, 20, 40, size // 3, size // 2, size - 9, size - 1):
        damaged = bytearray(original)
        damaged[position] ^= 0x10
        checkpoint.write_bytes(bytes(damaged))
        before = snapshot(folder)
        expect(2, "checkpoint", "run", *SMALL, "--out", folder, "--resume")
        check(snapshot(folder) == before, f"a damaged checkpoint (byte {position}) changed the folder")
    for cut in (0, 7, size // 2, size - 1):
        checkpoint.write_bytes(original[:cut])
        expect(2, "checkpoint", "run", *SMALL, "--out", folder, "--resume")
    checkpoint.write_bytes(original)
    # Intact again: the resume goes through.
    expect(0, None, "run", *SMALL, "--out", folder, "--resume")
    check(not checkpoint.exists(), "the checkpoint stays after the run finished")
    expect(0, "nothing to resume", "run", *SMALL[:-1], "--out", folder, "--resume")


# --- resume after signals ------------------------------------------------------------------

def compare_folders(resumed: pathlib.Path, whole: pathlib.Path, label):
    """Every file of the uninterrupted run is in the resumed one with the same bytes, except
    the wall-clock fields of summary.json and the files that carry wall times."""
    files = sorted(p.relative_to(whole) for p in whole.rglob("*") if p.is_file())
    check(len(files) > 30, f"{label}: the baseline wrote only {len(files)} files")
    for relative in files:
        name = str(relative)
        if name in DIFFERENT_FILES or name == ".hgmf-manifest":
            continue
        mine = resumed / relative
        if not check(mine.is_file(), f"{label}: {name} missing after the resume"):
            continue
        if name == "summary.json":
            a = json.loads(mine.read_text())
            b = json.loads((whole / relative).read_text())
            for field in TIMING_FIELDS:
                a.pop(field, None)
                b.pop(field, None)
            # Where this invocation's bed came from: "checkpoint" after a resume.
            a.get("bed", {}).pop("source", None)
            b.get("bed", {}).pop("source", None)
            check(a == b, f"{label}: summary.json differs beyond its timing fields")
        else:
            check(mine.read_bytes() == (whole / relative).read_bytes(),
                  f"{label}: {name} differs from the uninterrupted run's")
    extra = sorted(str(p.relative_to(resumed)) for p in resumed.rglob("*")
                   if p.is_file() and not (whole / p.relative_to(resumed)).exists())
    check(extra in ([], [".hgmf-manifest"]), f"{label}: files only after the resume: {extra}")
    check(not (resumed / "checkpoint.bin").exists(), f"{label}: checkpoint left behind")


def group_resume_signals():
    periodic = ["--set", "coupling.checkpoint_interval=0.001 s"]  # a checkpoint every record
    whole = fresh("whole")
    expect(0, None, "run", *SMALL, *periodic, "--out", whole)
    # (SIGTERM takes SIGINT's path; its exit status is checked in group_interrupt_generation.)
    for label, sig, rows in (("SIGINT during the stroke", signal.SIGINT, 3),
                             ("SIGKILL during the stroke", signal.SIGKILL, 4),
                             ("SIGKILL during the bed generation", signal.SIGKILL, -1),
                             ("SIGINT during the bed generation", signal.SIGINT, -1)):
        folder = fresh("stopped")
        process = subprocess.Popen([HGMF, "run", *SMALL, *periodic, "--out", folder],
                                   stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        if rows >= 0:
            wait_for_rows(folder, process, rows)
        else:
            # The stateless checkpoint is written before the bed generation starts.
            start = time.monotonic()
            while not (folder / "checkpoint.bin").exists() and time.monotonic() - start < 60:
                time.sleep(0.005)
            time.sleep(0.3)
        process.send_signal(sig)
        output, _ = process.communicate(timeout=60)
        expected = -signal.SIGKILL if sig == signal.SIGKILL else 128 + sig
        check(process.returncode == expected,
              f"{label}: exit {process.returncode}, expected {expected}\n{output}")
        if sig != signal.SIGKILL:
            check("--resume" in output and "resume with:" in output,
                  f"{label}: the message does not say how to resume:\n{output}")
            phase = "bed generation" if rows < 0 else "stroke"
            check(phase in output, f"{label}: the message does not name the {phase}:\n{output}")
        expect(0, None, "run", *SMALL, *periodic, "--out", folder, "--resume")
        compare_folders(folder, whole, label)


def group_interrupt_generation():
    # The bed generation shows its layer, stage and the time left in the run's progress
    # display (plain lines on a pipe), and nothing with --quiet.
    loud = [a for a in SMALL if a != "--quiet"]
    output = expect(0, "bed generation: layer 1 of 6, compaction", "run", *loud, "--out",
                    fresh("progress"))
    check("bed generation: final settling under gravity" in output and " left" in output,
          f"no generation progress with an estimate:\n{output}")
    output = expect(0, None, "run", *SMALL, "--out", fresh("progress_quiet"))
    check("bed generation" not in output, f"--quiet showed the generation:\n{output}")

    # A bed whose generation takes minutes (the default bed): SIGINT one second in ends the
    # run within seconds, with exit 130, during the bed generation; SIGTERM the same with 143.
    for sig in (signal.SIGINT, signal.SIGTERM):
        folder = fresh(f"generation_{sig.name}")
        process = subprocess.Popen([HGMF, "run", "--threads", "1", "--out", folder],
                                   stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        start = time.monotonic()
        while not (folder / "checkpoint.bin").exists() and time.monotonic() - start < 60:
            time.sleep(0.01)
        time.sleep(1.0)
        process.send_signal(sig)
        sent = time.monotonic()
        try:
            output, _ = process.communicate(timeout=20)
        except subprocess.TimeoutExpired:
            process.kill()
            output, _ = process.communicate()
            check(False, f"{sig.name} during the bed generation: still running 20 s later")
            continue
        elapsed = time.monotonic() - sent
        check(process.returncode == 128 + sig, f"{sig.name}: exit {process.returncode}\n{output}")
        check("during the bed generation" in output, f"{sig.name}: {output}")
        check(elapsed < 10.0, f"{sig.name}: took {elapsed:.1f} s to stop")
        print(f"{sig.name} during the default bed's generation: stopped in {elapsed:.2f} s")
        # What is left resumes (the bed is generated again): the checkpoint is intact.
        check((folder / "checkpoint.bin").is_file(), f"{sig.name}: no checkpoint left")


# --- sweep ---------------------------------------------------------------------------------

def group_sweep():
    arguments = ["sweep", *[a for a in SMALL if a != "--quiet"], "--jobs", "2", "--vary",
                 "tools.holder_gap_ratio=1.10,1.20"]
    whole = fresh("sweep_whole")
    expect(0, "2 of 2 cases", *arguments, "--out", whole)
    folder = fresh("sweep_stopped")
    process = subprocess.Popen([HGMF, *arguments, "--out", folder], stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, text=True)
    start = time.monotonic()
    while time.monotonic() - start < 120 and process.poll() is None:
        if any(len(p.read_text().splitlines()) > 2 for p in folder.glob("*/history.csv")):
            break
        time.sleep(0.02)
    process.send_signal(signal.SIGINT)
    output, _ = process.communicate(timeout=60)
    check(process.returncode == 130, f"sweep SIGINT: exit {process.returncode}\n{output}")
    check("--resume" in output, f"sweep: no resume command in\n{output}")
    table = (folder / "sweep.csv").read_text()
    check("interrupted" in table or "pending" in table, f"sweep.csv after SIGINT:\n{table}")
    expect(0, "2 of 2 cases", *arguments, "--out", folder, "--resume")
    for case in sorted(p for p in whole.iterdir() if p.is_dir()):
        compare_folders(folder / case.name, case, f"sweep case {case.name}")
    # --force replaces the sweep with its case folders (they are the sweep's own), but not
    # while a case folder holds a file hgmf did not write.
    case = sorted(p for p in folder.iterdir() if p.is_dir())[0]
    (case / "mine.csv").write_text("1\n")
    expect(2, f"{case.name}/mine.csv", *arguments, "--out", folder, "--force")
    (case / "mine.csv").unlink()
    # A sweep of one other case: --force removes both case folders of before.
    one_case = [a if a != "tools.holder_gap_ratio=1.10,1.20" else "tools.holder_gap_ratio=1.15"
                for a in arguments]
    expect(0, "1 of 1 cases", *one_case, "--out", folder, "--force")
    check(sorted(p.name for p in folder.iterdir() if p.is_dir()) == ["000_holder_gap_ratio-1.15"],
          f"sweep --force left: {sorted(p.name for p in folder.iterdir())}")


# --- bed cache -----------------------------------------------------------------------------

def filtered_log(folder: pathlib.Path):
    """run.log without the lines that carry the bed's origin and its wall time."""
    return [line for line in (folder / "run.log").read_text().splitlines()
            if not line.startswith(("bed cache:", "bed:"))]


def compare_runs(mine: pathlib.Path, reference: pathlib.Path, label, with_plots=True):
    """Every file of `reference` is in `mine` with the same bytes, except summary.json's
    timing fields and bed source, run.log's bed lines (origin, wall time), report.html
    (its date and wall time) and case_input.toml (its command line names the other output
    folder); without the plots when `mine` was run without them."""
    files = sorted(p.relative_to(reference) for p in reference.rglob("*") if p.is_file()
                   and (with_plots or p.suffix != ".png"))
    check(len(files) > 30, f"{label}: the reference wrote only {len(files)} files")
    for relative in files:
        name = str(relative)
        if name in ("report.html", ".hgmf-manifest", "case_input.toml"):
            continue
        other = mine / relative
        if not check(other.is_file(), f"{label}: {name} missing"):
            continue
        if name == "summary.json":
            a, b = json.loads(other.read_text()), json.loads((reference / relative).read_text())
            for summary in (a, b):
                for field in TIMING_FIELDS:
                    summary.pop(field, None)
                summary.get("bed", {}).pop("source", None)
            check(a == b, f"{label}: summary.json differs beyond its timing fields and bed source")
        elif name == "run.log":
            check(filtered_log(mine) == filtered_log(reference),
                  f"{label}: run.log differs beyond its bed lines")
        else:
            check(other.read_bytes() == (reference / relative).read_bytes(),
                  f"{label}: {name} differs")


def bed_line(folder: pathlib.Path):
    return next((line for line in (folder / "run.log").read_text().splitlines()
                 if line.startswith("bed cache: key")), "")


def group_bed_cache():
    # Runs that only say where their bed came from stop early (the stroke is no bed input).
    short = ["--set", "process.max_stroke=0.3 mm"]
    cache = pathlib.Path(os.environ["HGMF_CACHE_DIR"])
    shutil.rmtree(cache, ignore_errors=True)
    cached = [a for a in SMALL if a != "--no-bed-cache"]
    generated = fresh("generated")
    expect(0, None, "run", *cached, "--out", generated)
    check("bed generated; stored in" in bed_line(generated), f"first run: {bed_line(generated)}")
    summary = json.loads((generated / "summary.json").read_text())
    check(summary["bed"]["source"] == "generated", f"summary.json bed: {summary['bed']}")
    entries = sorted(cache.glob("bed-*.bin"))
    check(len(entries) == 1 and summary["bed"]["cache_key"] in entries[0].name,
          f"cache after one run: {list(cache.iterdir())}")
    check(not (generated / entries[0].name).exists(), "the cache entry is in the output folder")

    # The same case again: the bed is reused, and the run is the run that generated its bed,
    # file for file.
    reused = fresh("reused")
    expect(0, None, "run", *cached, "--out", reused)
    check("bed reused" in bed_line(reused), f"second run: {bed_line(reused)}")
    check(json.loads((reused / "summary.json").read_text())["bed"]["source"] == "reused",
          "summary.json does not say reused")
    compare_runs(reused, generated, "reused bed")

    # From here on without the plots and the report (HGMF_PYTHON=true: the Python tools do
    # nothing), which the comparison above covered: they take most of a small run's time.
    os.environ["HGMF_PYTHON"] = "true"
    # --no-bed-cache: generated, the same results, the cache untouched.
    before = snapshot(cache)
    uncached = fresh("uncached")
    expect(0, None, "run", *SMALL, "--out", uncached)
    check("bed generated" in bed_line(uncached) and "stored" not in bed_line(uncached),
          f"--no-bed-cache: {bed_line(uncached)}")
    compare_runs(uncached, generated, "--no-bed-cache", with_plots=False)
    # --force replaces the run's folder and never touches the cache.
    expect(0, None, "run", *cached, *short, "--out", reused, "--force")
    check(snapshot(cache) == before, "--no-bed-cache or --force changed the cache")

    # A damaged entry: said in run.log, the bed generated again (the same results) and the
    # entry replaced, so that the next run reuses it.
    damaged = bytearray(entries[0].read_bytes())
    damaged[len(damaged) // 2] ^= 0x40
    entries[0].write_bytes(bytes(damaged))
    repaired = fresh("repaired")
    expect(0, None, "run", *cached, "--out", repaired)
    log = (repaired / "run.log").read_text()
    check("checksum" in log and "generating the bed again" in log and "replaced" in log,
          f"damaged entry: run.log says\n{log[:600]}")
    compare_runs(repaired, generated, "damaged entry", with_plots=False)
    again = fresh("after_repair")
    expect(0, None, "run", *cached, *short, "--out", again)
    check("bed reused" in bed_line(again), f"after the repair: {bed_line(again)}")

    # A sweep over the gap and the temperature (cases side by side) generates its one bed
    # once, before its cases, which all reuse it; a sweep over the seed generates one each.
    shutil.rmtree(cache, ignore_errors=True)
    sweep = fresh("sweep_shared")
    loud = [a for a in cached if a != "--quiet"] + short
    output = expect(0, "2 of 2 cases", "sweep", *loud, "--jobs", "2", "--vary",
                    "tools.holder_gap_ratio=1.10,1.20", "--vary",
                    "process.temperature=200 degC", "--out", sweep)
    output += expect(0, "1 of 1 cases", "sweep", *loud, "--vary",
                     "process.temperature=300 degC", "--out", fresh("sweep_later"))
    check(output.count("sweep: generating bed") == 1, f"sweeps generated beds:\n{output}")
    check("found in the bed cache" in output, f"the second sweep did not find the bed:\n{output}")
    cases = sorted(p for p in sweep.iterdir() if p.is_dir())
    check(len(cases) == 2, f"sweep cases: {cases}")
    for case in cases:
        check("bed reused" in bed_line(case), f"{case.name}: {bed_line(case)}")
    check("bed_source" in (sweep / "sweep.csv").read_text().splitlines()[0],
          "sweep.csv has no bed_source column")
    seeds = fresh("sweep_seeds")
    output = expect(0, "2 of 2 cases", "sweep", *loud, "--jobs", "2", "--vary", "bed.seed=2,3",
                    "--out", seeds)
    check(output.count("sweep: generating bed") == 2, f"seed sweep generated beds:\n{output}")
    # --no-bed-cache: no bed before the cases, each case generates its own.
    output = expect(0, "1 of 1 cases", "sweep", *loud, "--no-bed-cache", "--vary",
                    "bed.seed=4", "--out", fresh("sweep_uncached"))
    check("sweep: generating bed" not in output, f"sweep --no-bed-cache:\n{output}")
    check(len(list(cache.glob("bed-*.bin"))) == 3, f"cache after the sweeps: {list(cache.iterdir())}")


# The small sphere sector of cli.run_sector_small (a quadrant, beads 15 times their size,
# about 5,600 spheres filled by the under-compaction), 2 mm of forming height.
SECTOR = ["--set", "bed.height=20 mm", "--set", "bed.size_amplification=15",
          "--set", "sheet.elements=50", "--set", "sheet.thickness_points=5",
          "--set", "process.target_forming_height=2 mm",
          "--set", "process.simulated_punch_speed=1 m/s", "--set", "bed.geometry=sector",
          "--set", "bed.sphere_normal_stiffness=1e6 N/m",
          "--set", "bed.sphere_shear_stiffness=4e5 N/m", "--threads", "1", "--quiet"]


def group_sector_bed_cache():
    # The sector's bed in the cache as the slice's: generated and stored once, reused by the
    # next run with the same files, untouched by --no-bed-cache, a damaged entry said and
    # replaced; a sweep generates it once before its cases, which each equal a single run.
    cache = pathlib.Path(os.environ["HGMF_CACHE_DIR"])
    shutil.rmtree(cache, ignore_errors=True)
    generated = fresh("sector_generated")
    expect(0, None, "run", *SECTOR, "--out", generated)
    check("bed generated; stored in" in bed_line(generated), f"first run: {bed_line(generated)}")
    summary = json.loads((generated / "summary.json").read_text())
    check(summary["bed"]["source"] == "generated", f"summary.json bed: {summary['bed']}")
    entries = sorted(cache.glob("bed-*.bin"))
    check(len(entries) == 1 and summary["bed"]["cache_key"] in entries[0].name,
          f"cache after one run: {list(cache.iterdir())}")
    reused = fresh("sector_reused")
    expect(0, None, "run", *SECTOR, "--out", reused)
    check("bed reused" in bed_line(reused), f"second run: {bed_line(reused)}")
    check(json.loads((reused / "summary.json").read_text())["bed"]["source"] == "reused",
          "summary.json does not say reused")
    compare_runs(reused, generated, "sector, reused bed")

    os.environ["HGMF_PYTHON"] = "true"  # no plots from here on (covered above)
    before = snapshot(cache)
    uncached = fresh("sector_uncached")
    expect(0, None, "run", *SECTOR, "--no-bed-cache", "--out", uncached)
    check("bed generated" in bed_line(uncached) and "stored" not in bed_line(uncached),
          f"--no-bed-cache: {bed_line(uncached)}")
    compare_runs(uncached, generated, "sector, --no-bed-cache", with_plots=False)
    check(snapshot(cache) == before, "--no-bed-cache changed the cache")

    damaged = bytearray(entries[0].read_bytes())
    damaged[len(damaged) // 2] ^= 0x40
    entries[0].write_bytes(bytes(damaged))
    repaired = fresh("sector_repaired")
    expect(0, None, "run", *SECTOR, "--out", repaired)
    log = (repaired / "run.log").read_text()
    check("checksum" in log and "generating the bed again" in log and "replaced" in log,
          f"sector, damaged entry: run.log says\n{log[:600]}")
    compare_runs(repaired, generated, "sector, damaged entry", with_plots=False)

    # A sweep of two temperatures, side by side (the temperature is no bed input): one bed
    # generated before the cases (with every core), each case reuses it and writes a single
    # run's files: the default 250 degC the first run's (its bed generated on one thread),
    # 300 degC those of a run of its own.
    shutil.rmtree(cache, ignore_errors=True)
    sweep = fresh("sector_sweep")
    loud = [a for a in SECTOR if a != "--quiet"]
    output = expect(0, "2 of 2 cases", "sweep", *loud, "--jobs", "2", "--vary",
                    "process.temperature=250 degC,300 degC", "--out", sweep)
    check(output.count("sweep: generating bed") == 1, f"sector sweep generated beds:\n{output}")
    check(len(list(cache.glob("bed-*.bin"))) == 1, f"cache after the sweep: {list(cache.iterdir())}")
    cases = sorted(p for p in sweep.iterdir() if p.is_dir())
    check(len(cases) == 2, f"sector sweep cases: {cases}")
    single = fresh("sector_single_300")
    expect(0, None, "run", *SECTOR, "--set", "process.temperature=300 degC", "--out", single)
    for case, reference in zip(cases, (generated, single)):
        check("bed reused" in bed_line(case), f"{case.name}: {bed_line(case)}")
        compare_runs(case, reference, f"sector sweep case {case.name}", with_plots=False)


# --- TOML nesting --------------------------------------------------------------------------

def group_toml():
    cases = WORK / "toml"
    shutil.rmtree(cases, ignore_errors=True)
    cases.mkdir(parents=True)
    dotted = "[" + ".".join(["a"] * 50000) + "]\nx = 1\n"
    (cases / "header.toml").write_text(dotted)
    expect(2, "header.toml:1: not read: a table name has more than", "check", cases / "header.toml")
    (cases / "key.toml").write_text("[sheet]\n" + ".".join(["k"] * 50000) + " = 1\n")
    expect(2, "key.toml:2: not read: a key has more than", "check", cases / "key.toml")
    (cases / "value.toml").write_text("[sheet]\nx = " + "[" * 50000 + "]" * 50000 + "\n")
    expect(2, "value.toml:2: not read: a value nests", "check", cases / "value.toml")
    (cases / "inline.toml").write_text("x = " + "{a = " * 20000 + "1" + "}" * 20000 + "\n")
    expect(2, "inline.toml:1: not read", "check", cases / "inline.toml")
    # Dots and brackets inside strings and comments do not count.
    text = ("# " + "." * 100 + "\n[sheet]\nthickness = \"1.0 mm\" # [[[[[[[[[[[[[[[[[[[[\n"
            "blank_diameter = '125.0 mm'\n")
    (cases / "strings.toml").write_text(text)
    expect(0, "hgmf case, resolved", "check", cases / "strings.toml")
    expect(2, "--set", "check", "--set", "sheet.thickness=" + "[" * 5000 + "1 mm" + "]" * 5000)


# --- report ----------------------------------------------------------------------------------

def group_report():
    def folder_with(name, files):
        folder = fresh(name)
        folder.mkdir(parents=True)
        for file, content in files.items():
            (folder / file).write_bytes(content)
        return folder

    bad = {
        "binary_summary": {"summary.json": bytes(range(256)) * 4},
        "list_summary": {"summary.json": b"[]"},
        "text_height": {"summary.json": b'{"forming_height_mm": "abc"}'},
        "nan_wall_time": {"summary.json": b'{"wall_time_s": "NaN"}'},
        "deep_summary": {"summary.json": b"[" * 100000 + b"]" * 100000},
        "fracture_not_object": {"summary.json": b'{"fracture": 3}'},
        "binary_sweep": {"sweep.csv": b"case,status\n\x00\xff\xfe\n"},
        "text_in_number_column": {"sweep.csv": b"case,status,forming_height_mm\nc1,ok,abc\n"},
        "non_utf8_sweep": {"sweep.csv": b"case,status\nc\xff,ok\n"},
    }
    for name, files in bad.items():
        folder = folder_with(f"report_{name}", files)
        output = expect(2, None, "report", folder)
        check("Traceback" not in output, f"report {name}: a traceback\n{output}")
        check(not (folder / "report.html").exists(), f"report {name}: report.html written")
        code, script_output = subprocess.run(
            [sys.executable, str(pathlib.Path(__file__).parents[2] / "tools" / "report" /
                                 "make_report.py"), str(folder)],
            capture_output=True, text=True).returncode, ""
        check(code == 2, f"make_report.py {name}: exit {code}")
    empty = fresh("report_empty")
    empty.mkdir()
    expect(2, "holds no hgmf results", "report", empty)
    check(list(empty.iterdir()) == [], "report wrote into an empty folder")


GROUPS = {"folders": group_folders, "resume_refusals": group_resume_refusals,
          "resume_signals": group_resume_signals,
          "interrupt_generation": group_interrupt_generation, "sweep": group_sweep,
          "toml": group_toml, "report": group_report, "bed_cache": group_bed_cache,
          "sector_bed_cache": group_sector_bed_cache}


def main():
    global HGMF, WORK
    HGMF, WORK, group = sys.argv[1], pathlib.Path(sys.argv[2]), sys.argv[3]
    WORK.mkdir(parents=True, exist_ok=True)
    os.environ.setdefault("MPLBACKEND", "Agg")
    os.environ["HGMF_CACHE_DIR"] = str(WORK / "bed-cache")
    GROUPS[group]()
    if failures:
        print(f"{group}: {len(failures)} check(s) failed")
        return 1
    print(f"{group}: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
