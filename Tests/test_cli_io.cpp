// Command-line output: files appear complete or not at all, WAV/CSV/JSON carry exactly the numbers
// they were given, and the report table shows every row.

#include "FileText.h"
#include "TempDirectory.h"
#include "io/AtomicFile.h"
#include "io/CsvWriter.h"
#include "io/WavWriter.h"
#include "report/Progress.h"
#include "report/ResultReport.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <fstream>
#include <iterator>
#include <limits>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

using namespace arco;
using namespace arco::cli;
using arco::testing::messageOf;
using arco::testing::readFile;
namespace fs = std::filesystem;

namespace {

constexpr double pi = 3.14159265358979323846;

// A fresh directory per test case, removed afterwards, so tests can assert it holds nothing else.
struct TempDir : arco::testing::TempDirectory {
    TempDir() : TempDirectory("cli-io") {}
};

std::vector<double> sine(std::size_t count, double amplitude)
{
    std::vector<double> samples(count);
    for (std::size_t i = 0; i < count; ++i) samples[i] = amplitude * std::sin(2.0 * pi * 0.01 * static_cast<double>(i));
    return samples;
}

double maxAbsDifference(const std::vector<double>& a, const std::vector<double>& b, double gainOnB)
{
    double worst = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - gainOnB * b[i]));
    return worst;
}

ResultTable sampleTable()
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {
        {"ref.stick_fraction", "fraction of the period in stick", "", 0.8, 0.7931, "within 1 %"},
        {"ref.regime", "regime at the reference point", "", std::string("helmholtz"), std::string("helmholtz"), ""},
        {"ref.residual", "contact residual", "N", std::monostate{}, 1.3e-14, "no paper value"},
        {"ref.f0", "fundamental", "Hz", 196.0, nan, "not measured: the note never settled"},
    };
}

} // namespace

TEST_CASE("writeWav 24-bit round trip keeps normalised samples within one LSB", "[cli][wav]")
{
    TempDir dir;
    const fs::path path = dir.path / "note.wav";
    const std::vector<double> samples = sine(5000, 0.37);

    const WavWriteResult result = writeWav(path, samples, 72000.0);
    CHECK(result.inputPeak == Approx(0.37).epsilon(1e-6));
    CHECK(result.gain == Approx(0.891 / result.inputPeak));
    CHECK(result.fileSampleRate == 72000);
    CHECK(result.clippedSamples == 0);

    double rate = 0.0;
    const std::vector<double> read = readWav(path, rate);
    CHECK(rate == 72000.0);
    REQUIRE(read.size() == samples.size());
    CHECK(maxAbsDifference(read, samples, result.gain) <= std::ldexp(1.0, -23));
    CHECK(*std::max_element(read.begin(), read.end()) == Approx(0.891).margin(std::ldexp(1.0, -23)));
    CHECK(dir.entries() == std::vector<std::string>{"note.wav"});
}

TEST_CASE("writeWav stores the rounded sample rate", "[cli][wav]")
{
    TempDir dir;
    double rate = 0.0;
    CHECK(writeWav(dir.path / "a.wav", sine(100, 1.0), 32072.7).fileSampleRate == 32073);
    readWav(dir.path / "a.wav", rate);
    CHECK(rate == 32073.0);
    CHECK(writeWav(dir.path / "b.wav", sine(100, 1.0), 44099.4).fileSampleRate == 44099);
    readWav(dir.path / "b.wav", rate);
    CHECK(rate == 44099.0);
}

TEST_CASE("writeWav 16-bit round trip is within one 16-bit LSB", "[cli][wav]")
{
    TempDir dir;
    const std::vector<double> samples = sine(3000, 12.5);   // physical units, far above 1
    WavOptions options;
    options.bitDepth = 16;
    const WavWriteResult result = writeWav(dir.path / "n16.wav", samples, 48000.0, options);
    double rate = 0.0;
    const std::vector<double> read = readWav(dir.path / "n16.wav", rate);
    REQUIRE(read.size() == samples.size());
    CHECK(maxAbsDifference(read, samples, result.gain) <= std::ldexp(1.0, -15));
}

