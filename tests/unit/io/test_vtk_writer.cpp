#include "io/vtk_writer.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <zlib.h>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "unit/io/vtk_test_reader.hpp"

namespace hgmf::io::vtk {
namespace {

using namespace reading;  // NOLINT(google-build-using-namespace): the test reader

// ---------------------------------------------------------------------------------------

TEST(VtkArray, EncodesLittleEndian) {
  const double one[] = {1.0};
  const DataArray array = float64_array("x", one);
  EXPECT_EQ(array.bytes, (std::vector<std::uint8_t>{0, 0, 0, 0, 0, 0, 0xF0, 0x3F}));
  const std::int32_t minus_two[] = {-2};
  EXPECT_EQ(int32_array("i", minus_two).bytes, (std::vector<std::uint8_t>{0xFE, 0xFF, 0xFF, 0xFF}));
  const double third[] = {1.0 / 3.0};
  const DataArray rounded = float32_array("f", third);
  ASSERT_EQ(rounded.bytes.size(), 4u);
  std::uint32_t bits = 0;
  for (std::size_t i = 0; i < 4; ++i) bits |= std::uint32_t{rounded.bytes[i]} << (8 * i);
  EXPECT_EQ(std::bit_cast<float>(bits), static_cast<float>(1.0 / 3.0));
}

TEST(VtkArray, RefusesValuesThatAreNotWholeTuples) {
  const double five[] = {1, 2, 3, 4, 5};
  EXPECT_THROW((void)float64_array("v", five, 3), std::invalid_argument);
  EXPECT_THROW((void)float64_array("v", five, 0), std::invalid_argument);
  EXPECT_EQ(float64_array("v", five, 5).n_tuples(), 1u);
}

/// A square with a vertex, a line, a polyline and a polygon.
PolyData square() {
  PolyData data;
  data.points = {0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0, -0.0};
  data.verts.add({0});
  data.lines.add({0, 1});
  data.lines.add({1, 2, 3});
  data.polys.add({0, 1, 2, 3});
  const double pressure[] = {0.1, 1.0 / 3.0, -2.5e-300, 1e300};
  data.point_data.push_back(float64_array("pressure_Pa", pressure));
  const double velocity[] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  data.point_data.push_back(float32_array("velocity_m_per_s", velocity, 3));
  const std::int32_t id[] = {7, -1, 2147483647, 0};
  data.cell_data.push_back(int32_array("cell_id", id));
  const std::int64_t big[] = {1LL << 40, -3, 0, 5};
  data.cell_data.push_back(int64_array("big & <odd> \"name\"", big));
  return data;
}

TEST(VtkPolyData, ReadsBackBitExactly) {
  const ParsedFile file = parse(polydata_document(square()));
  EXPECT_NE(file.xml.find("<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
                          "header_type=\"UInt64\">"),
            std::string::npos);
  EXPECT_EQ(file.piece.at("NumberOfPoints"), "4");
  EXPECT_EQ(file.piece.at("NumberOfVerts"), "1");
  EXPECT_EQ(file.piece.at("NumberOfLines"), "2");
  EXPECT_EQ(file.piece.at("NumberOfPolys"), "1");
  expect_bits(doubles(file, "Points/Points"), square().points, "points");
  EXPECT_EQ(file.arrays.at("Points/Points").n_components, 3);
  EXPECT_EQ(ids(file, "Verts/connectivity"), (std::vector<std::int64_t>{0}));
  EXPECT_EQ(ids(file, "Lines/connectivity"), (std::vector<std::int64_t>{0, 1, 1, 2, 3}));
  EXPECT_EQ(ids(file, "Lines/offsets"), (std::vector<std::int64_t>{2, 5}));
  EXPECT_EQ(ids(file, "Polys/offsets"), (std::vector<std::int64_t>{4}));
  expect_bits(doubles(file, "PointData/pressure_Pa"), {0.1, 1.0 / 3.0, -2.5e-300, 1e300},
              "pressure");
  const auto velocity = values_of<float>(file, "PointData/velocity_m_per_s", "Float32");
  EXPECT_EQ(velocity, (std::vector<float>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}));
  EXPECT_EQ(values_of<std::int32_t>(file, "CellData/cell_id", "Int32"),
            (std::vector<std::int32_t>{7, -1, 2147483647, 0}));
  EXPECT_EQ(
      values_of<std::int64_t>(file, "CellData/big &amp; &lt;odd&gt; &quot;name&quot;", "Int64"),
      (std::vector<std::int64_t>{1LL << 40, -3, 0, 5}));
}

TEST(VtkPolyData, BlocksTileTheAppendedData) {
  const ParsedFile file = parse(polydata_document(square()));
  std::vector<std::size_t> offsets;
  for (const auto& [key, array] : file.arrays) offsets.push_back(array.offset);
  std::sort(offsets.begin(), offsets.end());
  std::size_t position = 0;
  for (const std::size_t offset : offsets) {
    EXPECT_EQ(offset, position);
    position = offset + 8 + little_endian_at(file.blob, offset, 8);
  }
  EXPECT_EQ(position, file.blob.size());
}

TEST(VtkPolyData, InconsistentDataIsRefusedBeforeWriting) {
  PolyData bad_id = square();
  bad_id.lines.add({3, 4});
  EXPECT_THROW((void)polydata_document(bad_id), std::invalid_argument);
  PolyData short_field = square();
  const double two[] = {1, 2};
  short_field.point_data.push_back(float64_array("t", two));
  EXPECT_THROW((void)polydata_document(short_field), std::invalid_argument);
  PolyData cell_count = square();
  cell_count.verts.add({2});  // now 5 cells, the cell arrays have 4 tuples
  EXPECT_THROW((void)polydata_document(cell_count), std::invalid_argument);
  PolyData twice = square();
  twice.cell_data.push_back(twice.cell_data.front());
  EXPECT_THROW((void)polydata_document(twice), std::invalid_argument);
  PolyData ragged = square();
  ragged.points.push_back(1.0);
  EXPECT_THROW((void)polydata_document(ragged), std::invalid_argument);
}

TEST(VtkUnstructuredGrid, CellsOfEveryTypeReadBack) {
  UnstructuredGrid grid;
  grid.points = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 2, 0, 0, 2, 1, 0.5};
  grid.add_cell(CellType::quad, {0, 1, 2, 3});
  grid.add_cell(CellType::triangle, {1, 4, 2});
  grid.add_cell(CellType::line, {4, 5});
  grid.add_cell(CellType::polygon, {1, 4, 5, 2, 0});
  const double thickness[] = {1e-3, 0.9e-3, 0.8e-3, 0.95e-3};
  grid.cell_data.push_back(float64_array("thickness_m", thickness));
  const double height[] = {0, 0, 0, 0, 0, 0.5};
  grid.point_data.push_back(float64_array("z_m", height));
  const ParsedFile file = parse(unstructured_grid_document(grid));
  EXPECT_EQ(file.piece.at("NumberOfPoints"), "6");
  EXPECT_EQ(file.piece.at("NumberOfCells"), "4");
  EXPECT_EQ(values_of<std::uint8_t>(file, "Cells/types", "UInt8"),
            (std::vector<std::uint8_t>{9, 5, 3, 7}));
  EXPECT_EQ(ids(file, "Cells/connectivity"),
            (std::vector<std::int64_t>{0, 1, 2, 3, 1, 4, 2, 4, 5, 1, 4, 5, 2, 0}));
  EXPECT_EQ(ids(file, "Cells/offsets"), (std::vector<std::int64_t>{4, 7, 9, 14}));
  expect_bits(doubles(file, "CellData/thickness_m"), {1e-3, 0.9e-3, 0.8e-3, 0.95e-3}, "thickness");
  expect_bits(doubles(file, "PointData/z_m"), {0, 0, 0, 0, 0, 0.5}, "z");
  expect_bits(doubles(file, "Points/Points"), grid.points, "points");

