#pragma once
// Output files are either complete or absent: "nothing half-written, nothing lost".
//
// A command writes into a temporary file beside the destination and renames it over the
// destination only once everything has been written. A crash, an exception or Ctrl-C therefore
// never leaves a truncated WAV/CSV where a good one used to be, and the old file survives
// until the new one is complete. The temporary lives in the destination's directory because
// rename() is only atomic within one file system.

#include <filesystem>
#include <string_view>

namespace arco::cli {

// Throws std::runtime_error ("cannot write '<path>': <reason>") unless a file could be created
// at `destination`: its directory exists, is a directory and is writable, and the destination
// itself is not a directory. Creates nothing, so commands call it on every output path before a
// long computation, instead of discovering a typo in the output path after an hour of rendering.
void checkWritable(const std::filesystem::path& destination);

class AtomicFile {
public:
    // Runs checkWritable(destination); creates nothing yet.
    explicit AtomicFile(std::filesystem::path destination);
    // Removes the temporary file unless commit() succeeded; never throws.
    ~AtomicFile();

    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;
    AtomicFile(AtomicFile&&) = delete;
    AtomicFile& operator=(AtomicFile&&) = delete;

    const std::filesystem::path& destination() const noexcept { return destination_; }
    // Where the caller writes: ".<name>.tmp-<pid>-<counter>" in the destination's directory.
    // Hidden and unique per process and object, so concurrent writers never share it.
    const std::filesystem::path& tempPath() const noexcept { return temp_; }
    bool committed() const noexcept { return committed_; }

    // Flushes the temporary file to disk and renames it over the destination. The caller must
    // have closed its own handle first. Throws std::runtime_error naming the destination if the
    // temporary was never written or the rename fails (the temporary is then still removed by
    // the destructor), std::logic_error if called twice.
    void commit();

private:
    std::filesystem::path destination_;
    std::filesystem::path temp_;
    bool committed_ = false;
};

// Replaces `destination` with `contents` atomically (binary, no newline translation).
void writeTextFileAtomically(const std::filesystem::path& destination, std::string_view contents);

} // namespace arco::cli
