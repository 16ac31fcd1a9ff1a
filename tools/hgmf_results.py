"""Reading hgmf's result files (docs/outputs.md) into numpy, with the units named.

One reader for the plot scripts, the report and the Python module (`hgmf.results`): it
needs only numpy, so the plots that `hgmf run` draws work without the compiled module.

    table = read_table("results/default/history.csv")
    table["forming_height_mm"]         # numpy array, as in the file (mm)
    table.units["forming_height_mm"]   # "mm"
    table.si("forming_height_mm")      # the same in SI (m)

Column names carry their unit as a suffix (`_mm`, `_kN`, `_MPa`, `_C`, ...); a column
without one is dimensionless (strains, ratios, counts) or text.
"""
import csv
import io
import json
import math
import pathlib
import warnings

import numpy as np

# Unit suffixes of the column names, the longest first (so that "_N_per_m2" is not read as
# "_m2"), each with its unit and the factor to SI (temperatures stay in degC, as inside hgmf).
UNIT_SUFFIXES = (
    ("_rad_per_s", "rad/s", 1.0),
    ("_N_per_m2", "N/m^2", 1.0),
    ("_m_per_s", "m/s", 1.0),
    ("_N_per_m", "N/m", 1.0),
    ("_per_mm", "1/mm", 1e3),
    ("_per_s", "1/s", 1.0),
    ("_percent", "%", 1e-2),
    ("_MPa", "MPa", 1e6),
    ("_GPa", "GPa", 1e9),
    ("_Pa", "Pa", 1.0),
    ("_kN", "kN", 1e3),
    ("_mm", "mm", 1e-3),
    ("_deg", "deg", math.pi / 180.0),
    ("_kg", "kg", 1.0),
    ("_C", "degC", 1.0),
    ("_s", "s", 1.0),
    ("_m", "m", 1.0),
    ("_N", "N", 1.0),
)
# The SI units that the resolved case.toml writes after its numbers (the units the case
# schema declares); a value in one of them is read as its number, nothing is converted.
SI_CASE_UNITS = ("m", "s", "N", "Pa", "rad", "degC", "m/s", "m/s^2", "1/s", "1/degC", "N/m",
                 "N/m^2", "kg/m^3", "Pa/s")


class ResultError(Exception):
    """A missing or malformed result file; the message names it."""


def unit_of(column: str):
    """(unit, factor to SI) of a column from its suffix; ("", 1.0) for none."""
    for suffix, unit, factor in UNIT_SUFFIXES:
        if column.endswith(suffix) and len(column) > len(suffix):
            return unit, factor
    return "", 1.0


class Table:
    """Columns of a CSV file: `table[name]` is a float array (empty cells nan) or, for a text
    column, an array of str; `units[name]` its unit ("" for none)."""

    def __init__(self, columns: dict, path=None):
        self.columns = columns
        self.units = {name: unit_of(name)[0] for name in columns}
        self.path = path

    def __getitem__(self, name):
        return self.columns[name]

    def __contains__(self, name):
        return name in self.columns

    def __iter__(self):
        return iter(self.columns)

    def __len__(self):
        return self.n_rows

    def keys(self):
        return self.columns.keys()

    def get(self, name, default=None):
        return self.columns.get(name, default)

    @property
    def n_rows(self) -> int:
        return len(next(iter(self.columns.values()))) if self.columns else 0

    def si(self, name):
        """A numeric column converted to SI by its unit suffix."""
        values = self.columns[name]
        if values.dtype.kind not in "fiu":
            raise ResultError(f"{self.path}: column {name} is text, not numbers")
        return values * unit_of(name)[1]

    def where(self, mask):
        """The rows where `mask` (a boolean array) holds, as a new Table."""
        return Table({name: values[mask] for name, values in self.columns.items()}, self.path)

    def __repr__(self):
        return f"Table({self.path}, {self.n_rows} rows: {', '.join(self.columns)})"


def _check_required(path, header, required):
    missing = [name for name in required if name not in header]
    if missing:
        raise ResultError(f"{path}: missing column(s) {', '.join(missing)}; "
                          f"the header has {','.join(header)}")


def _number(text: str):
    try:
        return float(text)
    except ValueError:
        return None


def _numeric_columns(text: str):
    """The header and the columns of a CSV text whose data cells are all numbers, read by
    numpy's reader (in C: about four times faster than cell by cell on the stage files of a
    run, with the same values, both parsing as Python's float does); None for any text the
    general reader must take: comments, quotes, empty cells, ragged rows, no data rows."""
    if "#" in text or '"' in text:
        return None
    first, _, body = text.partition("\n")
    header = [name.strip() for name in next(csv.reader([first]), [])]
    if not header or not body.strip():
        return None
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            data = np.loadtxt(io.StringIO(body), delimiter=",", ndmin=2, dtype=float)
    except (ValueError, UserWarning):
        return None
    if data.shape[1] != len(header):
        return None
    return header, {name: data[:, k].copy() for k, name in enumerate(header)}


