#include "io/csv.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "core/errors.hpp"

namespace hgmf::io {
namespace {

double read_back(const std::string& text) {
  double value = 0.0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  EXPECT_EQ(result.ptr, text.data() + text.size()) << text;
  return value;
}

TEST(FormatNumber, IsTheShortestTextThatReadsBackExactly) {
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(250.0), "250");
  EXPECT_EQ(format_number(-1.5e-5), "-1.5e-05");
  EXPECT_EQ(format_number(0.0), "0");
  const double awkward[] = {1.0 / 3.0,
                            2.0 / 3.0 * 1e-300,
                            123456.789e10,
                            std::numeric_limits<double>::denorm_min(),
                            std::numeric_limits<double>::max(),
                            -0.1 - 0.2};
  for (const double value : awkward) {
    const std::string text = format_number(value);
    EXPECT_EQ(read_back(text), value) << text;
    EXPECT_LE(text.size(), 24u) << text;
  }
}

TEST(FormatNumber, NonFiniteValuesAreWordsThatNumpyReads) {
  EXPECT_EQ(format_number(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(format_number(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(format_number(-std::numeric_limits<double>::infinity()), "-inf");
}

TEST(FormatCell, QuotesOnlyTextThatNeedsIt) {
  EXPECT_EQ(format_cell(CsvCell{std::string("die-fillet")}), "die-fillet");
  EXPECT_EQ(format_cell(CsvCell{std::string("a,b")}), "\"a,b\"");
  EXPECT_EQ(format_cell(CsvCell{std::string("say \"hi\"")}), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(format_cell(CsvCell{std::string("two\nlines")}), "\"two\nlines\"");
  EXPECT_EQ(format_cell(CsvCell{std::int64_t{-42}}), "-42");
}

TEST(CsvTable, WritesHeaderAndRows) {
  CsvTable table({"stage", "r_mm", "fracture_zone"});
  table.add_row({std::int64_t{1}, 0.1, std::string("cone")});
  table.add_row({std::int64_t{2}, 40.25, std::string("die-fillet")});
  EXPECT_EQ(table.n_rows(), 2u);
  EXPECT_EQ(table.to_string(), "stage,r_mm,fracture_zone\n1,0.1,cone\n2,40.25,die-fillet\n");
}

TEST(CsvTable, RefusesBadColumnsAndRowsOfTheWrongLength) {
  EXPECT_THROW(CsvTable({}), std::invalid_argument);
  EXPECT_THROW(CsvTable({"a", "a"}), std::invalid_argument);
  EXPECT_THROW(CsvTable({"a,b"}), std::invalid_argument);
  EXPECT_THROW(CsvTable({""}), std::invalid_argument);
  CsvTable table({"a", "b"});
  EXPECT_THROW(table.add_row({1.0}), std::invalid_argument);
}

class CsvFile : public ::testing::Test {
 protected:
  std::filesystem::path write(const std::string& text) {
    const auto path = std::filesystem::temp_directory_path() /
                      ("hgmf_csv_" + std::to_string(::getpid()) + "_" +
                       ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".csv");
    std::ofstream(path, std::ios::binary) << text;
    files_.push_back(path);
    return path;
  }
  void TearDown() override {
    for (const auto& file : files_) std::filesystem::remove(file);
  }

  /// The message of the InputError that reading `text` for `columns` throws.
  std::string error_for(const std::string& text, const std::vector<std::string>& columns) {
    const auto path = write(text);
    try {
      (void)read_csv_table(path, columns);
    } catch (const InputError& error) {
      EXPECT_EQ(error.file(), path.string());
      return error.what();
    }
    ADD_FAILURE() << "no InputError for:\n" << text;
    return {};
  }

 private:
  std::vector<std::filesystem::path> files_;
};

TEST_F(CsvFile, WrittenTableReadsBackBitExactly) {
  CsvTable table({"axial_strain", "axial_stress_MPa", "note"});
  const double strains[] = {0.0, 1.0 / 3.0, 0.1 + 0.2, 7.123456789012345e-4};
  for (const double strain : strains)
    table.add_row({strain, strain * 1e3 / 7.0, std::string("x,y")});
  const auto path = write("");
  table.write(path);
  const CsvColumns columns = read_csv_table(path, {"axial_stress_MPa", "axial_strain"});
  ASSERT_EQ(columns.n_rows, 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(columns.column("axial_strain")[i], strains[i]);
    EXPECT_EQ(columns.column("axial_stress_MPa")[i], strains[i] * 1e3 / 7.0);
  }
  EXPECT_THROW((void)columns.column("porosity"), InputError);
}

TEST_F(CsvFile, AcceptsCommentsBlanksQuotesCrlfAndByteOrderMark) {
  const auto path = write(
      "\xEF\xBB\xBF# measured at 250 degC\r\n"
      " temperature_C , \"minor_strain\",major_strain,source\r\n"
      "\r\n"
      "250, -0.1 ,0.3,\"lab, 2024\"\r\n"
      "# a comment between rows\n"
      "+250,\"0.2\",4.5e-1,\"two\nlines\"\n"
      "250,0,0.25,x");
  const CsvColumns table = read_csv_table(path, {"temperature_C", "minor_strain", "major_strain"});
  ASSERT_EQ(table.n_rows, 3u);
  EXPECT_EQ(table.column("minor_strain"), (std::vector<double>{-0.1, 0.2, 0.0}));
  EXPECT_EQ(table.column("major_strain"), (std::vector<double>{0.3, 0.45, 0.25}));
  EXPECT_EQ(table.column("temperature_C"), (std::vector<double>{250, 250, 250}));
}

TEST_F(CsvFile, MissingColumnNamesTheColumnTheHeaderLineAndWhatIsExpected) {
  const std::string message =
      error_for("# comment\naxial_strain,stress\n0,1\n", {"axial_strain", "axial_stress_MPa"});
  EXPECT_NE(message.find(":2: column 'axial_stress_MPa' is missing"), std::string::npos) << message;
  EXPECT_NE(message.find("axial_strain,axial_stress_MPa"), std::string::npos) << message;
}

TEST_F(CsvFile, NonNumberCellNamesLineAndColumn) {
  const std::string message = error_for("a,b\n1,2\n3,abc\n", {"a", "b"});
  EXPECT_NE(message.find(":3: column 'b': \"abc\" is not a finite number"), std::string::npos)
      << message;
}

TEST_F(CsvFile, EveryKindOfBadCellIsRefused) {
  for (const std::string cell : {"", "1.0.0", "1e", "nan", "inf", "0x10", "+-1", "++1", "1 2"}) {
    // A second column, so that an empty cell is not a blank (skipped) line.
    const std::string message = error_for("a,b\n" + cell + ",1\n", {"a"});
    EXPECT_NE(message.find(":2: column 'a'"), std::string::npos) << cell << ": " << message;
  }
}

TEST_F(CsvFile, LineNumbersCountLinesInsideQuotedCells) {
  const std::string message = error_for("a,b\n1,\"x\ny\"\nz,2\n", {"a"});
  EXPECT_NE(message.find(":4: column 'a'"), std::string::npos) << message;
}

TEST_F(CsvFile, StructuralProblemsAreInputErrors) {
  EXPECT_NE(error_for("a,b\n1,2,3\n", {"a"}).find(":2: 3 cells, but the header has 2 columns"),
            std::string::npos);
  EXPECT_NE(error_for("a,a\n1,2\n", {"a"}).find("appears twice"), std::string::npos);
  EXPECT_NE(error_for("a,b\n", {"a"}).find("no data rows"), std::string::npos);
  EXPECT_NE(error_for("# only a comment\n\n", {"a"}).find("is empty"), std::string::npos);
  EXPECT_NE(error_for("a\n\"1\n", {"a"}).find(":2: a quoted cell is never closed"),
            std::string::npos);
  EXPECT_NE(error_for("a\n\"1\"2\n", {"a"}).find("after a closing quote"), std::string::npos);
  EXPECT_NE(error_for(std::string("a\n1\0\n", 5), {"a"}).find("binary"), std::string::npos);
}

TEST_F(CsvFile, MissingFileAndFolderAreInputErrors) {
  const auto missing = std::filesystem::temp_directory_path() / "hgmf_no_such_table.csv";
  try {
    (void)read_csv_table(missing, {"a"});
    FAIL();
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("does not exist"), std::string::npos);
  }
  EXPECT_THROW((void)read_csv_table(std::filesystem::temp_directory_path(), {"a"}), InputError);
}

}  // namespace
}  // namespace hgmf::io