  UnstructuredGrid untyped = grid;
  untyped.types.pop_back();
  EXPECT_THROW((void)unstructured_grid_document(untyped), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------

class VtkFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = std::filesystem::temp_directory_path() /
              ("hgmf_vtk_" + std::to_string(::getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(folder_);
    std::filesystem::create_directories(folder_ / "particles");
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }

  static std::string read(const std::filesystem::path& path) {
    std::ifstream stream(path, std::ios::binary);
    std::ostringstream content;
    content << stream.rdbuf();
    return content.str();
  }

  std::filesystem::path folder_;
};

TEST_F(VtkFiles, PvdListsEveryStageWithRelativeNamesAndResumes) {
  const auto pvd = folder_ / "particles.pvd";
  {
    PvdSeries series(pvd);
    for (int stage = 1; stage <= 3; ++stage) {
      const auto file = folder_ / "particles" / ("stage_" + std::to_string(stage) + ".vtp");
      write_vtp(file, square());
      series.add(0.5 * stage, file);
    }
    series.add(1.5, folder_ / "particles" / "sheet_3.vtu", 1);
    EXPECT_EQ(series.entries().size(), 4u);
  }
  const std::string text = read(pvd);
  static const std::regex dataset(
      R"re(<DataSet timestep="([^"]*)" group="" part="(\d+)" file="([^"]*)"/>)re");
  std::vector<std::string> listed;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), dataset);
       it != std::sregex_iterator(); ++it)
    listed.push_back((*it)[1].str() + " " + (*it)[2].str() + " " + (*it)[3].str());
  EXPECT_EQ(listed, (std::vector<std::string>{
                        "0.5 0 particles/stage_1.vtp", "1 0 particles/stage_2.vtp",
                        "1.5 0 particles/stage_3.vtp", "1.5 1 particles/sheet_3.vtu"}));
  EXPECT_NE(text.find("<VTKFile type=\"Collection\""), std::string::npos);

  // A resumed run reads the series back, recomputes stage 3 and goes on.
  PvdSeries resumed(pvd);
  ASSERT_EQ(resumed.entries().size(), 4u);
  EXPECT_EQ(resumed.entries()[1].time, 1.0);
  EXPECT_EQ(resumed.entries()[3].part, 1);
  resumed.add(1.5, folder_ / "particles" / "stage_3b.vtp");
  resumed.add(2.0, folder_ / "particles" / "stage_4.vtp");
  const auto entries = read_pvd_entries(pvd);
  ASSERT_EQ(entries.size(), 5u);
  EXPECT_EQ(entries[2].file, "particles/stage_3b.vtp");
  EXPECT_EQ(entries[4].file, "particles/stage_4.vtp");
  EXPECT_EQ(entries[4].time, 2.0);
}