TEST_CASE("writeWav without normalisation clips instead of wrapping", "[cli][wav]")
{
    TempDir dir;
    WavOptions options;
    options.normalise = false;
    const std::vector<double> samples = {0.5, 1.5, -1.5, -0.25};
    const WavWriteResult result = writeWav(dir.path / "clip.wav", samples, 48000.0, options);
    CHECK(result.gain == 1.0);
    CHECK(result.clippedSamples == 2);

    double rate = 0.0;
    const std::vector<double> read = readWav(dir.path / "clip.wav", rate);
    REQUIRE(read.size() == 4);
    CHECK(read[0] == Approx(0.5).margin(1e-6));
    CHECK(read[1] == Approx(1.0).margin(1e-6));    // a wrap would give a large negative value
    CHECK(read[2] == Approx(-1.0).margin(1e-6));
    CHECK(read[3] == Approx(-0.25).margin(1e-6));
}

TEST_CASE("writeWav of silence with normalisation writes zeros", "[cli][wav]")
{
    TempDir dir;
    const std::vector<double> silence(256, 0.0);
    const WavWriteResult result = writeWav(dir.path / "silence.wav", silence, 48000.0);
    CHECK(std::isfinite(result.gain));
    CHECK(result.inputPeak == 0.0);
    double rate = 0.0;
    const std::vector<double> read = readWav(dir.path / "silence.wav", rate);
    REQUIRE(read.size() == 256);
    CHECK(std::all_of(read.begin(), read.end(), [](double x) { return x == 0.0; }));
}

TEST_CASE("writeWav caps the normalisation gain, so a near-silent render stays quiet", "[cli][wav]")
{
    TempDir dir;
    const WavOptions options;
    // Loud enough to normalise: the peak lands at options.peak, and nothing is capped.
    const WavWriteResult loud = writeWav(dir.path / "loud.wav", sine(480, 1.0 / options.maxGain), 48000.0);
    CHECK_FALSE(loud.gainCapped);
    CHECK(loud.gain == Approx(options.peak * options.maxGain));
    // A thousand times quieter than that: normalising would need a gain beyond the cap.
    const double amplitude = 1e-3 / options.maxGain;
    const WavWriteResult quiet = writeWav(dir.path / "quiet.wav", sine(480, amplitude), 48000.0);
    CHECK(quiet.gainCapped);
    CHECK(quiet.gain == options.maxGain);
    double rate = 0.0;
    const std::vector<double> read = readWav(dir.path / "quiet.wav", rate);
    const double peak = std::abs(*std::max_element(read.begin(), read.end(), [](double a, double b) { return std::abs(a) < std::abs(b); }));
    CHECK(peak == Approx(quiet.inputPeak * options.maxGain).margin(std::ldexp(1.0, -23)));
    CHECK(peak < options.peak / 100.0);  // not raised to full scale
    WavOptions badCap;
    badCap.maxGain = 0.5;
    CHECK_THROWS_AS(writeWav(dir.path / "never.wav", sine(10, 1.0), 48000.0, badCap), std::invalid_argument);
}

