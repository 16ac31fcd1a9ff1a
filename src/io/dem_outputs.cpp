#include "io/dem_outputs.hpp"

#include "io/csv.hpp"

namespace hgmf::io {

void write_compression_csv(const std::filesystem::path& file,
                           const std::span<const dem::CurvePoint> curve) {
  CsvTable table({"axial_strain", "axial_stress_MPa", "porosity"});
  for (const auto& point : curve)
    table.add_row({point.axial_strain, point.axial_stress_Pa * 1e-6, point.porosity});
  table.write(file);
}

void write_sensors_csv(const std::filesystem::path& file,
                       const std::span<const dem::PressureSensorReading> readings) {
  CsvTable table({"load_MPa", "sensor", "kind", "position_mm", "pressure_MPa"});
  for (const auto& reading : readings)
    table.add_row({reading.load_Pa * 1e-6, static_cast<std::int64_t>(reading.sensor),
                   std::string(reading.kind == dem::SensorKind::radial ? "radial" : "axial"),
                   reading.position_m * 1e3, reading.pressure_Pa * 1e-6});
  table.write(file);
}

void write_contacts_csv(const std::filesystem::path& file,
                        const std::span<const dem::ContactRecord> contacts) {
  CsvTable table({"x1_mm", "y1_mm", "x2_mm", "y2_mm", "force_N_per_m"});
  for (const auto& contact : contacts)
    table.add_row({contact.centre_m.x * 1e3, contact.centre_m.y * 1e3,
                   contact.other_point_m.x * 1e3, contact.other_point_m.y * 1e3,
                   norm(contact.force_N_per_m)});
  table.write(file);
}

}  // namespace hgmf::io
