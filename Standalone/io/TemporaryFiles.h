#pragma once
// Temporary output files that an interrupt must not leave behind. An AtomicFile registers its
// temporary here (and a command the directory it created for its outputs); a SIGINT, SIGTERM, SIGHUP or SIGPIPE then removes every registered temporary before the
// process dies of that signal, as it would have without the handler (same exit status to the shell).

#include <filesystem>

namespace arco::cli {

// Installs the handler for those four signals, except where the signal is ignored (nohup
// ignores SIGHUP, and that choice stands). main() calls it once; calling it again is harmless.
void removeTemporariesOnSignals();

// Keeps a path registered from construction to destruction (or release()). At most
// kMaxRegisteredTemporaries are registered at once; a path beyond that, or one too long for the
// fixed buffer, is simply not registered: the destructor of its AtomicFile still removes it on
// every path but a signal.
class TemporaryRegistration {
public:
    static constexpr int kMaxRegisteredTemporaries = 64;
    // A directory the command created is removed after the files, and only if it is empty.
    enum class Kind { File, Directory };

    explicit TemporaryRegistration(const std::filesystem::path& path, Kind kind = Kind::File) noexcept;
    ~TemporaryRegistration() { release(); }
    TemporaryRegistration(const TemporaryRegistration&) = delete;
    TemporaryRegistration& operator=(const TemporaryRegistration&) = delete;

    void release() noexcept;

private:
    int slot_ = -1;
};

} // namespace arco::cli
