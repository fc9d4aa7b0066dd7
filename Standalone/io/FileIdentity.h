#pragma once
// Whether two paths name one file. Strings do not say it: "in.mid", "./sub/../in.mid" and
// "/work/in.mid" are one file, and so are two hard links or two paths through a linked directory.
// So the paths are compared resolved (absolute, links followed, "." and ".." removed), and files
// that exist by their identity (device and inode).
//
// A command checks its outputs against its inputs with this before any work: an output that names
// an input would replace it (arco render --midi x.mid -o x.mid would leave x.mid a WAV).

#include <filesystem>
#include <string>
#include <vector>

namespace arco::cli {

bool sameFile(const std::filesystem::path& a, const std::filesystem::path& b);

// The files a command reads and writes, by the option that names each. Throws
// std::invalid_argument when an output names an input or another output, before anything is
// created: "-o and --midi both name 'x.mid': an output may not replace an input".
class DistinctFiles {
public:
    void input(const std::string& option, const std::filesystem::path& path);
    void output(const std::string& option, const std::filesystem::path& path);

private:
    struct Named {
        std::string option;
        std::filesystem::path path;
    };
    std::vector<Named> inputs_, outputs_;
};

} // namespace arco::cli
