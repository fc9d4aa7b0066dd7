#include "util/BoundedFile.h"

#include <fstream>
#include <stdexcept>
#include <system_error>

namespace arco {

namespace fs = std::filesystem;

std::string readBoundedFile(const fs::path& path, std::uintmax_t maxBytes, const std::string& what)
{
    const auto fail = [&](const std::string& reason) {
        throw std::runtime_error("cannot read " + what + " '" + path.string() + "': " + reason);
    };
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (status.type() == fs::file_type::not_found)
        fail("it does not exist");
    if (status.type() == fs::file_type::none)
        fail(ec.message());
    if (fs::is_directory(status))
        fail("it is a directory, not a regular file");
    if (!fs::is_regular_file(status))
        fail("it is not a regular file");
    const std::string limit = maxBytes % (1u << 20) == 0 ? std::to_string(maxBytes >> 20) + " MiB"
                                                         : std::to_string(maxBytes) + " bytes";
    const auto tooLarge = [&](std::uintmax_t size) {
        fail("it holds " + std::to_string(size) + " bytes, more than the " + limit + " any " + what + " may have");
    };
    // The size is checked before reading (a huge file costs nothing) and again while reading (the
    // file may grow in between).
    const std::uintmax_t size = fs::file_size(path, ec);
    if (ec)
        fail(ec.message());
    if (size > maxBytes)
        tooLarge(size);
    std::ifstream in(path, std::ios::binary);
    if (!in)
        fail("it cannot be opened");
    std::string bytes;
    bytes.reserve(static_cast<std::size_t>(size));
    char buffer[1 << 16];
    while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
        bytes.append(buffer, static_cast<std::size_t>(in.gcount()));
        if (bytes.size() > maxBytes)
            tooLarge(bytes.size());
    }
    if (in.bad())
        fail("reading it failed");
    return bytes;
}

} // namespace arco
