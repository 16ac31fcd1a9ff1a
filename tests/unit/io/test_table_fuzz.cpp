// Robustness of the user's tables: random CSV text for io::parse_csv_table, the FLC table
// parser (flc::parse_flc_table_csv) and the flow-curve table (parse_csv_table +
// FlowCurve::tabulated, what read_flow_table does).  Every outcome is a table or an
// hgmf::InputError naming the source; an accepted table holds only finite numbers and
// answers every query with a finite value.  Seeded std::mt19937; a minimum number
// of trials, then more within the time budget (HGMF_FUZZ_SECONDS, fuzz_budget.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <random>
#include <sstream>
#include <string>
#include <typeinfo>
#include <vector>

#include "core/errors.hpp"
#include "flc/forming_limit_curve.hpp"
#include "fuzz_budget.hpp"
#include "io/csv.hpp"
#include "material/flow_law.hpp"

namespace hgmf::io {
namespace {

const std::vector<std::string> kCells{
    "0",      "1",    "-1",       "0.25",  "+4",  "-0",   "1e400", "1e-400",   "nan",  "inf",
    "-inf",   "",     " ",        "\"1\"", "\"",  "\"\"", "a",     "1,5",      "0x10", "1e",
    "250",    "0.01", "0.1",      "200",   "300", "1e-5", "1e308", "4e-320",   "--1",  "+-1",
    "\xff",   "\xc3", "#",        "\r",    "\t1", "1 2",  "1e3",   "-0.2",     "0.4",  "0.3",
    "\"a\"b", "1\"",  "\"1\n2\"", "1e+2",  ".5",  "5.",   "NaN",   "Infinity", "+inf", "1_000"};

/// A random CSV text: mostly a header from `columns` then rows of random cells, with random
/// structural damage (blank lines, comments, BOM, CRLF, stray quotes, missing cells).
std::string random_table(std::mt19937& random, const std::vector<std::string>& columns) {
  std::string text;
  if (random() % 10 == 0) text += "\xEF\xBB\xBF";
  if (random() % 5 == 0) text += "# a comment\n";
  std::vector<std::string> header = columns;
  if (random() % 4 == 0) header.push_back("note");
  if (random() % 15 == 0) header.push_back(header.front());  // a duplicate column
  if (random() % 15 == 0) header.erase(header.begin());      // a missing column
  if (random() % 6 == 0) std::shuffle(header.begin(), header.end(), random);
  for (std::size_t i = 0; i < header.size(); ++i) text += (i ? "," : "") + header[i];
  const char* line_end = random() % 4 == 0 ? "\r\n" : "\n";
  text += line_end;
  const int n_rows = static_cast<int>(random() % 12);
  for (int row = 0; row < n_rows; ++row) {
    if (random() % 10 == 0) text += line_end;  // blank line
    std::size_t n_cells = header.size();
    if (random() % 12 == 0) n_cells = random() % 2 == 0 ? n_cells + 1 : n_cells - 1;
    for (std::size_t c = 0; c < n_cells; ++c) {
      if (c) text += ',';
      // Mostly plausible numbers so that some tables are accepted.
      if (random() % 4 != 0) {
        text += std::to_string(static_cast<double>(random() % 1000) / 100.0);
      } else {
        text += kCells[random() % kCells.size()];
      }
    }
    text += line_end;
  }
  if (random() % 8 == 0 && !text.empty()) text.resize(random() % text.size());  // truncated
  return text;
}

TEST(TableFuzz, CsvParserGivesATableOrAnInputError) {
  std::mt19937 random(31337);
  const std::vector<std::string> columns{"axial_strain", "axial_stress_MPa"};
  int n_tables = 0;
  for (test::FuzzBudget budget(3000); budget.next();) {
    const std::string text = random_table(random, columns);
    try {
      const CsvColumns table = parse_csv_table(text, "fuzz.csv", columns);
      ++n_tables;
      for (const auto& name : columns) {
        ASSERT_EQ(table.column(name).size(), table.n_rows);
        for (const double value : table.column(name)) EXPECT_TRUE(std::isfinite(value)) << text;
      }
    } catch (const InputError& error) {
      EXPECT_EQ(error.file(), "fuzz.csv") << error.what();
    } catch (const std::exception& error) {
      ADD_FAILURE() << typeid(error).name() << ": " << error.what() << "\n" << text;
    }
  }
  EXPECT_GT(n_tables, 300);  // the generator also makes valid tables
}

TEST(TableFuzz, RandomBytesAreAnInputError) {
  std::mt19937 random(5);
  for (test::FuzzBudget budget(1000); budget.next();) {
    std::string text(random() % 200, '\0');
    for (char& c : text) c = static_cast<char>(random() % 256);
    try {
      (void)parse_csv_table(text, "bytes.csv", {"a"});
    } catch (const InputError&) {
    } catch (const std::exception& error) {
      ADD_FAILURE() << typeid(error).name() << ": " << error.what();
    }
  }
}

TEST(TableFuzz, FlowTableGivesAUsableCurveOrAnInputError) {
  std::mt19937 random(2718);
  const std::vector<std::string> columns{"temperature_C", "strain_rate_per_s", "plastic_strain",
                                         "stress_MPa"};
  int n_curves = 0;
  for (test::FuzzBudget budget(2000); budget.next();) {
    const std::string text = random_table(random, columns);
    try {
      const CsvColumns table = parse_csv_table(text, "flow.csv", columns);
      std::vector<material::FlowTablePoint> points;
      for (std::size_t i = 0; i < table.n_rows; ++i)
        points.push_back({table.column("temperature_C")[i], table.column("strain_rate_per_s")[i],
                          table.column("plastic_strain")[i], table.column("stress_MPa")[i] * 1e6});
      const material::FlowCurve curve = material::FlowCurve::tabulated(std::move(points));
      ++n_curves;
      for (const double t : {-50.0, 0.0, 2.5, 250.0, 1e6, std::nan("")}) {
        for (const double rate : {-1.0, 0.0, 1e-300, 0.01, 5.0, 1e300, std::nan("")}) {
          for (const double eps : {-1.0, 0.0, 0.05, 3.0, 1e300}) {
            const double stress = curve.flow_stress_Pa(eps, rate, t, 70e9);
            const double slope = curve.hardening_modulus_Pa(eps, rate, t, 70e9);
            EXPECT_TRUE(std::isfinite(stress) && stress > 0.0) << t << " " << rate << " " << eps;
            EXPECT_TRUE(std::isfinite(slope)) << t << " " << rate << " " << eps;
          }
        }
      }
    } catch (const InputError&) {
    } catch (const std::exception& error) {
      ADD_FAILURE() << typeid(error).name() << ": " << error.what() << "\n" << text;
    }
  }
  EXPECT_GT(n_curves, 100);
}

TEST(TableFuzz, FlcTableGivesUsableCurvesOrAnInputError) {
  std::mt19937 random(161803);
  const std::vector<std::string> columns{"temperature_C", "minor_strain", "major_strain"};
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int n_sets = 0;
  for (test::FuzzBudget budget(3000); budget.next();) {
    const long trial = budget.trial();
    std::string text;
    if (trial % 2 == 0) {
      text = random_table(random, columns);
    } else {
      // Plausible curves: a few temperatures, random V-shaped points, some damage.
      text = "temperature_C,minor_strain,major_strain\n";
      const int n_temperatures = 1 + static_cast<int>(random() % 3);
      for (int t = 0; t < n_temperatures; ++t) {
        const int n_points = 1 + static_cast<int>(random() % 6);
        for (int p = 0; p < n_points; ++p) {
          const double minor = -0.3 + 0.6 * unit(random);
          const double major = 0.05 + std::abs(minor) + 0.3 * unit(random);
          text += std::to_string(200 + 50 * t) + "," + std::to_string(minor) + "," +
                  std::to_string(major) + "\n";
        }
      }
    }
    std::istringstream stream(text);
    try {
      const flc::FormingLimitCurveSet set = flc::parse_flc_table_csv(stream, "flc.csv");
      ++n_sets;
      for (const double t : {-100.0, 200.0, 212.5, 250.0, 275.0, 1e9}) {
        const flc::FormingLimitCurve curve = set.at_temperature(t);  // must not throw
        for (int k = 0; k < 20; ++k) {
          const double major = unit(random);
          const double minor = (2.0 * unit(random) - 1.0) * major;
          const double ratio = curve.flc_ratio(major, minor);
          EXPECT_TRUE(std::isfinite(ratio) && ratio >= 0.0) << text << major << " " << minor;
          EXPECT_TRUE(std::isfinite(curve.major_limit(minor)));
        }
      }
    } catch (const InputError& error) {
      EXPECT_EQ(error.file(), "flc.csv") << error.what();
    } catch (const std::exception& error) {
      ADD_FAILURE() << typeid(error).name() << ": " << error.what() << "\n" << text;
    }
  }
  EXPECT_GT(n_sets, 200);
}

}  // namespace
}  // namespace hgmf::io
