#include "io/csv.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <stdexcept>
#include <system_error>

#include <fmt/format.h>

#include "core/errors.hpp"
#include "io/atomic_file.hpp"

namespace hgmf::io {

std::string format_number(const double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  // 32 characters hold the longest shortest-round-trip form ("-2.2250738585072014e-308").
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return {buffer.data(), result.ptr};
}

namespace {

bool needs_quotes(const std::string_view text) {
  if (text.empty()) return false;
  if (text.front() == ' ' || text.back() == ' ' || text.front() == '\t' || text.back() == '\t')
    return true;
  return text.find_first_of(",\"\r\n") != std::string_view::npos;
}

std::string csv_quoted(const std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

}  // namespace

std::string format_cell(const CsvCell& cell) {
  if (const auto* number = std::get_if<double>(&cell)) return format_number(*number);
  if (const auto* integer = std::get_if<std::int64_t>(&cell)) return std::to_string(*integer);
  const auto& text = std::get<std::string>(cell);
  return needs_quotes(text) ? csv_quoted(text) : text;
}

CsvTable::CsvTable(std::vector<std::string> column_names) : names_(std::move(column_names)) {
  if (names_.empty()) throw std::invalid_argument("CsvTable: no columns");
  std::set<std::string_view> seen;
  for (const auto& name : names_) {
    if (name.empty() || name.find_first_of(",\"\r\n") != std::string::npos || needs_quotes(name))
      throw std::invalid_argument(fmt::format("CsvTable: bad column name '{}'", name));
    if (!seen.insert(name).second)
      throw std::invalid_argument(fmt::format("CsvTable: column '{}' twice", name));
  }
}

void CsvTable::add_row(std::vector<CsvCell> row) {
  if (row.size() != names_.size())
    throw std::invalid_argument(
        fmt::format("CsvTable: a row of {} cells for {} columns", row.size(), names_.size()));
  rows_.push_back(std::move(row));
}

std::string CsvTable::to_string() const {
  std::string text;
  const auto append_line = [&text](const auto& cells, const auto& format) {
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (i > 0) text += ',';
      text += format(cells[i]);
    }
    text += '\n';
  };
  append_line(names_, [](const std::string& name) { return name; });
  for (const auto& row : rows_)
    append_line(row, [](const CsvCell& cell) { return format_cell(cell); });
  return text;
}

void CsvTable::write(const std::filesystem::path& path) const {
  write_file_atomically(path, to_string());
}

const std::vector<double>& CsvColumns::column(const std::string_view name) const {
  const auto found = columns.find(name);
  if (found == columns.end())
    throw InputError(file, 0, {}, fmt::format("no column '{}' was read", name));
  return found->second;
}

namespace {

/// One record (a line, or several when a quoted cell holds line breaks).
struct Record {
  int line = 0;  ///< where it starts, 1-based
  std::vector<std::string> cells;
};

std::string_view trimmed(std::string_view text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t\r");
  return text.substr(first, last - first + 1);
}

/// Split the text into records (RFC 4180 quoting; "\r\n" or "\n" line ends), skipping
/// blank lines and '#' comment lines.
std::vector<Record> split_records(std::string_view text, const std::string& file) {
  std::vector<Record> records;
  int line = 1;
  std::size_t position = 0;
  while (position < text.size()) {
    Record record;
    record.line = line;
    std::string cell;
    bool in_quotes = false;
    bool was_quoted = false;
    const auto finish_cell = [&] {
      record.cells.push_back(was_quoted ? cell : std::string(trimmed(cell)));
      cell.clear();
      was_quoted = false;
    };
    // A line that is blank or a comment is skipped whole.
    const auto line_end = text.find('\n', position);
    const auto first_line =
        trimmed(text.substr(position, line_end == std::string_view::npos ? std::string_view::npos
                                                                         : line_end - position));
    if (first_line.empty() || first_line.front() == '#') {
      position = line_end == std::string_view::npos ? text.size() : line_end + 1;
      ++line;
      continue;
    }
    for (; position < text.size(); ++position) {
      const char c = text[position];
      if (in_quotes) {
        if (c == '"') {
          if (position + 1 < text.size() && text[position + 1] == '"') {
            cell += '"';
            ++position;
          } else {
            in_quotes = false;
          }
        } else {
          if (c == '\n') ++line;
          cell += c;
        }
      } else if (c == '"' && trimmed(cell).empty()) {
        in_quotes = true;
        was_quoted = true;
        cell.clear();
      } else if (c == ',') {
        finish_cell();
      } else if (c == '\n') {
        ++position;
        break;
      } else if (c != '\r') {
        if (was_quoted && c != ' ' && c != '\t')
          throw InputError(file, line, {}, "text after a closing quote; expected a comma");
        if (!was_quoted) cell += c;
      }
    }
    if (in_quotes) throw InputError(file, record.line, {}, "a quoted cell is never closed");
    finish_cell();
    records.push_back(std::move(record));
    ++line;
  }
  return records;
}

/// A finite number in plain or exponent notation ("0.25", "-1e-3", "+4"); from_chars alone
/// refuses a leading '+', which spreadsheets write.
bool parse_number(const std::string_view text, double& value) {
  std::string_view digits = text;
  if (digits.starts_with('+')) digits.remove_prefix(1);
  if (digits.empty() || digits.front() == '+' || (digits.front() == '-' && text.front() == '+'))
    return false;
  const auto result = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  return result.ec == std::errc() && result.ptr == digits.data() + digits.size() &&
         std::isfinite(value);
}

std::string read_whole_file(const std::filesystem::path& path, const std::string& label) {
  std::error_code error;
  if (!std::filesystem::exists(path, error)) throw InputError(label, 0, {}, "does not exist");
  if (std::filesystem::is_directory(path, error))
    throw InputError(label, 0, {}, "is a folder, not a CSV file");
  std::ifstream stream(path, std::ios::binary);
  if (!stream) throw InputError(label, 0, {}, "cannot be opened");
  const auto size = std::filesystem::file_size(path, error);
  if (error) throw InputError(label, 0, {}, "cannot be read: " + error.message());
  std::string text(static_cast<std::size_t>(size), '\0');
  stream.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (stream.gcount() != static_cast<std::streamsize>(text.size()))
    throw InputError(label, 0, {}, "cannot be read");
  return text;
}

}  // namespace

CsvColumns parse_csv_table(std::string_view text, const std::string& file_label,
                           const std::vector<std::string>& required_columns) {
  if (text.find('\0') != std::string_view::npos)
    throw InputError(file_label, 0, {}, "is a binary file, not a CSV table");
  constexpr std::string_view byte_order_mark = "\xEF\xBB\xBF";
  if (text.starts_with(byte_order_mark)) text.remove_prefix(byte_order_mark.size());

  const std::vector<Record> records = split_records(text, file_label);
  if (records.empty())
    throw InputError(file_label, 0, {},
                     fmt::format("is empty; expected a header line with the columns {}",
                                 fmt::join(required_columns, ",")));
  const Record& header = records.front();
  std::map<std::string_view, std::size_t, std::less<>> index_of;
  for (std::size_t i = 0; i < header.cells.size(); ++i) {
    if (!index_of.emplace(header.cells[i], i).second)
      throw InputError(file_label, header.line, {},
                       fmt::format("column '{}' appears twice in the header", header.cells[i]));
  }
  std::vector<std::size_t> indices;
  for (const auto& name : required_columns) {
    const auto found = index_of.find(name);
    if (found == index_of.end())
      throw InputError(
          file_label, header.line, {},
          fmt::format("column '{}' is missing; the header has {}; expected the columns {}", name,
                      fmt::join(header.cells, ","), fmt::join(required_columns, ",")));
    indices.push_back(found->second);
  }

  CsvColumns table{file_label, records.size() - 1, {}};
  for (const auto& name : required_columns) table.columns[name].reserve(table.n_rows);
  for (std::size_t r = 1; r < records.size(); ++r) {
    const Record& record = records[r];
    if (record.cells.size() != header.cells.size())
      throw InputError(file_label, record.line, {},
                       fmt::format("{} cells, but the header has {} columns", record.cells.size(),
                                   header.cells.size()));
    for (std::size_t c = 0; c < required_columns.size(); ++c) {
      const std::string& cell = record.cells[indices[c]];
      double value = 0.0;
      if (!parse_number(cell, value))
        throw InputError(file_label, record.line, {},
                         cell.empty() ? fmt::format("column '{}': empty cell; expected a number",
                                                    required_columns[c])
                                      : fmt::format("column '{}': \"{}\" is not a finite number",
                                                    required_columns[c], cell));
      table.columns[required_columns[c]].push_back(value);
    }
  }
  if (table.n_rows == 0)
    throw InputError(file_label, header.line, {}, "has a header but no data rows");
  return table;
}

CsvColumns read_csv_table(const std::filesystem::path& path,
                          const std::vector<std::string>& required_columns) {
  const std::string label = path.string();
  return parse_csv_table(read_whole_file(path, label), label, required_columns);
}

}  // namespace hgmf::io
