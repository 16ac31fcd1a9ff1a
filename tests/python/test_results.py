#!/usr/bin/env python3
"""The shared result reader (tools/hgmf_results.py, hgmf.results): CSV columns as numpy
arrays with the unit of their name's suffix, conversion to SI, and the resolved case.toml
read back in SI, every key equal to what the C++ schema holds.

    PYTHONPATH=build/python python3 tests/python/test_results.py WORK_DIR
"""
import math
import pathlib
import sys
import unittest

import numpy as np

import hgmf
from hgmf import results

WORK = pathlib.Path()


class Columns(unittest.TestCase):
    def test_units_from_suffixes(self):
        expected = {"forming_height_mm": ("mm", 1e-3), "punch_force_kN": ("kN", 1e3),
                    "pressure_MPa": ("MPa", 1e6), "temperature_C": ("degC", 1.0),
                    "force_N_per_m": ("N/m", 1.0), "stiffness_N_per_m2": ("N/m^2", 1.0),
                    "time_s": ("s", 1.0), "thinning_percent": ("%", 1e-2),
                    "vx_m_per_s": ("m/s", 1.0), "radius_m": ("m", 1.0),
                    "major_strain": ("", 1.0), "flange_diameter_ratio": ("", 1.0),
                    "stage": ("", 1.0)}
        for name, unit in expected.items():
            self.assertEqual(results.unit_of(name), unit, name)

    def test_table(self):
        path = WORK / "table.csv"
        path.write_text("# a comment\nstage,r_mm,pressure_MPa,zone\n0,1.5,2.0,cone\n"
                        "1,2.5,,flange\n", encoding="utf-8")
        table = results.read_table(path, required=("r_mm",))
        self.assertEqual(len(table), 2)
        np.testing.assert_array_equal(table["r_mm"], [1.5, 2.5])
        np.testing.assert_allclose(table.si("r_mm"), [1.5e-3, 2.5e-3], rtol=1e-15)
        self.assertTrue(math.isnan(table["pressure_MPa"][1]))
        self.assertEqual(list(table["zone"]), ["cone", "flange"])
        self.assertEqual(table.units, {"stage": "", "r_mm": "mm", "pressure_MPa": "MPa",
                                       "zone": ""})
        self.assertEqual(len(table.where(table["stage"] == 1)), 1)
        with self.assertRaises(results.ResultError):
            table.si("zone")
        with self.assertRaises(results.ResultError) as caught:
            results.read_table(path, required=("z_mm",))
        self.assertIn("z_mm", str(caught.exception))
        with self.assertRaises(results.ResultError):
            results.read_table(WORK / "absent.csv")


    def test_all_number_tables_read_alike_by_either_reader(self):
        # A file of numbers only takes numpy's reader; the same data behind a comment line
        # takes the general one: the same columns, the same values (CRLF and a BOM too).
        body = "a_mm,b,c\r\n1.5,-2e-3,7\r\n3,inf,0.1\r\n-0.0,1e300,nan\r\n"
        fast = WORK / "numbers.csv"
        fast.write_bytes(("\ufeff" + body).encode("utf-8"))
        general = WORK / "numbers_commented.csv"
        general.write_text("# the same numbers\n" + body.replace("\r\n", "\n"), encoding="utf-8")
        a = results.read_table(fast, required=("b",))
        b = results.read_table(general)
        self.assertEqual(list(a.columns), ["a_mm", "b", "c"])
        self.assertEqual(list(a.columns), list(b.columns))
        for name in a.columns:
            self.assertEqual(a[name].dtype, np.float64)
            np.testing.assert_array_equal(a[name], b[name])
        self.assertEqual(str(a["a_mm"][2]), "-0.0")
        with self.assertRaises(results.ResultError) as caught:
            results.read_table(fast, required=("z_mm",))
        self.assertIn("z_mm", str(caught.exception))
        # Ragged rows, empty cells and a header alone go the general way, as before.
        ragged = WORK / "ragged.csv"
        ragged.write_text("a,b\n1,2\n3\n4,\n", encoding="utf-8")
        table = results.read_table(ragged)
        np.testing.assert_array_equal(table["a"], [1.0, 3.0, 4.0])
        self.assertTrue(math.isnan(table["b"][1]) and math.isnan(table["b"][2]))
        header_only = WORK / "header_only.csv"
        header_only.write_text("a,b\n", encoding="utf-8")
        self.assertEqual(len(results.read_table(header_only)), 0)


class ResolvedCase(unittest.TestCase):
    def test_every_key_reads_back_as_the_schema_holds_it(self):
        case = hgmf.Case()
        case.set("sheet.thickness", "1.234567 mm")
        case.set("process.temperature", "523.15 K")
        path = WORK / "case.toml"
        path.write_text(case.to_toml(), encoding="utf-8")
        read = results.read_case(path)
        for key in hgmf.Case.keys():
            value = case[key]
            if isinstance(value, float) and hgmf.Case.unit(key):
                self.assertEqual(read[key], value, key)
        self.assertAlmostEqual(read["process.temperature"], 250.0, delta=1e-9)


if __name__ == "__main__":
    WORK = pathlib.Path(sys.argv.pop(1))
    WORK.mkdir(parents=True, exist_ok=True)
    unittest.main()
