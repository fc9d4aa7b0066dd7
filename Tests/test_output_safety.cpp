// Outputs never clobber what they must not: device nodes, FIFOs, links, directories and read-only
// files are refused and left exactly as they were; a replaced file keeps its mode; the outputs of
// one command are written all or nothing, never two on one file; "-" is standard output; and a
// signal takes the temporaries with it.

#include "FileText.h"
#include "TempDirectory.h"
#include "io/AtomicFile.h"
#include "io/OutputSet.h"
#include "io/TemporaryFiles.h"

#include <catch2/catch.hpp>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace arco::cli;
using arco::testing::messageOf;
using arco::testing::readFile;
namespace fs = std::filesystem;

namespace {

struct TempDir : arco::testing::TempDirectory {
    TempDir() : TempDirectory("output-safety") {}
};

// Every way of writing a file that the commands use must refuse `path`, and say why.
void checkRefused(const fs::path& path, const std::string& why)
{
    CHECK_THAT(messageOf([&] { checkWritable(path); }), Catch::Contains(path.string()) && Catch::Contains(why));
    CHECK_THROWS_WITH(AtomicFile(path), Catch::Contains(why));
    CHECK_THROWS_WITH(writeTextFileAtomically(path, "clobbered"), Catch::Contains(why));
    OutputSet outputs;
    CHECK_THROWS_WITH(outputs.add("--out", path), Catch::Contains(why));
}

mode_t modeOf(const fs::path& path)
{
    struct stat s {};
    REQUIRE(::lstat(path.c_str(), &s) == 0);
    return s.st_mode;
}

} // namespace

TEST_CASE("a FIFO is refused and stays a FIFO", "[cli][output-safety]")
{
    TempDir dir;
    const fs::path fifo = dir.path / "pipe.wav";
    REQUIRE(::mkfifo(fifo.c_str(), 0644) == 0);
    checkRefused(fifo, "FIFO");
    CHECK(S_ISFIFO(modeOf(fifo)));
    CHECK(dir.entries() == std::vector<std::string>{"pipe.wav"});
}

