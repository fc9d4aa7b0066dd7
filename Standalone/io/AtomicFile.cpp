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

// Checks the destination (creating nothing), then names its temporary. The pid separates
// processes, the counter separates objects within one process. Standard output's temporary goes to
// the temporary directory: the working directory may not be writable.
fs::path checkedTemporaryPathFor(const fs::path& destination)
{
    checkWritable(destination);
    static std::atomic<unsigned long> counter{0};
    const std::string suffix = std::string(".tmp-") + std::to_string(::getpid()) + "-" + std::to_string(counter.fetch_add(1));
    if (isStandardOutput(destination))
        return fs::temp_directory_path() / (".arco-stdout" + suffix);
    return destination.parent_path() / (std::string(".") + destination.filename().string() + suffix);
}

const char* kindOf(fs::file_type type)
{
    switch (type) {
    case fs::file_type::directory: return "a directory";
    case fs::file_type::symlink: return "a symbolic link (arco does not write through links: name the target)";
    case fs::file_type::block:
    case fs::file_type::character: return "a device node";
    case fs::file_type::fifo: return "a FIFO (named pipe)";
    case fs::file_type::socket: return "a socket";
    default: return "not a regular file";
    }
}

// What already sits at the destination must be a regular file someone may write (AtomicFile.h).
// lstat, not stat: a link is judged as a link. When the path cannot be looked at, the directory
// checks that follow say why.
void checkReplaceable(const fs::path& destination)
{
    std::error_code ec;
    const fs::file_status status = fs::symlink_status(destination, ec);
    if (status.type() == fs::file_type::not_found || status.type() == fs::file_type::none)
        return;
    if (status.type() != fs::file_type::regular)
        failWrite(destination, std::string("it is ") + kindOf(status.type()) + ", and only a regular file is replaced");
    constexpr fs::perms anyWrite = fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write;
    if ((status.permissions() & anyWrite) == fs::perms::none)
        failWrite(destination, "it is read-only; make it writable or remove it to replace it");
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

void copyToStandardOutput(const fs::path& file)
{
    const int in = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
    if (in < 0) failWrite("-", "temporary file '" + file.string() + "' cannot be opened: " + std::strerror(errno));
    char buffer[1 << 16];
    for (;;) {
        const ssize_t got = ::read(in, buffer, sizeof buffer);
        if (got == 0) break;
        if (got < 0 && errno == EINTR) continue;
        if (got < 0) {
            const int readErrno = errno;
            ::close(in);
            failWrite("-", std::string("reading the temporary file failed: ") + std::strerror(readErrno));
        }
        for (ssize_t done = 0; done < got;) {
            const ssize_t put = ::write(STDOUT_FILENO, buffer + done, static_cast<std::size_t>(got - done));
            if (put < 0 && errno == EINTR) continue;
            if (put < 0) {
                const int writeErrno = errno;
                ::close(in);
                failWrite("-", std::string("writing standard output failed: ") + std::strerror(writeErrno));
            }
            done += put;
        }
    }
    ::close(in);
}

} // namespace

bool isStandardOutput(const fs::path& destination) { return destination.native() == "-"; }

void checkWritable(const fs::path& destination)
{
    if (isStandardOutput(destination)) return;
    if (destination.empty()) failWrite(destination, "no file name given");
    if (!destination.has_filename()) failWrite(destination, "the path names a directory, not a file");
    checkReplaceable(destination);

    std::error_code ec;
    const fs::path directory = directoryOf(destination);
    const std::string quotedDirectory = std::string("'") + directory.string() + "'";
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

AtomicFile::AtomicFile(fs::path destination)
    : destination_(std::move(destination)), temp_(checkedTemporaryPathFor(destination_)), registration_(temp_)
{
}

AtomicFile::~AtomicFile()
{
    if (committed_) return;
    std::error_code ignored;
    fs::remove(temp_, ignored);
}

void AtomicFile::prepare()
{
    if (committed_) throw std::logic_error("AtomicFile::prepare after commit of '" + destination_.string() + "'");
    if (isStandardOutput(destination_)) {
        if (!fs::is_regular_file(temp_)) failWrite(destination_, "the temporary file was never written");
        prepared_ = true;
        return;
    }
    flushFileToDisk(temp_, destination_);
    checkReplaceable(destination_);
    std::error_code ec;
    const fs::file_status replaced = fs::status(destination_, ec);
    if (fs::is_regular_file(replaced)) {
        fs::permissions(temp_, replaced.permissions(), fs::perm_options::replace, ec);
        if (ec) failWrite(destination_, "cannot give the new file the old one's mode: " + ec.message());
    }
    prepared_ = true;
}

void AtomicFile::commit()
{
    if (committed_) throw std::logic_error("AtomicFile::commit called twice for '" + destination_.string() + "'");
    if (!prepared_) prepare();
    if (isStandardOutput(destination_)) {
        copyToStandardOutput(temp_);
        std::error_code ignored;
        fs::remove(temp_, ignored);
        committed_ = true;
        registration_.release();
        return;
    }
    std::error_code ec;
    fs::rename(temp_, destination_, ec);
    if (ec) failWrite(destination_, "renaming the temporary file into place failed: " + ec.message());
    committed_ = true;
    registration_.release();
    flushDirectoryToDisk(directoryOf(destination_));
}

void writeTextFile(const AtomicFile& file, std::string_view contents)
{
    std::ofstream out(file.tempPath(), std::ios::binary | std::ios::trunc);
    if (!out) failWrite(file.destination(), "cannot create temporary file '" + file.tempPath().string() + "'");
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.close();
    if (!out) failWrite(file.destination(), "writing failed (disk full?)");
}

void writeTextFileAtomically(const fs::path& destination, std::string_view contents)
{
    AtomicFile file(destination);
    writeTextFile(file, contents);
    file.commit();
}

} // namespace arco::cli
