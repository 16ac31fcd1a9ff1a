#pragma once
// The pieces of the coupled model that every bed shares (process_model.cpp builds them,
// the slice and the sector bed alike use them): the chamber's geometry on the granule side
// and the FE sheet with its tools.
#include <vector>

#include "core/vec2.hpp"
#include "coupling/process_model.hpp"

namespace hgmf::coupling {

/// The granule side of the tools in the meridian plane (x = r; in the full planar section x
/// runs from -R to R; y = z).
struct SliceGeometry {
  double chamber_radius_m;
  double x_min_m;      ///< the slice's left edge: the axis (half) or the mirrored wall (full)
  double sheet_top_m;  ///< the sheet's upper face at the start (z = t0)
  double bed_top_m;    ///< sheet_top + bed height
  double wall_top_m;   ///< how far the chamber and the axis walls reach up
  double bottom_m;     ///< how far the axis wall reaches down (below the cone)
};

[[nodiscard]] SliceGeometry slice_geometry(const CoupledSpec& spec);

/// Chamber wall down to the holder's round, the round in 8 chords, the holder face out to
/// beyond the blank, at x = r >= 0: the particles meet one polyline.
[[nodiscard]] std::vector<Vec2> chamber_polyline(const CoupledSpec& spec,
                                                 const SliceGeometry& slice);

/// The FE sheet, once the bed's step is known: mass scaling brings the sheet's stable step
/// to the bed's (one shared step in the concurrent scheme; docs/coupling.md).  Sets
/// model.sheet, the tools, the damping and model.face.
void add_sheet(ProcessModel& model, const CoupledSpec& spec);

}  // namespace hgmf::coupling
