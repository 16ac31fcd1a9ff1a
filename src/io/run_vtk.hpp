#pragma once
// ParaView time series of `hgmf run` (docs/outputs.md): particles, contacts (the force-chain
// network), the sheet's generatrix and the sheet revolved into 3D, and the tools (die, blank
// holder, chamber wall, punch), for a sphere bed its spheres with their copies round the
// axis (sphere_vtk.hpp), one dataset per saved stage, each series a .pvd rewritten
// atomically as stages are added (so a resumed run continues the same series).
#include <filesystem>
#include <string>
#include <vector>

#include "coupling/coupled_run.hpp"
#include "io/vtk_writer.hpp"

namespace hgmf::io {

class RunVtkSeries {
 public:
  /// `folder`: the run's output folder; the .pvd files go there, the stages into
  /// sub-folders per series.  Without `with_contacts` the contact series is not written
  /// (output.contacts = false); `pressure_window_m` is pressure.csv's averaging window.
  RunVtkSeries(const std::filesystem::path& folder, const coupling::CoupledSpec& spec,
               bool with_contacts = true, double pressure_window_m = 0.0);

  void write_stage(const coupling::Stage& stage, const coupling::StageSnapshot& snapshot);

  /// What the series write, relative to the run's folder (for its manifest): the series'
  /// folders, their .pvd collections, and the datasets of one stage.  `with_spheres`: a
  /// sphere bed's run, which adds the spheres' series (spheres.pvd, spheres/stage_N.vtp).
  [[nodiscard]] static std::vector<std::string> folders(bool with_contacts = true,
                                                        bool with_spheres = false);
  [[nodiscard]] static std::vector<std::string> collections(bool with_contacts = true,
                                                            bool with_spheres = false);
  [[nodiscard]] static std::vector<std::string> stage_files(int stage_index,
                                                            bool with_contacts = true,
                                                            bool with_spheres = false);

 private:
  void write_contacts(const coupling::Stage& stage, const coupling::StageSnapshot& snapshot);
  void write_sheet_and_tools(const coupling::Stage& stage, const coupling::StageSnapshot& snapshot);
  void write_spheres(const coupling::Stage& stage, const coupling::StageSnapshot& snapshot);

  std::filesystem::path folder_;
  coupling::CoupledSpec spec_;
  bool with_contacts_;
  double pressure_window_m_;
  bool with_spheres_;
  vtk::PvdSeries particles_, contacts_, sheet_, sheet_3d_, tools_, tools_3d_, spheres_;
};

}  // namespace hgmf::io
