#pragma once
// A reader for the VTK XML files of io/vtk_writer.hpp, written independently of the writer:
// it parses the XML part with regular expressions and decodes the appended blocks (written
// uncompressed) byte by byte, little-endian.  For the io tests.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <map>
#include <regex>
#include <string>
#include <vector>

namespace hgmf::io::vtk::reading {

struct ParsedArray {
  std::string type;
  int n_components = 1;
  std::size_t offset = 0;
};

struct ParsedFile {
  std::string xml;                            ///< everything before <AppendedData
  std::string blob;                           ///< the bytes after '_'
  std::map<std::string, ParsedArray> arrays;  ///< by "Section/Name", e.g. "PointData/radius_m"
  std::map<std::string, std::string> piece;   ///< the Piece element's attributes
};

inline std::map<std::string, std::string> attributes_of(const std::string& tag) {
  static const std::regex attribute(R"re((\w+)="([^"]*)")re");
  std::map<std::string, std::string> out;
  for (auto it = std::sregex_iterator(tag.begin(), tag.end(), attribute);
       it != std::sregex_iterator(); ++it)
    out[(*it)[1].str()] = (*it)[2].str();
  return out;
}

inline ParsedFile parse(const std::string& document) {
  ParsedFile file;
  const auto appended = document.find("<AppendedData encoding=\"raw\">");
  EXPECT_NE(appended, std::string::npos);
  const auto underscore = document.find('_', appended);
  const auto closing = document.rfind("\n  </AppendedData>\n</VTKFile>\n");
  EXPECT_NE(closing, std::string::npos);
  EXPECT_EQ(closing + std::strlen("\n  </AppendedData>\n</VTKFile>\n"), document.size());
  file.xml = document.substr(0, appended);
  file.blob = document.substr(underscore + 1, closing - underscore - 1);

  static const std::regex tag(R"(<(/?)(\w+)([^>]*?)(/?)>)");
  std::vector<std::string> open;
  for (auto it = std::sregex_iterator(file.xml.begin(), file.xml.end(), tag);
       it != std::sregex_iterator(); ++it) {
    const std::string name = (*it)[2].str();
    if ((*it)[1].length() > 0) {
      EXPECT_FALSE(open.empty());
      EXPECT_EQ(open.back(), name);
      open.pop_back();
      continue;
    }
    const auto attributes = attributes_of((*it)[3].str());
    if (name == "Piece") file.piece = attributes;
    if (name == "DataArray") {
      const std::string key = open.back() + "/" + attributes.at("Name");
      EXPECT_EQ(attributes.at("format"), "appended");
      EXPECT_EQ(file.arrays.count(key), 0u) << key;
      file.arrays[key] = {attributes.at("type"), std::stoi(attributes.at("NumberOfComponents")),
                          std::stoull(attributes.at("offset"))};
    }
    if ((*it)[4].length() == 0) open.push_back(name);
  }
  EXPECT_EQ(open, (std::vector<std::string>{"VTKFile"}));
  return file;
}

inline std::uint64_t little_endian_at(const std::string& bytes, const std::size_t at,
                                      const std::size_t size) {
  std::uint64_t value = 0;
  for (std::size_t i = 0; i < size; ++i)
    value |= std::uint64_t{static_cast<unsigned char>(bytes.at(at + i))} << (8 * i);
  return value;
}

/// The values of one array, decoded as T (whose VTK type name must match).
template <typename T>
inline std::vector<T> values_of(const ParsedFile& file, const std::string& key,
                                const std::string& type) {
  const auto found = file.arrays.find(key);
  if (found == file.arrays.end()) {
    ADD_FAILURE() << "no array " << key;
    return {};
  }
  EXPECT_EQ(found->second.type, type) << key;
  const std::size_t n_bytes = little_endian_at(file.blob, found->second.offset, 8);
  EXPECT_EQ(n_bytes % sizeof(T), 0u);
  std::vector<T> values(n_bytes / sizeof(T));
  for (std::size_t i = 0; i < values.size(); ++i) {
    const auto bits =
        little_endian_at(file.blob, found->second.offset + 8 + i * sizeof(T), sizeof(T));
    if constexpr (sizeof(T) == 8)
      values[i] = std::bit_cast<T>(bits);
    else if constexpr (sizeof(T) == 4)
      values[i] = std::bit_cast<T>(static_cast<std::uint32_t>(bits));
    else
      values[i] = static_cast<T>(bits);
  }
  return values;
}

inline std::vector<double> doubles(const ParsedFile& file, const std::string& key) {
  return values_of<double>(file, key, "Float64");
}
inline std::vector<std::int64_t> ids(const ParsedFile& file, const std::string& key) {
  return values_of<std::int64_t>(file, key, "Int64");
}

/// Doubles compared bit for bit (EXPECT_EQ on vectors would also pass -0.0 == 0.0).
inline void expect_bits(const std::vector<double>& actual, const std::vector<double>& expected,
                        const std::string& what) {
  ASSERT_EQ(actual.size(), expected.size()) << what;
  for (std::size_t i = 0; i < actual.size(); ++i)
    EXPECT_EQ(std::bit_cast<std::uint64_t>(actual[i]), std::bit_cast<std::uint64_t>(expected[i]))
        << what << "[" << i << "]: " << actual[i] << " vs " << expected[i];
}

}  // namespace hgmf::io::vtk::reading