TEST_F(VtkFiles, ANonCollectionPvdIsAnInputError) {
  const auto pvd = folder_ / "wrong.pvd";
  write_vtp(pvd, square());
  EXPECT_THROW(PvdSeries{pvd}, InputError);
}

TEST_F(VtkFiles, ThirtyThousandParticlesStaySmall) {
  constexpr std::size_t n = 30000;
  std::vector<double> x(n), y(n), radius(n), vx(n), vy(n), fx(n), fy(n), material(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double s = static_cast<double>(i);
    x[i] = 1e-4 * std::fmod(s, 300.0);
    y[i] = 1e-4 * std::floor(s / 300.0);
    radius[i] = 1.5e-4 + 1e-6 * std::fmod(s, 7.0);
    vx[i] = std::sin(s);
    vy[i] = -std::cos(s);
    fx[i] = 1.0 / (s + 1.0);
    fy[i] = -s;
    material[i] = static_cast<double>(i % 3);
  }
  const ParticleArrays particles{x, y, radius, vx, vy, fx, fy, {{"material", material, 1}}};
  const std::string document = polydata_document(particle_polydata(particles));
  // Points 24, radius 8, velocity 24, force 24, material 8, vertex 16 bytes each.
  EXPECT_LT(document.size(), n * 104 + 4096);
  const std::string single = polydata_document(particle_polydata(particles, ScalarType::float32));
  EXPECT_LT(single.size(), n * 72 + 4096);

  const ParsedFile file = parse(document);
  const auto points = doubles(file, "Points/Points");
  ASSERT_EQ(points.size(), 3 * n);
  const auto velocity = doubles(file, "PointData/velocity_m_per_s");
  const auto force = doubles(file, "PointData/force_N_per_m");
  for (const std::size_t i : {std::size_t{0}, std::size_t{12345}, n - 1}) {
    expect_bits({points[3 * i], points[3 * i + 1], points[3 * i + 2]}, {x[i], y[i], 0.0}, "point");
    expect_bits({velocity[3 * i], velocity[3 * i + 1], velocity[3 * i + 2]}, {vx[i], vy[i], 0.0},
                "v");
    expect_bits({force[3 * i], force[3 * i + 1]}, {fx[i], fy[i]}, "f");
  }
  expect_bits(doubles(file, "PointData/radius_m"), radius, "radius");
  expect_bits(doubles(file, "PointData/material"), material, "material");
  EXPECT_EQ(ids(file, "Verts/connectivity").back(), static_cast<std::int64_t>(n - 1));
  EXPECT_EQ(values_of<float>(parse(single), "PointData/radius_m", "Float32")[6],
            static_cast<float>(radius[6]));

  std::vector<double> short_y(n - 1);
  EXPECT_THROW((void)particle_polydata({x, short_y, radius, vx, vy, fx, fy, {}}),
               std::invalid_argument);
}

