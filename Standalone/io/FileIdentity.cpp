#include "io/FileIdentity.h"

#include <stdexcept>
#include <system_error>

#include <sys/stat.h>

#include "util/Excerpt.h"

namespace arco::cli {

namespace fs = std::filesystem;

namespace {

fs::path resolved(const fs::path& path)
{
    std::error_code ec;
    const fs::path absolute = fs::absolute(path, ec);
    if (ec)
        return path.lexically_normal();
    const fs::path canonical = fs::weakly_canonical(absolute, ec);
    return ec ? absolute.lexically_normal() : canonical;
}

} // namespace

bool sameFile(const fs::path& a, const fs::path& b)
{
    if (resolved(a) == resolved(b))
        return true;
    struct stat sa {}, sb {};
    return ::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

void DistinctFiles::input(const std::string& option, const fs::path& path)
{
    inputs_.push_back({option, path});
}

void DistinctFiles::output(const std::string& option, const fs::path& path)
{
    for (const Named& in : inputs_)
        if (sameFile(in.path, path))
            throw std::invalid_argument(option + " names " + excerpt(path.string()) + ", which is the " + in.option +
                                        " input: an output may not replace an input");
    for (const Named& out : outputs_)
        if (sameFile(out.path, path))
            throw std::invalid_argument(out.option + " and " + option + " both name " + excerpt(path.string()) +
                                        ": each output needs a file of its own");
    outputs_.push_back({option, path});
}

} // namespace arco::cli
