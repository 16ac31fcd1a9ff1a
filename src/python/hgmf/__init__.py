"""hgmf from Python: cases, runs and their results.

    import hgmf
    case = hgmf.Case.from_file("cases/default.toml")   # or hgmf.Case(), Case.from_dict(...)
    case.set("sheet.thickness", "1.2 mm")               # checked as --set checks it
    case["sheet.thickness"]                             # 0.0012 (SI)
    case.as_written("sheet.thickness")                  # "1.2 mm"
    result = hgmf.run(case, out="results/py", progress=print)
    result.summary["forming_height_mm"], result.history["punch_force_kN"]

Every command of the command line has a function here (run, sweep, fld, bulge, compress,
calibrate, pressure_test) that runs it inside this process and returns the result folder as
an hgmf.Result; hgmf.read(folder) reads one that exists.  Bad input raises hgmf.InputError
(a ValueError with file, line and key); a failed run hgmf.RunError; Ctrl-C (or an exception
raised by the progress callback) stops a run or sweep at its checkpoint and raises
hgmf.Interrupted (a KeyboardInterrupt): call again with resume=True to continue.
See docs/python.md.
"""
import os
import pathlib
import tempfile

# The OpenMP threads wait passively unless the user chose otherwise: spinning threads stall
# each other on a machine where anything else runs (docs/dem.md, "Threads on a busy
# machine").  The runtime reads this when it is loaded, so it must be set before the
# extension module is imported; in a process that loaded OpenMP already it has no effect.
if "OMP_WAIT_POLICY" not in os.environ and "GOMP_SPINCOUNT" not in os.environ:
    os.environ["OMP_WAIT_POLICY"] = "passive"

from ._hgmf import (Case, InputError, Interrupted, RunError, default_case_toml, executable,
                    run_command, version)
from . import results
from .results import Result, ResultError, Table, read_case, read_json, read_table

__all__ = ["Case", "InputError", "Interrupted", "RunError", "Result", "ResultError", "Table",
           "bulge", "calibrate", "command", "compress", "default_case_toml", "executable", "fld",
           "pressure_test", "read", "read_case", "read_json", "read_table", "report", "results", "run",
           "run_command", "sweep", "version"]


# What an InputError raised here in Python (not by the C++ part) knows: nothing of a file.
InputError.file, InputError.line, InputError.key, InputError.detail = "", 0, "", ""


def _flatten(mapping, prefix=""):
    for name, value in mapping.items():
        key = f"{prefix}{name}"
        if isinstance(value, dict):
            yield from _flatten(value, key + ".")
        else:
            yield key, value


def _case_from_dict(values, base=None):
    """A case from a dict, nested by section ({"sheet": {"thickness": "1.2 mm"}}) or flat
    ({"sheet.thickness": "1.2 mm"}), set on top of `base` (default: the built-in case)."""
    case = Case() if base is None else base
    for key, value in _flatten(values):
        case.set(key, value)
    return case


Case.from_dict = staticmethod(_case_from_dict)
Case.to_dict = lambda self: {key: self.get(key) for key in Case.keys()}
Case.__repr__ = lambda self: f"<hgmf.Case {self.label}, {len(self.overrides)} set>"


def _as_case(case):
    if case is None or isinstance(case, Case):
        return case
    if isinstance(case, dict):
        return Case.from_dict(case)
    if isinstance(case, (str, os.PathLike)):
        return Case.from_file(os.fspath(case))
    raise TypeError(f"case: expected an hgmf.Case, a dict or a TOML file name, not {type(case)}")


def _case_words(case, scratch):
    """The CASE argument and --set options that give `case` on the command line."""
    if case is None:
        return []
    words = []
    if case.file is not None:
        words.append(case.file)
    elif case.text is not None:
        # TOML text has no file: the command reads it from a scratch copy.
        path = pathlib.Path(scratch) / "case.toml"
        path.write_text(case.text, encoding="utf-8")
        words.append(str(path))
    for assignment in case.overrides:
        words += ["--set", assignment]
    return words


