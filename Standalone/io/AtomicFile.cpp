#include "io/AtomicFile.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>

#include <fcntl.h>
#include <unistd.h>

namespace arco::cli {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void failWrite(const fs::path& destination, const std::string& reason)
{
    throw std::runtime_error("cannot write '" + destination.string() + "': " + reason);
}

// The directory a relative bare file name lands in is the working directory.
fs::path directoryOf(const fs::path& destination)
{
    const fs::path parent = destination.parent_path();
    return parent.empty() ? fs::path(".") : parent;
}

// Without fsync a rename can reach the disk before the data does, and a power cut then leaves
// an empty file under the destination's name: exactly the loss the rename was meant to prevent.
void flushFileToDisk(const fs::path& file, const fs::path& destination)
{
    const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        failWrite(destination, "temporary file '" + file.string() + "' cannot be opened: " +
                                   std::strerror(errno));
    }
    const bool synced = ::fsync(fd) == 0;
    const int syncErrno = errno;
    ::close(fd);
    if (!synced) failWrite(destination, std::string("flushing to disk failed: ") + std::strerror(syncErrno));
}

// Makes the rename itself durable. Best effort: some file systems refuse fsync on directories,
// and by now the destination is complete either way.
void flushDirectoryToDisk(const fs::path& directory) noexcept
{
    const int fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    (void)::fsync(fd);
    ::close(fd);
}

} // namespace

void checkWritable(const fs::path& destination)
{
    if (destination.empty()) failWrite(destination, "no file name given");
    if (!destination.has_filename()) failWrite(destination, "the path names a directory, not a file");

    std::error_code ec;
    if (fs::is_directory(fs::status(destination, ec))) failWrite(destination, "it is a directory");

    const fs::path directory = directoryOf(destination);
    const std::string quotedDirectory = "'" + directory.string() + "'";
    const fs::file_status directoryStatus = fs::status(directory, ec);
    // status() reports "none" (not "not found") when it cannot look, e.g. a parent lacks search
    // permission; saying "does not exist" then would send the user looking for the wrong problem.
    if (directoryStatus.type() == fs::file_type::none) {
        failWrite(destination, "cannot access directory " + quotedDirectory + ": " + ec.message());
    }
    if (!fs::exists(directoryStatus)) failWrite(destination, "directory " + quotedDirectory + " does not exist");
    if (!fs::is_directory(directoryStatus)) failWrite(destination, quotedDirectory + " is not a directory");
    // Creating a file needs write and search permission on the directory. access() also reports
    // a read-only file system (EROFS).
    if (::access(directory.c_str(), W_OK | X_OK) != 0) {
        failWrite(destination, "directory " + quotedDirectory + " is not writable (" + std::strerror(errno) + ")");
    }
}

AtomicFile::AtomicFile(fs::path destination) : destination_(std::move(destination))
{
    checkWritable(destination_);
    // The pid separates processes, the counter separates objects within one process.
    static std::atomic<unsigned long> counter{0};
    const std::string tempName = "." + destination_.filename().string() + ".tmp-" +
                                 std::to_string(::getpid()) + "-" + std::to_string(counter.fetch_add(1));
    temp_ = destination_.parent_path() / tempName;
}

AtomicFile::~AtomicFile()
{
    if (committed_) return;
    std::error_code ignored;
    fs::remove(temp_, ignored);
}

void AtomicFile::commit()
{
    if (committed_) throw std::logic_error("AtomicFile::commit called twice for '" + destination_.string() + "'");
    flushFileToDisk(temp_, destination_);
    std::error_code ec;
    fs::rename(temp_, destination_, ec);
    if (ec) failWrite(destination_, "renaming the temporary file into place failed: " + ec.message());
    committed_ = true;
    flushDirectoryToDisk(directoryOf(destination_));
}

void writeTextFileAtomically(const fs::path& destination, std::string_view contents)
{
    AtomicFile file(destination);
    {
        std::ofstream out(file.tempPath(), std::ios::binary | std::ios::trunc);
        if (!out) failWrite(destination, "cannot create temporary file '" + file.tempPath().string() + "'");
        out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
        out.close();
        if (!out) failWrite(destination, "writing failed (disk full?)");
    }
    file.commit();
}

} // namespace arco::cli
