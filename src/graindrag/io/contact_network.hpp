// SPDX-License-Identifier: MIT
// The contact network of a state (the force chains) as ParaView and Python files (io layer).
#pragma once

#include <string>
#include <vector>

#include "graindrag/engine/contact_records.hpp"
#include "graindrag/engine/state.hpp"

namespace graindrag::io {

/// What each contact joins: two mobile grains, a grain and a fixed wall grain, or a grain and
/// the intruder.
enum class ContactKind : int { grains = 0, wall = 1, intruder = 2 };
[[nodiscard]] ContactKind contact_kind(const engine::State& s, const engine::ContactRecord& c);

/// Legacy ASCII VTK POLYDATA, one LINE per contact in `contacts` (engine::contact_records of
/// `s`): from the grain's centre r_i to r_i − b, which is the partner's centre in the minimum
/// image (a contact across the periodic seam sticks out of the box) or, for the intruder, the
/// contact point. CELL_DATA: `force_normal` F·n with n = b/|b| (positive: repulsive),
/// `force_tangential` F·t with t = ẑ × n, `force_magnitude` |F| [k_n d] and `kind`
/// (ContactKind). Colour the lines by force_normal to see the force chains.
/// Throws IoError when the file cannot be written.
void write_contacts_vtk(const std::string& path, const engine::State& s,
                        const std::vector<engine::ContactRecord>& contacts);

/// The same contacts as CSV: id1,id2,kind,x1,y1,x2,y2,fx,fy,force_normal,force_tangential,
/// with the dumps' ids (disk index + 1; id2 = 0 for the intruder), the end points as in the VTK
/// file and F on grain id1 [k_n d]. Throws IoError when the file cannot be written.
void write_contacts_csv(const std::string& path, const engine::State& s,
                        const std::vector<engine::ContactRecord>& contacts);

}  // namespace graindrag::io
