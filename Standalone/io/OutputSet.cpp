#include "io/OutputSet.h"

#include <stdexcept>
#include <system_error>

namespace arco::cli {

namespace fs = std::filesystem;

namespace {

// "m.png", "./m.png" and "/work/m.png" are one file; so are two paths through a linked directory.
// weakly_canonical resolves the part of the path that exists and normalises the rest.
fs::path identityOf(const fs::path& path)
{
    if (isStandardOutput(path))
        return path;
    std::error_code ec;
    const fs::path absolute = fs::absolute(path, ec);
    if (ec)
        return path.lexically_normal();
    const fs::path canonical = fs::weakly_canonical(absolute, ec);
    return ec ? absolute.lexically_normal() : canonical;
}

} // namespace

AtomicFile& OutputSet::add(const std::string& option, const fs::path& path)
{
    const fs::path identity = identityOf(path);
    for (const Output& other : outputs_)
        if (other.identity == identity)
            throw std::invalid_argument(other.option + " and " + option + " both name '" + path.string() +
                                        "': each output needs a file of its own");
    outputs_.push_back({option, identity, std::make_unique<AtomicFile>(path)});
    return *outputs_.back().file;
}

void OutputSet::commitAll()
{
    for (Output& output : outputs_)
        output.file->prepare();
    for (Output& output : outputs_)
        output.file->commit();
}

std::FILE* OutputSet::reportStream() const
{
    for (const Output& output : outputs_)
        if (isStandardOutput(output.file->destination()))
            return stderr;
    return stdout;
}

} // namespace arco::cli