TEST_CASE("a device node is refused and stays a device", "[cli][output-safety]")
{
    TempDir dir;
    const fs::path node = dir.path / "null";
    // The same node as /dev/null (character device 1,3), made here so that a failure cannot harm
    // the real one. Making a node needs privilege (root, and no container forbidding it).
    if (::mknod(node.c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0) {
        WARN("skipped: mknod failed (" << std::strerror(errno) << "); the device-node check needs root");
        return;
    }
    checkRefused(node, "device node");
    CHECK(S_ISCHR(modeOf(node)));
    CHECK(dir.entries() == std::vector<std::string>{"null"});
}

TEST_CASE("a symbolic link is refused, not followed, and neither it nor its target changes", "[cli][output-safety]")
{
    TempDir dir;
    const fs::path target = dir.path / "target.csv";
    const fs::path link = dir.path / "link.csv";
    std::ofstream(target) << "keep";
    fs::create_symlink(target, link);
    checkRefused(link, "symbolic link");
    CHECK(fs::is_symlink(link));
    CHECK(readFile(target) == "keep");

    const fs::path dangling = dir.path / "dangling.csv";
    fs::create_symlink(dir.path / "nowhere.csv", dangling);
    checkRefused(dangling, "symbolic link");
    CHECK_FALSE(fs::exists(dir.path / "nowhere.csv"));
}

TEST_CASE("a directory is refused", "[cli][output-safety]")
{
    TempDir dir;
    fs::create_directory(dir.path / "out.wav");
    checkRefused(dir.path / "out.wav", "directory");
    CHECK(fs::is_directory(dir.path / "out.wav"));
}

TEST_CASE("a read-only file is refused and keeps its content and mode", "[cli][output-safety]")
{
    TempDir dir;
    const fs::path path = dir.path / "protected.json";
    std::ofstream(path) << "keep";
    fs::permissions(path, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
    checkRefused(path, "read-only");
    CHECK(readFile(path) == "keep");
    CHECK((modeOf(path) & 07777) == 0444);
}

TEST_CASE("a replaced file keeps its mode", "[cli][output-safety]")
{
    TempDir dir;
    for (const mode_t mode : {mode_t{0600}, mode_t{0640}, mode_t{0664}}) {
        const fs::path path = dir.path / ("mode-" + std::to_string(mode) + ".csv");
        std::ofstream(path) << "old";
        REQUIRE(::chmod(path.c_str(), mode) == 0);
        writeTextFileAtomically(path, "new");
        CHECK(readFile(path) == "new");
        CHECK((modeOf(path) & 07777) == mode);
    }
}

TEST_CASE("'-' writes to standard output, all at once on commit", "[cli][output-safety]")
{
    TempDir dir;
    const fs::path captured = dir.path / "stdout.txt";
    std::fflush(stdout);
    const int saved = ::dup(STDOUT_FILENO);
    const int into = ::open(captured.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    REQUIRE(saved >= 0);
    REQUIRE(into >= 0);
    REQUIRE(::dup2(into, STDOUT_FILENO) == STDOUT_FILENO);
    ::close(into);
    fs::path temp;
    std::string beforeCommit;
    {
        AtomicFile file("-");
        temp = file.tempPath();
        writeTextFile(file, "streamed,data\n1,2\n");
        beforeCommit = readFile(captured);
        file.commit();
    }
    ::dup2(saved, STDOUT_FILENO);
    ::close(saved);
    CHECK(beforeCommit.empty());
    CHECK(readFile(captured) == "streamed,data\n1,2\n");
    CHECK_FALSE(fs::exists(temp));

    OutputSet outputs;
    CHECK(outputs.reportStream() == stdout);
    outputs.add("--csv", "-");
    CHECK(outputs.reportStream() == stderr);  // the report must not mix with the data
}

TEST_CASE("two outputs on one file are refused before anything is written", "[cli][output-safety]")
{
    TempDir dir;
    OutputSet outputs;
    outputs.add("--out", dir.path / "m.png");
    CHECK_THROWS_WITH(outputs.add("--png", dir.path / "." / "m.png"),
                      Catch::Contains("--out") && Catch::Contains("--png") && Catch::Contains("m.png"));
    fs::create_directory(dir.path / "real");
    fs::create_directory_symlink(dir.path / "real", dir.path / "alias");
    outputs.add("--csv", dir.path / "real" / "t.csv");
    CHECK_THROWS_WITH(outputs.add("--json", dir.path / "alias" / "t.csv"), Catch::Contains("--csv"));
    outputs.add("--a", "-");
    CHECK_THROWS_WITH(outputs.add("--b", "-"), Catch::Contains("--a"));
    CHECK(dir.entries() == std::vector<std::string>{"alias", "real"});
}

TEST_CASE("several outputs are committed all or nothing", "[cli][output-safety]")
{
    TempDir dir;
    const fs::path wav = dir.path / "k.wav";
    const fs::path csv = dir.path / "k.csv";
    std::ofstream(wav) << "keep";

    SECTION("a failure while writing the second leaves the first as it was")
    {
        {
            OutputSet outputs;
            writeTextFile(outputs.add("--out", wav), "new wav");
            AtomicFile& second = outputs.add("--csv", csv);
            (void)second;
            // The command fails here, before commitAll (e.g. the CSV could not be created).
        }
        CHECK(readFile(wav) == "keep");
        CHECK(dir.entries() == std::vector<std::string>{"k.wav"});
    }
    SECTION("a second output that cannot be prepared stops the first from being renamed")
    {
        OutputSet outputs;
        writeTextFile(outputs.add("--out", wav), "new wav");
        outputs.add("--csv", csv);  // never written: preparing it fails
        CHECK_THROWS_WITH(outputs.commitAll(), Catch::Contains("k.csv"));
        CHECK(readFile(wav) == "keep");
    }
    SECTION("when both are written, both are committed")
    {
        OutputSet outputs;
        writeTextFile(outputs.add("--out", wav), "new wav");
        writeTextFile(outputs.add("--csv", csv), "new csv");
        outputs.commitAll();
        CHECK(readFile(wav) == "new wav");
        CHECK(readFile(csv) == "new csv");
        CHECK(dir.entries() == std::vector<std::string>{"k.csv", "k.wav"});
    }
}

TEST_CASE("SIGTERM and SIGINT remove the registered temporaries, then kill as the signal would", "[cli][output-safety]")
{
    for (const int signal : {SIGTERM, SIGINT}) {
        TempDir dir;
        const pid_t child = ::fork();
        REQUIRE(child >= 0);
        if (child == 0) {
            // The child: half way through writing an output when the signal arrives.
            removeTemporariesOnSignals();
            AtomicFile file(dir.path / "big.csv");
            std::ofstream(file.tempPath()) << "half written";
            ::kill(::getpid(), signal);
            ::_exit(0);  // not reached: the handler re-raises the signal
        }
        int status = 0;
        REQUIRE(::waitpid(child, &status, 0) == child);
        CHECK(WIFSIGNALED(status));
        CHECK(WTERMSIG(status) == signal);
        CHECK(dir.entries().empty());
    }
}