def read_table(path, required=()) -> Table:
    """A CSV file with a header row.  A column whose non-empty cells are all numbers becomes a
    float array (empty cells nan), any other an array of str.  Lines starting with '#' are
    comments.  `required` columns must be present (ResultError)."""
    path = pathlib.Path(path)
    if not path.is_file():
        raise ResultError(f"{path}: does not exist")
    text = path.read_bytes().decode("utf-8-sig")  # line ends as they are, for csv
    numeric = _numeric_columns(text)
    if numeric is not None:
        header, columns = numeric
        _check_required(path, header, required)
        return Table(columns, path)
    rows = [row for row in csv.reader(io.StringIO(text, newline=""))
            if row and not row[0].lstrip().startswith("#")]
    if not rows:
        raise ResultError(f"{path}: is empty; expected a header row")
    header = [name.strip() for name in rows[0]]
    _check_required(path, header, required)
    columns = {}
    for index, name in enumerate(header):
        cells = [row[index].strip() if index < len(row) else "" for row in rows[1:]]
        numbers = [_number(cell) if cell else math.nan for cell in cells]
        if all(value is not None for value in numbers):
            columns[name] = np.array(numbers, dtype=float)
        else:
            columns[name] = np.array(cells, dtype=str)
    return Table(columns, path)


def read_json(path):
    """A JSON file as a dict, or None when it does not exist."""
    path = pathlib.Path(path)
    if not path.is_file():
        return None
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except json.JSONDecodeError as error:
        raise ResultError(f"{path}:{error.lineno}: not valid JSON: {error.msg}") from None


def read_case(path):
    """A resolved case.toml (every run writes one) as {"section.key": value}: quantities in
    SI as floats (the file writes them "<number> <SI unit>"), everything else as TOML reads
    it.  None when the file is missing or unreadable (tomllib needs Python 3.11)."""
    path = pathlib.Path(path)
    if not path.is_file():
        return None
    try:
        import tomllib
        tables = tomllib.loads(path.read_text(encoding="utf-8"))
    except Exception:  # noqa: BLE001  (no tomllib before Python 3.11, or bad TOML)
        return None
    flat = {}
    for section, keys in tables.items():
        if not isinstance(keys, dict):
            flat[section] = keys
            continue
        for key, value in keys.items():
            flat[f"{section}.{key}"] = _si_value(value)
    return flat


def _si_value(value):
    """ "0.08 m" -> 0.08; a list of such strings -> a list of floats; anything else as is.
    Only the SI units of the resolved case are accepted: a case in other units is not a
    resolved case, and its values are returned as written."""
    if isinstance(value, list):
        return [_si_value(element) for element in value]
    if not isinstance(value, str):
        return value
    number, _, unit = value.strip().partition(" ")
    if unit.strip() in SI_CASE_UNITS:
        parsed = _number(number)
        if parsed is not None:
            return parsed
    return value


class Result:
    """A result folder of hgmf (run, sweep, fld, bulge, compress, calibrate, pressure-test):
    each file is read when first asked for; a file the command does not write is None."""

    def __init__(self, folder):
        self.folder = pathlib.Path(folder)
        if not self.folder.is_dir():
            raise ResultError(f"{self.folder}: is not a folder")
        self._cache = {}

    def _table(self, name):
        if name not in self._cache:
            path = self.folder / name
            self._cache[name] = read_table(path) if path.is_file() else None
        return self._cache[name]

    @property
    def summary(self):
        """summary.json as a dict (a run), or None."""
        return read_json(self.folder / "summary.json")

    @property
    def case(self):
        """The resolved case.toml as {"section.key": SI value}, or None."""
        return read_case(self.folder / "case.toml")

    @property
    def history(self):
        return self._table("history.csv")

    @property
    def sheet(self):
        return self._table("sheet.csv")

    @property
    def pressure(self):
        return self._table("pressure.csv")

    @property
    def flc(self):
        """fld.csv: the FLC of `hgmf fld` (or of a run that computed one)."""
        return self._table("fld.csv")

    @property
    def sweep(self):
        return self._table("sweep.csv")

    def table(self, name):
        """Any CSV file of the folder by name ("compression.csv", "sensors.csv")."""
        return self._table(name)

    def stages(self, name="sheet.csv"):
        """The saved stages of sheet.csv (or pressure.csv) as a list of Tables, in order."""
        table = self._table(name)
        if table is None:
            return []
        return [table.where(table["stage"] == stage) for stage in np.unique(table["stage"])]

    def cases(self):
        """A sweep's cases as Results, in the order of sweep.csv."""
        table = self.sweep
        if table is None:
            return []
        return [Result(self.folder / name) for name in table["case"]
                if (self.folder / name).is_dir()]

    def __repr__(self):
        return f"Result({str(self.folder)!r})"