TEST(VtkHelpers, ContactsAreLinesWithTheForceOnCellsAndPoints) {
  const double x1[] = {0, 1}, y1[] = {0, 0}, x2[] = {1, 1}, y2[] = {0, 2}, force[] = {10, 0.25};
  const double shear[] = {3, -4};
  const ParsedFile file = parse(polydata_document(
      contact_polydata({x1, y1, x2, y2, force, {{"shear_force_N_per_m", shear, 1}}})));
  EXPECT_EQ(file.piece.at("NumberOfLines"), "2");
  expect_bits(doubles(file, "Points/Points"), {0, 0, 0, 1, 0, 0, 1, 0, 0, 1, 2, 0}, "points");
  EXPECT_EQ(ids(file, "Lines/connectivity"), (std::vector<std::int64_t>{0, 1, 2, 3}));
  expect_bits(doubles(file, "CellData/force_N_per_m"), {10, 0.25}, "cell force");
  expect_bits(doubles(file, "PointData/force_N_per_m"), {10, 10, 0.25, 0.25}, "point force");
  expect_bits(doubles(file, "CellData/shear_force_N_per_m"), {3, -4}, "shear");
}

TEST(VtkHelpers, GeneratrixLiesInTheXYPlaneWithElementFieldsOnCells) {
  const double r[] = {0, 0.01, 0.02}, z[] = {-0.03, -0.02, 0};
  const double thickness[] = {0.8e-3, 0.9e-3};
  const double displacement[] = {0, -1, 0.5, -0.5, 1, 0};
  const Generatrix generatrix{
      r, z, {{"displacement_m", displacement, 2}}, {{"thickness_m", thickness, 1}}};
  const ParsedFile file = parse(polydata_document(generatrix_polydata(generatrix)));
  expect_bits(doubles(file, "Points/Points"), {0, -0.03, 0, 0.01, -0.02, 0, 0.02, 0, 0}, "points");
  EXPECT_EQ(ids(file, "Lines/connectivity"), (std::vector<std::int64_t>{0, 1, 1, 2}));
  expect_bits(doubles(file, "CellData/thickness_m"), {0.8e-3, 0.9e-3}, "thickness");
  expect_bits(doubles(file, "PointData/displacement_m"), {0, -1, 0, 0.5, -0.5, 0, 1, 0, 0}, "u");
  const double short_thickness[] = {1e-3};
  EXPECT_THROW((void)generatrix_polydata({r, z, {}, {{"thickness_m", short_thickness, 1}}}),
               std::invalid_argument);
}