def command(name, case=None, out=None, *arguments, force=False, resume=False, threads=None,
            quiet=True, progress=None):
    """Runs `hgmf NAME [CASE] [--out OUT] ARGUMENTS...` in this process.  Returns
    (exit status, Result of OUT or None).  `progress(label, fraction, status)` is called as
    the command goes (label "bed", "run", "sweep" ...; fraction in [0, 1])."""
    case = _as_case(case)
    with tempfile.TemporaryDirectory(prefix="hgmf_case_") as scratch:
        words = [name] + _case_words(case, scratch)
        if out is not None:
            words += ["--out", os.fspath(out)]
        if force:
            words.append("--force")
        if resume:
            words.append("--resume")
        if threads is not None:
            words += ["--threads", str(int(threads))]
        if quiet:
            words.append("--quiet")
        words += [str(argument) for argument in arguments]
        status = run_command(words, progress)
    return status, (Result(out) if out is not None and pathlib.Path(out).is_dir() else None)


def _checked(status, result, name):
    if status not in (0, 1):
        raise RunError(f"hgmf {name} ended with exit status {status}")
    return result


def run(case=None, out="results/run", *, to_fracture=False, **options):
    """`hgmf run`: the coupled simulation.  A failed run raises hgmf.RunError."""
    arguments = ["--to-fracture"] if to_fracture else []
    status, result = command("run", case, out, *arguments, **options)
    if status != 0:
        raise RunError(f"hgmf run ended with exit status {status}; see {out}/run.log")
    return result


def sweep(case=None, vary=None, out="results/sweep", *, jobs=None, to_fracture=False,
          **options):
    """`hgmf sweep`: `vary` maps keys to their values ({"process.temperature": ["200 degC",
    "250 degC"]}).  A case that fails is recorded in sweep.csv (its status column), as the
    command line does; the Result's .sweep has one row per case."""
    if not vary:
        raise InputError("vary: give at least one key and its values")
    arguments = []
    for key, values in vary.items():
        if isinstance(values, (str, bytes)) or not hasattr(values, "__iter__"):
            values = [values]
        arguments += ["--vary", f"{key}=" + ",".join(_value_text(v) for v in values)]
    if jobs is not None:
        arguments += ["--jobs", str(int(jobs))]
    if to_fracture:
        arguments.append("--to-fracture")
    return _checked(*command("sweep", case, out, *arguments, **options), "sweep")


def _value_text(value):
    if isinstance(value, bool):
        return "true" if value else "false"
    return repr(value) if isinstance(value, float) else str(value)


def fld(case=None, out="results/fld", *, temperatures=(), **options):
    """`hgmf fld`: forming-limit curves; temperatures in degC (numbers or "250 degC")."""
    arguments = []
    for temperature in temperatures:
        arguments += ["--temperature", str(temperature)]
    return _checked(*command("fld", case, out, *arguments, **options), "fld")


def bulge(case=None, out="results/bulge", **options):
    """`hgmf bulge`: the sheet under a rising uniform pressure (FE only)."""
    return _checked(*command("bulge", case, out, **options), "bulge")


def compress(case=None, out="results/compress", **options):
    """`hgmf compress`: confined compression of the bead bed (DEM)."""
    return _checked(*command("compress", case, out, **options), "compress")


def calibrate(case=None, out="results/calibrate", *, measured, **options):
    """`hgmf calibrate`: kn and ks fitted to a measured compression curve (a CSV file)."""
    return _checked(*command("calibrate", case, out, "--measured", os.fspath(measured),
                             **options), "calibrate")


def pressure_test(case=None, out="results/pressure-test", **options):
    """`hgmf pressure-test`: the bed's pressure-transfer test (DEM)."""
    return _checked(*command("pressure-test", case, out, **options), "pressure-test")


def report(folder):
    """`hgmf report`: (re)writes folder/report.html; returns the folder as a Result."""
    _checked(command("report", None, None, os.fspath(folder))[0], None, "report")
    return Result(folder)


def read(folder):
    """An existing result folder as an hgmf.Result."""
    return Result(folder)
