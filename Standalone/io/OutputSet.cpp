#include "io/OutputSet.h"

#include <stdexcept>


namespace arco::cli {

namespace fs = std::filesystem;

AtomicFile& OutputSet::add(const std::string& option, const fs::path& path)
{
    if (!isStandardOutput(path))
        distinct_.output(option, path);
    else
        for (const Output& other : outputs_)
            if (isStandardOutput(other.file->destination()))
                throw std::invalid_argument(other.option + " and " + option +
                                            " both name '-' (standard output): each output needs a file of its own");
    outputs_.push_back({option, std::make_unique<AtomicFile>(path)});
    return *outputs_.back().file;
}

void OutputSet::addInput(const std::string& option, const fs::path& path)
{
    distinct_.input(option, path);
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