/// The raw bytes of a vtkZLibDataCompressor block at `offset` of `blob`, checked against its
/// header; `end` is set past the block.
std::string inflate_block(const std::string& blob, const std::size_t offset, std::size_t& end) {
  const std::uint64_t n_blocks = little_endian_at(blob, offset, 8);
  const std::uint64_t block = little_endian_at(blob, offset + 8, 8);
  const std::uint64_t last = little_endian_at(blob, offset + 16, 8);
  EXPECT_EQ(block, zlib_block_bytes);
  std::size_t position = offset + 24 + 8 * n_blocks;
  std::string raw;
  for (std::uint64_t b = 0; b < n_blocks; ++b) {
    const std::uint64_t compressed = little_endian_at(blob, offset + 24 + 8 * b, 8);
    const std::uint64_t expected = (b + 1 == n_blocks && last != 0) ? last : block;
    std::string out(expected, '\0');
    uLongf n_out = static_cast<uLongf>(expected);
    EXPECT_EQ(uncompress(reinterpret_cast<Bytef*>(out.data()), &n_out,
                         reinterpret_cast<const Bytef*>(blob.data() + position),
                         static_cast<uLong>(compressed)),
              Z_OK);
    EXPECT_EQ(n_out, expected);
    raw += out;
    position += compressed;
  }
  end = position;
  return raw;
}

