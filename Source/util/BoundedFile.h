#pragma once
// Reading one of Arco's own input files (a map, a controller) whole, with the checks that must come
// before the first byte is read: it is a regular file (a FIFO would block the reader and /dev/zero
// never end) and it is not larger than any such file can be (a 1 GiB "map" is refused by its size,
// not read into memory first).

#include <cstdint>
#include <filesystem>
#include <string>

namespace arco {

// The file's bytes. Throws std::runtime_error "cannot read <what> '<path>': <reason>" when it is
// missing, a directory or not a regular file, larger than maxBytes, or fails to read.
std::string readBoundedFile(const std::filesystem::path& path, std::uintmax_t maxBytes, const std::string& what);

} // namespace arco