TEST_CASE("writeWav rejects bad input and leaves no file", "[cli][wav]")
{
    TempDir dir;
    const fs::path path = dir.path / "bad.wav";
    std::vector<double> samples = sine(1000, 0.5);

    SECTION("NaN sample")
    {
        samples[700] = std::numeric_limits<double>::quiet_NaN();
        CHECK_THROWS_AS(writeWav(path, samples, 48000.0), std::invalid_argument);
        CHECK_THAT(messageOf([&] { writeWav(path, samples, 48000.0); }), Catch::Contains("bad.wav") && Catch::Contains("700"));
    }
    SECTION("infinite sample")
    {
        samples[3] = -std::numeric_limits<double>::infinity();
        CHECK_THROWS_AS(writeWav(path, samples, 48000.0), std::invalid_argument);
    }
    SECTION("no samples")
    {
        CHECK_THROWS_AS(writeWav(path, std::span<const double>(), 48000.0), std::invalid_argument);
    }
    SECTION("bad sample rate, bit depth or peak")
    {
        CHECK_THROWS_AS(writeWav(path, samples, 0.0), std::invalid_argument);
        CHECK_THROWS_AS(writeWav(path, samples, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
        WavOptions options;
        options.bitDepth = 8;
        CHECK_THROWS_AS(writeWav(path, samples, 48000.0, options), std::invalid_argument);
        options = WavOptions{};
        options.peak = 1.5;
        CHECK_THROWS_AS(writeWav(path, samples, 48000.0, options), std::invalid_argument);
    }
    CHECK(dir.entries().empty());
}

TEST_CASE("a failed writeWav keeps the previous file intact", "[cli][wav]")
{
    TempDir dir;
    const fs::path path = dir.path / "keep.wav";
    writeWav(path, sine(400, 1.0), 48000.0);
    const std::string before = readFile(path);

    std::vector<double> broken = sine(800, 1.0);
    broken.back() = std::numeric_limits<double>::infinity();
    CHECK_THROWS(writeWav(path, broken, 48000.0));
    CHECK(readFile(path) == before);
    CHECK(dir.entries() == std::vector<std::string>{"keep.wav"});
}

TEST_CASE("writeWav into a missing directory names the path and creates nothing", "[cli][wav]")
{
    TempDir dir;
    const fs::path path = dir.path / "missing" / "x.wav";
    const std::string message = messageOf([&] { writeWav(path, sine(10, 1.0), 48000.0); });
    CHECK_THAT(message, Catch::Contains(path.string()) && Catch::Contains("does not exist"));
    CHECK_THROWS_AS(writeWav(path, sine(10, 1.0), 48000.0), std::runtime_error);
    CHECK(dir.entries().empty());
}

TEST_CASE("readWav of a missing file throws naming the path", "[cli][wav]")
{
    TempDir dir;
    double rate = 0.0;
    const fs::path path = dir.path / "nothing.wav";
    CHECK_THROWS_AS(readWav(path, rate), std::runtime_error);
    CHECK_THAT(messageOf([&] { readWav(path, rate); }), Catch::Contains("nothing.wav"));
}

TEST_CASE("AtomicFile writes to a hidden temporary beside the destination", "[cli][atomic]")
{
    TempDir dir;
    AtomicFile file(dir.path / "out.txt");
    CHECK(file.tempPath().parent_path() == dir.path);
    CHECK(file.tempPath().filename().string().rfind(".out.txt.tmp-", 0) == 0);
    AtomicFile other(dir.path / "out.txt");
    CHECK(other.tempPath() != file.tempPath());
}

TEST_CASE("AtomicFile destructor removes an uncommitted temporary", "[cli][atomic]")
{
    TempDir dir;
    fs::path temp;
    {
        AtomicFile file(dir.path / "result.csv");
        temp = file.tempPath();
        std::ofstream(temp) << "half written";
        REQUIRE(fs::exists(temp));
    }
    CHECK_FALSE(fs::exists(temp));
    CHECK(dir.entries().empty());
}

TEST_CASE("AtomicFile commit replaces the destination", "[cli][atomic]")
{
    TempDir dir;
    const fs::path path = dir.path / "data.txt";
    std::ofstream(path) << "old";
    {
        AtomicFile file(path);
        std::ofstream(file.tempPath()) << "new";
        CHECK(readFile(path) == "old");   // untouched until commit
        file.commit();
        CHECK(file.committed());
        CHECK_THROWS_AS(file.commit(), std::logic_error);
    }
    CHECK(readFile(path) == "new");
    CHECK(dir.entries() == std::vector<std::string>{"data.txt"});
}

TEST_CASE("AtomicFile commit without a written temporary throws", "[cli][atomic]")
{
    TempDir dir;
    AtomicFile file(dir.path / "never.txt");
    CHECK_THROWS_AS(file.commit(), std::runtime_error);
    CHECK_FALSE(file.committed());
    CHECK(dir.entries().empty());
}

TEST_CASE("writeTextFileAtomically writes and overwrites", "[cli][atomic]")
{
    TempDir dir;
    const fs::path path = dir.path / "report.json";
    writeTextFileAtomically(path, "first\n");
    CHECK(readFile(path) == "first\n");
    writeTextFileAtomically(path, std::string("second\0binary", 13));
    CHECK(readFile(path) == std::string("second\0binary", 13));
    CHECK(dir.entries() == std::vector<std::string>{"report.json"});
    CHECK_THROWS_AS(writeTextFileAtomically(dir.path / "no" / "such.json", "x"), std::runtime_error);
}

TEST_CASE("checkWritable reports why an output path is unusable", "[cli][atomic]")
{
    TempDir dir;

    SECTION("a writable path passes and leaves nothing behind")
    {
        CHECK_NOTHROW(checkWritable(dir.path / "fine.wav"));
        std::ofstream(dir.path / "exists.wav") << "x";
        CHECK_NOTHROW(checkWritable(dir.path / "exists.wav"));
        CHECK(dir.entries() == std::vector<std::string>{"exists.wav"});
    }
    SECTION("missing directory")
    {
        const fs::path path = dir.path / "x" / "y.wav";
        const std::string message = messageOf([&] { checkWritable(path); });
        CHECK(message == "cannot write '" + path.string() + "': directory '" + (dir.path / "x").string() +
                             "' does not exist");
    }
    SECTION("destination is a directory")
    {
        fs::create_directory(dir.path / "sub");
        CHECK_THAT(messageOf([&] { checkWritable(dir.path / "sub"); }), Catch::Contains("is a directory"));
        CHECK_THROWS_AS(checkWritable(dir.path / "sub/"), std::runtime_error);
    }
    SECTION("parent is a file")
    {
        std::ofstream(dir.path / "plain") << "x";
        CHECK_THROWS_AS(checkWritable(dir.path / "plain" / "y.wav"), std::runtime_error);
    }
    SECTION("empty path")
    {
        CHECK_THROWS_AS(checkWritable(fs::path()), std::runtime_error);
    }
    SECTION("read-only directory")
    {
        // root may write anywhere, so the check is only meaningful for other users.
        if (::geteuid() != 0) {
            fs::create_directory(dir.path / "ro");
            fs::permissions(dir.path / "ro", fs::perms::owner_read | fs::perms::owner_exec);
            CHECK_THAT(messageOf([&] { checkWritable(dir.path / "ro" / "y.wav"); }), Catch::Contains("not writable"));
            CHECK_THROWS_AS(AtomicFile(dir.path / "ro" / "y.wav"), std::runtime_error);
            fs::permissions(dir.path / "ro", fs::perms::owner_all);
        }
    }
}

TEST_CASE("CsvWriter writes header and rows at full precision", "[cli][csv]")
{
    TempDir dir;
    const fs::path path = dir.path / "sweep.csv";
    {
        AtomicFile file(path);
        CsvWriter csv(file, {"force", "velocity", "regime"});
        csv.row({0.1, -2.5, 3.0});
        const std::vector<double> values = {1e-300, 2.0 / 3.0, 0.0};
        csv.row(values);
        csv.textRow({formatCsvNumber(0.5), "1", "helmholtz, raucous \"edge\""});
        CHECK(csv.rowCount() == 3);
        csv.close();
        CHECK_THROWS_AS(csv.row({1.0, 2.0, 3.0}), std::logic_error);
        CHECK_FALSE(fs::exists(path));   // nothing visible before commit
        file.commit();
    }
    CHECK(readFile(path) == "force,velocity,regime\n"
                            "0.10000000000000001,-2.5,3\n"
                            "1e-300,0.66666666666666663,0\n"
                            "0.5,1,\"helmholtz, raucous \"\"edge\"\"\"\n");
    CHECK(dir.entries() == std::vector<std::string>{"sweep.csv"});
}

TEST_CASE("CsvWriter numbers read back to the same double", "[cli][csv]")
{
    for (double value : {0.1, 1.0 / 3.0, 2.0 / 3.0 * 1e-14, 6.02214076e23, -0.0, 5e-324}) {
        // strtod, not stod: stod throws on the subnormal 5e-324 although it parses it exactly.
        CHECK(std::strtod(formatCsvNumber(value).c_str(), nullptr) == value);
    }
}

TEST_CASE("CsvWriter without commit leaves no file", "[cli][csv]")
{
    TempDir dir;
    {
        AtomicFile file(dir.path / "partial.csv");
        CsvWriter csv(file, {"a", "b"});
        csv.row({1.0, 2.0});
        CHECK_THROWS_AS(csv.row({1.0}), std::invalid_argument);   // width mismatch
    }
    CHECK(dir.entries().empty());
    {
        AtomicFile file(dir.path / "x.csv");
        CHECK_THROWS_AS(CsvWriter(file, {}), std::invalid_argument);
    }
    CHECK(dir.entries().empty());
}

TEST_CASE("resultTableToJson maps values to null, numbers and strings", "[cli][report]")
{
    const nlohmann::json json = resultTableToJson(sampleTable());
    REQUIRE(json.is_array());
    REQUIRE(json.size() == 4);

    CHECK(json[0]["id"] == "ref.stick_fraction");
    CHECK(json[0]["quantity"] == "fraction of the period in stick");
    CHECK(json[0]["unit"] == "");
    CHECK(json[0]["paper"].is_number());
    CHECK(json[0]["paper"].get<double>() == 0.8);
    CHECK(json[0]["measured"].get<double>() == 0.7931);
    CHECK(json[0]["note"] == "within 1 %");

    CHECK(json[1]["paper"] == "helmholtz");
    CHECK(json[2]["paper"].is_null());
    CHECK(json[2]["measured"].get<double>() == 1.3e-14);
    CHECK(json[3]["measured"].is_null());   // NaN
    CHECK(resultValueToJson(std::numeric_limits<double>::infinity()).is_null());

    for (const auto& row : json) {
        CHECK(row.size() == 6);
        for (const char* key : {"id", "quantity", "unit", "paper", "measured", "note"}) CHECK(row.contains(key));
    }
}

TEST_CASE("formatResultJson is parseable JSON of the same rows", "[cli][report]")
{
    const std::string text = formatResultJson(sampleTable());
    CHECK(text.find("NaN") == std::string::npos);
    // Printed keys follow the table's columns, so a reader sees paper before measured.
    const std::size_t id = text.find("\"id\""), paper = text.find("\"paper\""), measured = text.find("\"measured\"");
    CHECK(id < paper);
    CHECK(paper < measured);
    const nlohmann::json parsed = nlohmann::json::parse(text);
    CHECK(parsed == resultTableToJson(sampleTable()));
    CHECK(nlohmann::json::parse(formatResultJson({})) == nlohmann::json::array());
}

TEST_CASE("formatResultTable shows every row aligned", "[cli][report]")
{
    const ResultTable table = sampleTable();
    const std::string text = formatResultTable(table);
    for (const ResultRow& row : table) CHECK_THAT(text, Catch::Contains(row.id) && Catch::Contains(row.quantity));
    for (const char* heading : {"id", "quantity", "unit", "paper", "measured", "note"}) CHECK_THAT(text, Catch::Contains(heading));
    CHECK_THAT(text, Catch::Contains("1.3e-14"));
    CHECK_THAT(text, Catch::Contains("0.7931"));
    CHECK_THAT(text, Catch::Contains("helmholtz"));
    CHECK_THAT(text, Catch::Contains("not measured: the note never settled"));

    // Header, rule, one line per row; the quantity column starts at the same offset on every line.
    std::vector<std::string> lines;
    std::istringstream stream(text);
    for (std::string line; std::getline(stream, line);) lines.push_back(line);
    REQUIRE(lines.size() == table.size() + 2);
    const std::size_t quantityColumn = lines[0].find("quantity");
    for (std::size_t i = 0; i < table.size(); ++i) CHECK(lines[i + 2].find(table[i].quantity) == quantityColumn);
}

TEST_CASE("formatResultValue formats numbers, words and absent values", "[cli][report]")
{
    CHECK(formatResultValue(196.0) == "196");
    CHECK(formatResultValue(0.123456789) == "0.123457");
    CHECK(formatResultValue(1.3e-14) == "1.3e-14");
    CHECK(formatResultValue(std::string("raucous")) == "raucous");
    CHECK(formatResultValue(std::monostate{}) == "-");
}

TEST_CASE("formatResultTable continues a multi-line note under the note column", "[cli][report]")
{
    const ResultTable table = {{"a", "q", "m", 1.0, 2.0, "first line\nsecond line"}};
    const std::string text = formatResultTable(table);
    const std::size_t first = text.find("first line");
    const std::size_t second = text.find("second line");
    REQUIRE(first != std::string::npos);
    REQUIRE(second != std::string::npos);
    const std::size_t firstColumn = first - (text.rfind('\n', first) + 1);
    const std::size_t secondColumn = second - (text.rfind('\n', second) + 1);
    CHECK(firstColumn == secondColumn);
}

TEST_CASE("Progress prints nothing when disabled and a short log when enabled", "[cli][progress]")
{
    std::FILE* log = std::tmpfile();   // not a terminal: the log (newline) mode
    REQUIRE(log != nullptr);

    auto contents = [&] {
        std::fflush(log);
        std::rewind(log);
        std::string text;
        for (int c; (c = std::fgetc(log)) != EOF;) text += static_cast<char>(c);
        return text;
    };

    SECTION("disabled")
    {
        Progress progress("quiet", 10, false, log);
        progress.advance(10);
        progress.finish();
        CHECK(progress.done() == 10);
        CHECK(contents().empty());
    }
    SECTION("enabled, advanced from several threads")
    {
        {
            Progress progress("sweep", 400, true, log);
            std::vector<std::thread> workers;
            for (int t = 0; t < 4; ++t) {
                workers.emplace_back([&] {
                    for (int i = 0; i < 100; ++i) progress.advance();
                });
            }
            for (auto& worker : workers) worker.join();
            CHECK(progress.done() == 400);
            progress.finish();
            progress.finish();   // idempotent
        }
        const std::string text = contents();
        CHECK(std::count(text.begin(), text.end(), '\n') <= 11);
        CHECK(text.find('\r') == std::string::npos);
        CHECK_THAT(text, Catch::EndsWith("\n") && Catch::Contains("sweep: 400/400 (100%)"));
    }
    std::fclose(log);
}
