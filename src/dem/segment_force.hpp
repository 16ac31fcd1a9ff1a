#pragma once
// How a wall reports a contact's force per segment and per vertex, one text for the 2D walls
// ([N/m], Vec2) and the sphere engine's walls of revolution ([N], cylindrical components):
// the force goes to its segment and, split (1 - t, t) by its place t along the segment, to
// the segment's two vertices (an arc's two ends for its one segment).
#include <cstddef>
#include <vector>

namespace hgmf::dem {

template <class Force>
void add_segment_force(std::vector<Force>& segment_force, std::vector<Force>& vertex_force,
                       const std::size_t segment, const double t, const Force& on_wall) {
  segment_force[segment] += on_wall;
  vertex_force[segment] += (1.0 - t) * on_wall;
  vertex_force[segment + 1] += t * on_wall;
}

}  // namespace hgmf::dem
