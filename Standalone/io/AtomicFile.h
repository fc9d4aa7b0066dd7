#pragma once
// Output files are either complete or absent: "nothing half-written, nothing lost".
//
// A command writes into a temporary file beside the destination and renames it over the
// destination only once everything has been written. A crash, an exception or Ctrl-C therefore
// never leaves a truncated WAV/CSV where a good one used to be, and the old file survives
// until the new one is complete. The temporary lives in the destination's directory because
// rename() is only atomic within one file system.
//
// What may be replaced. A rename replaces whatever sits at the path, so the policy is checked first:
//   - nothing there, or a regular file that someone may write: written (a replaced file keeps its
//     permission bits);
//   - a read-only regular file (no write bit for anyone): refused. Running as root must not be what
//     decides whether a file someone protected is replaced;
//   - a directory, device node, FIFO or socket: refused. Renaming over /dev/null would turn the
//     device into a WAV file;
//   - a symbolic link: refused, not followed. The rename would replace the link itself, and
//     following it would write to a path the command line does not name. Name the target instead.
//   - "-": standard output. The data still go to a temporary file first (in the temporary
//     directory) and are copied to stdout on commit, so stdout too gets all or nothing, and formats
//     that need to seek (WAV) can stream.

#include <filesystem>
#include <string_view>

#include "io/TemporaryFiles.h"

namespace arco::cli {

// The destination that means standard output.
bool isStandardOutput(const std::filesystem::path& destination);

// Throws std::runtime_error ("cannot write '<path>': <reason>") unless a file could be created
// at `destination` under the policy above: its directory exists, is a directory and is writable,
// and whatever is already there may be replaced. Creates nothing, so commands call it on every
// output path before a long computation, instead of discovering a typo in the output path after an
// hour of rendering.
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

    // Everything of commit() that can fail for a reason other than the rename itself: the
    // temporary is flushed to disk, the destination is checked again (it may have changed while
    // the command ran) and the temporary takes the mode of the file it will replace. The caller
    // must have closed its own handle first. Throws std::runtime_error naming the destination.
    void prepare();
    // prepare() unless done, then renames the temporary over the destination (or copies it to
    // stdout for "-"). Throws std::runtime_error naming the destination if that fails (the
    // temporary is then still removed by the destructor), std::logic_error if called twice.
    void commit();

private:
    std::filesystem::path destination_;
    std::filesystem::path temp_;
    TemporaryRegistration registration_;
    bool prepared_ = false;
    bool committed_ = false;
};

// Writes `contents` into the file's temporary (binary, no newline translation); does not commit.
void writeTextFile(const AtomicFile& file, std::string_view contents);
// Replaces `destination` with `contents` atomically.
void writeTextFileAtomically(const std::filesystem::path& destination, std::string_view contents);

} // namespace arco::cli