TEST(VtkCompression, ZlibBlocksInflateToTheRawArrays) {
  // 20,000 particles: the arrays span several 32 KiB blocks, most with a partial last one.
  constexpr std::size_t n = 20000;
  std::vector<double> x(n), y(n), radius(n), vx(n), vy(n), fx(n), fy(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double s = static_cast<double>(i);
    x[i] = 1e-4 * std::fmod(s, 200.0);
    y[i] = 1e-4 * std::floor(s / 200.0);
    radius[i] = 1.5e-4;
    vx[i] = std::sin(s);
    vy[i] = std::cos(s);
    fx[i] = s;
    fy[i] = -s;
  }
  const PolyData data = particle_polydata({x, y, radius, vx, vy, fx, fy, {}});
  const std::string plain = polydata_document(data, Compression::none);
  const std::string packed = polydata_document(data, Compression::zlib);
  EXPECT_EQ(plain.find("compressor="), std::string::npos);
  EXPECT_NE(packed.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
  EXPECT_LT(packed.size(), plain.size() / 2);
  const ParsedFile raw = parse(plain);
  const ParsedFile zipped = parse(packed);
  ASSERT_EQ(raw.arrays.size(), zipped.arrays.size());
  std::vector<std::pair<std::size_t, std::size_t>> spans;
  for (const auto& [key, array] : raw.arrays) {
    const std::size_t n_bytes = little_endian_at(raw.blob, array.offset, 8);
    const std::string expected = raw.blob.substr(array.offset + 8, n_bytes);
    std::size_t end = 0;
    EXPECT_EQ(inflate_block(zipped.blob, zipped.arrays.at(key).offset, end), expected) << key;
    spans.emplace_back(zipped.arrays.at(key).offset, end);
  }
  // The compressed blocks tile the appended data.
  std::sort(spans.begin(), spans.end());
  std::size_t position = 0;
  for (const auto& [begin, end] : spans) {
    EXPECT_EQ(begin, position);
    position = end;
  }
  EXPECT_EQ(position, zipped.blob.size());
  // An empty array is a header of no blocks.
  PolyData empty;
  const ParsedFile none = parse(polydata_document(empty, Compression::zlib));
  std::size_t end = 0;
  EXPECT_EQ(inflate_block(none.blob, none.arrays.at("Points/Points").offset, end), "");
  EXPECT_EQ(end, 24u);
}

TEST(VtkHelpers, RevolvedSheetIsClosedWithOnePointOnTheAxis) {
  const double r[] = {0, 0.01, 0.02}, z[] = {-0.03, -0.02, 0};
  const double thickness[] = {0.8e-3, 0.9e-3};
  const double radial_velocity[] = {0, 0, 2, 0, 0, 0};  // (v_r, v_z) per node
  const double pressure[] = {1e6, 2e6, 3e6};
  const Generatrix generatrix{
      r,
      z,
      {{"velocity_m_per_s", radial_velocity, 2}, {"pressure_Pa", pressure, 1}},
      {{"thickness_m", thickness, 1}}};
  const UnstructuredGrid grid = revolve_generatrix(generatrix, {4, 2 * pi});
  EXPECT_EQ(grid.n_points(), 1u + 4u + 4u);
  ASSERT_EQ(grid.n_cells(), 8u);
  const ParsedFile file = parse(unstructured_grid_document(grid));
  EXPECT_EQ(values_of<std::uint8_t>(file, "Cells/types", "UInt8"),
            (std::vector<std::uint8_t>{5, 5, 5, 5, 9, 9, 9, 9}));
  const auto points = doubles(file, "Points/Points");
  // Node 1 at 90 degrees: (r cos θ, z, −r sin θ) = (0, −0.02, −0.01) up to rounding of cos.
  EXPECT_NEAR(points[3 * 2 + 0], 0.0, 1e-17);
  EXPECT_EQ(points[3 * 2 + 1], -0.02);
  EXPECT_EQ(points[3 * 2 + 2], -0.01);
  for (std::size_t p = 1; p < 9; ++p) {
    const double radius = std::hypot(points[3 * p], points[3 * p + 2]);
    EXPECT_NEAR(radius, p <= 4 ? 0.01 : 0.02, 1e-15);
  }
  // The last sector closes onto the first column: the quad of node 1-2, sector 3 uses 4, 8, 5, 1.
  const auto connectivity = ids(file, "Cells/connectivity");
  EXPECT_EQ(std::vector<std::int64_t>(connectivity.end() - 4, connectivity.end()),
            (std::vector<std::int64_t>{4, 8, 5, 1}));
  EXPECT_EQ(std::vector<std::int64_t>(connectivity.begin(), connectivity.begin() + 3),
            (std::vector<std::int64_t>{0, 1, 2}));
  expect_bits(doubles(file, "CellData/thickness_m"),
              {0.8e-3, 0.8e-3, 0.8e-3, 0.8e-3, 0.9e-3, 0.9e-3, 0.9e-3, 0.9e-3}, "thickness");
  expect_bits(doubles(file, "PointData/pressure_Pa"), {1e6, 2e6, 2e6, 2e6, 2e6, 3e6, 3e6, 3e6, 3e6},
              "pressure");
  // The radial velocity of node 1 turns with its point: at 180 degrees it points along −x.
  const auto velocity = doubles(file, "PointData/velocity_m_per_s");
  EXPECT_EQ(velocity[3 * 3 + 0], -2.0);
  EXPECT_EQ(velocity[3 * 3 + 1], 0.0);
  EXPECT_NEAR(velocity[3 * 3 + 2], 0.0, 1e-15);
}

TEST(VtkHelpers, AnOpenSweepHasAnExtraColumn) {
  const double r[] = {0.01, 0.02}, z[] = {0, 0};
  const UnstructuredGrid grid = revolve_generatrix({r, z, {}, {}}, {3, pi});
  EXPECT_EQ(grid.n_points(), 8u);
  EXPECT_EQ(grid.n_cells(), 3u);
  EXPECT_NEAR(grid.points[3 * 3 + 0], -0.01, 1e-17);  // the last column at 180 degrees
  EXPECT_THROW((void)revolve_generatrix({r, z, {}, {}}, {2, 2 * pi}), std::invalid_argument);
  EXPECT_THROW((void)revolve_generatrix({r, z, {}, {}}, {8, 7.0}), std::invalid_argument);
  const double negative[] = {-0.01, 0.02};
  EXPECT_THROW((void)revolve_generatrix({negative, z, {}, {}}), std::invalid_argument);
}

TEST(VtkHelpers, ToolProfilesCarryTheirIndex) {
  const double die_r[] = {0.04, 0.045, 0.06}, die_z[] = {-0.004, 0, 0};
  const double holder_r[] = {0.045, 0.07}, holder_z[] = {0.00115, 0.00115};
  const ToolProfile tools[] = {{die_r, die_z}, {holder_r, holder_z}};
  const ParsedFile flat = parse(polydata_document(tool_profiles_polydata(tools)));
  EXPECT_EQ(ids(flat, "Lines/offsets"), (std::vector<std::int64_t>{3, 5}));
  EXPECT_EQ(values_of<std::int32_t>(flat, "CellData/tool_id", "Int32"),
            (std::vector<std::int32_t>{0, 1}));
  const UnstructuredGrid revolved = revolve_tool_profiles(tools, {6, 2 * pi});
  EXPECT_EQ(revolved.n_points(), 5u * 6u);
  const ParsedFile file = parse(unstructured_grid_document(revolved));
  const auto tool_id = values_of<std::int32_t>(file, "CellData/tool_id", "Int32");
  ASSERT_EQ(tool_id.size(), 3u * 6u);
  EXPECT_EQ(std::count(tool_id.begin(), tool_id.end(), 0), 12);
  EXPECT_EQ(std::count(tool_id.begin(), tool_id.end(), 1), 6);
  EXPECT_GE(ids(file, "Cells/connectivity").front(), 0);
}

/// The interpreter for the checker: $HGMF_PYTHON, else Debian's /usr/bin/python3, which sees
/// the Debian package python3-numpy (a pyenv or venv python3 earlier on PATH may not).
std::string python3() {
  if (const char* chosen = std::getenv("HGMF_PYTHON")) return chosen;
  return std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
}

/// tools/plots/check_vtk.py reads the files with numpy as a third party would (ParaView is not
/// installed where the tests run) and must see the same values.
TEST_F(VtkFiles, PythonCheckerReadsTheSameValues) {
  const double r[] = {0, 0.01, 0.02}, z[] = {-0.03, -0.02, 0};
  const double thickness[] = {0.8e-3, 1.0 / 3.0};
  write_vtu(folder_ / "particles" / "sheet.vtu",
            revolve_generatrix({r, z, {}, {{"thickness_m", thickness, 1}}}, {5, 2 * pi}));
  write_vtp(folder_ / "particles" / "square.vtp", square());
  PvdSeries series(folder_ / "all.pvd");
  series.add(0.0, folder_ / "particles" / "square.vtp");
  series.add(0.0, folder_ / "particles" / "sheet.vtu", 1);
  const std::string command = python3() + " " + HGMF_SOURCE_DIR + "/tools/plots/check_vtk.py " +
                              (folder_ / "all.pvd").string() + " 2>&1";
  std::FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  std::array<char, 4096> buffer{};
  for (std::size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0;)
    output.append(buffer.data(), n);
  EXPECT_EQ(::pclose(pipe), 0) << output;
  for (const char* line :
       {"square.vtp PointData pressure_Pa Float64 1 4 0.1 1e+300",
        "square.vtp PointData velocity_m_per_s Float32 3 4 1.0 12.0",
        "square.vtp CellData cell_id Int32 1 4 7 0",
        "sheet.vtu CellData thickness_m Float64 1 10 0.0008 0.3333333333333333",
        "sheet.vtu Cells types UInt8 1 10 5 9", "all.pvd DataSet 0 1 particles/sheet.vtu"})
    EXPECT_NE(output.find(line), std::string::npos) << line << "\nnot in\n" << output;
}

}  // namespace
}  // namespace hgmf::io::vtk
