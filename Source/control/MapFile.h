#pragma once
// The playability-map file format (text, one cell per line; see docs/map-format.md):
//
//   # arco playability map
//   format_version,1
//   string,A            semitones,0 ... (one key,value per line: the grid, the window, the tolerance)
//   cells
//   force_index,speed_index,contact_force_n,bow_speed_m_per_s,regime,stick_fraction,slip_frequency_hz,jitter,slips_per_period
//   0,0,0.05,0.02,sticking,1,nan,nan,0
//   ...
//   end,1089
//
// The trailer carries the cell count, so a truncated file is caught, and the reader checks every
// field: a corrupt or truncated map is rejected with the line at fault, never read as zeros.

#include <filesystem>
#include <string>
#include <string_view>

#include "control/PlayabilityMap.h"

namespace arco {

std::string formatMap(const PlayabilityMap& map);
// Throws std::runtime_error "<source>:<line>: <what is wrong>".
PlayabilityMap parseMap(std::string_view text, const std::string& source = "map");
PlayabilityMap loadMap(const std::filesystem::path& path);

} // namespace arco
