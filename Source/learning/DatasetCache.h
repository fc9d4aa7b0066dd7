#pragma once
// A file cache of the training data, so the many fits of a comparison board share one generation.
//
// File (docs: this header): a text header of key,value lines, a binary payload, a trailer.
//
//   arco training data
//   format_version,1
//   generator_version,1                    (kDatasetGeneratorVersion)
//   string.name,A   string.semitones,0 ... (the whole BowedStringSetup)
//   seed,1
//   map,A+0/seconds/fnv1a64:...            (mapIdentity of the teacher)
//   trajectories,500   steps,30 ...        (every DatasetSettings field but threads, all of control)
//   payload_bytes,<n>
//   payload_fnv1a64,<16 hex digits>
//   data
//   <n bytes: u64 trajectory count; per trajectory u8 kind, u64 rows, rows x 7 features and
//    rows x 2 increments as row-major IEEE doubles; all little-endian>
//   end
//
// A cache is reused only when every header line equals the one the current inputs produce (numbers
// are written with 17 significant digits, so equal text means equal values), and its payload has
// the stated length and checksum and the trailer is intact. Anything else is regenerated and the
// file replaced atomically (written to a temporary file in the same directory, then renamed), so a
// reader never sees a partial file.

#include <filesystem>
#include <string>

#include "learning/DatasetGeneration.h"

namespace arco {

inline constexpr int kDatasetCacheFormatVersion = 1;

// One cache file per string and stop: <cacheDir>/training-<string>+<semitones>.arcodata. Inputs that
// differ in anything else (map, seed, settings) replace it; keep separate directories for data
// sets that should coexist.
std::filesystem::path datasetCachePath(const std::filesystem::path& cacheDir, const BowedStringSetup& string);

// The cached data when the cache matches these inputs, else generateTrainingData(...) written to the
// cache. whatHappened (optional) receives one line: "reused cache X", "no cache at X: generated",
// "cache X is for another map: regenerated", "cache X is for another seed: regenerated",
// "cache X was made with other settings (steps): regenerated", "cache X is corrupt (...):
// regenerated", ...; a cache that cannot be written is reported there too (the data are still
// returned). Creates cacheDir if needed.
TrainingData loadOrGenerate(const std::filesystem::path& cacheDir, const BowedStringSetup& string,
                            const PlayabilityMap& teacherMap, const DatasetSettings& settings,
                            std::string* whatHappened = nullptr,
                            const std::function<void(std::size_t done, std::size_t total)>& progress = {});

// The pieces, for tools and tests. writeDatasetCache throws std::runtime_error when it cannot write.
std::string datasetCacheHeader(const BowedStringSetup& string, const PlayabilityMap& teacherMap,
                               const DatasetSettings& settings);
void writeDatasetCache(const std::filesystem::path& file, const std::string& header, const TrainingData& data);

} // namespace arco
