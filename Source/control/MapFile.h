#pragma once
// The playability-map file format (text, one cell per line; see docs/maps.md, "File format"):
//
//   # arco playability map
//   format_version,2
//   string,A            semitones,0 ... (one key,value per line: the grid, the window, the tolerance)
//   cells
//   force_index,speed_index,contact_force_n,bow_speed_m_per_s,regime,stick_fraction,slip_frequency_hz,jitter,slips_per_period
//   0,0,0.05,0.02,sticking,1,nan,nan,0
//   ...
//   end,1089,fnv1a64:0123456789abcdef
//
// The trailer carries the cell count, so a truncated file is caught, and a checksum of every byte
// before it, so a changed digit is caught too. The reader checks every field against what the
// string and window can produce: a corrupt, truncated or implausible map is rejected with the line
// at fault (and a short, escaped excerpt), never read as zeros or as a different map.

#include <filesystem>
#include <string>
#include <string_view>

#include "control/PlayabilityMap.h"

namespace arco {

std::string formatMap(const PlayabilityMap& map);
// Throws std::runtime_error "<source>:<line>: <what is wrong>".
PlayabilityMap parseMap(std::string_view text, const std::string& source = "map");
// Also refuses, naming the file, a directory, a FIFO or device, and a file too large to be a map.
PlayabilityMap loadMap(const std::filesystem::path& path);

} // namespace arco
