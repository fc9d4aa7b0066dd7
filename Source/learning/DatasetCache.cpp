#include "util/RoundTripNumber.h"
#include "learning/DatasetCache.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

namespace arco {

namespace {

constexpr const char* kMagic = "arco training data";

std::string number(double x) { return roundTripNumber(x); }

std::string hex64(std::uint64_t x)
{
    char buffer[17];
    std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(x));
    return buffer;
}

class HeaderWriter {
public:
    void line(const std::string& key, const std::string& value) { text_ += key + "," + value + "\n"; }
    void line(const std::string& key, double value) { line(key, number(value)); }
    void line(const std::string& key, long long value) { line(key, std::to_string(value)); }
    void line(const std::string& key, int value) { line(key, std::to_string(value)); }
    const std::string& text() const { return text_; }

private:
    std::string text_;
};

void writeString(HeaderWriter& h, const BowedStringSetup& s)
{
    const OpenString& o = s.geometry.string;
    h.line("string.name", std::string(1, o.name));
    h.line("string.f0", o.f0);
    h.line("string.impedance", o.impedance);
    h.line("string.length", o.length);
    h.line("string.q1", o.q1);
    h.line("string.q2", o.q2);
    h.line("string.force_floor", o.forceFloor);
    h.line("string.semitones", s.geometry.semitones);
    h.line("string.beta", s.geometry.beta);
    h.line("string.grid_points", s.geometry.gridPoints);
    h.line("string.courant", s.geometry.courant);
    h.line("string.friction.a1", s.friction.a1);
    h.line("string.friction.v1", s.friction.v1);
    h.line("string.friction.a2", s.friction.a2);
    h.line("string.friction.v2", s.friction.v2);
    h.line("string.friction.mu_c", s.friction.muC);
    h.line("string.friction.v_eps", s.friction.vEps);
    h.line("string.friction_scale", s.frictionScale);
    h.line("string.contact", static_cast<int>(s.contact));
    h.line("string.solver.max_iterations", s.solver.maxIterations);
    h.line("string.solver.step_tolerance", s.solver.stepTolerance);
    h.line("string.solver.newton_step_tolerance", s.solver.newtonStepTolerance);
    h.line("string.solver.phase_rule", static_cast<int>(s.solver.phaseRule));
    h.line("string.solver.stick_threshold", s.solver.stickThreshold);
    // Written only for the fast solve, so that every cache made with the exact one (all of them
    // before the fast solve existed) keeps its key; a fast-solve dataset can no longer pass for one.
    if (s.solver.method != ContactSolveMethod::Exact) {
        h.line("string.solver.method", static_cast<int>(s.solver.method));
        h.line("string.solver.fast_step_tolerance", s.solver.fastStepTolerance);
        h.line("string.solver.fast_newton_step_tolerance", s.solver.fastNewtonStepTolerance);
    }
}

void writeSettings(HeaderWriter& h, const DatasetSettings& s)
{
    h.line("trajectories", s.trajectories);
    h.line("steps", s.steps);
    h.line("tracking_share", s.trackingShare);
    h.line("boundary_share", s.boundaryShare);
    h.line("exploration_noise", s.explorationNoise);
    const ControlSettings& c = s.control;
    h.line("control.step_seconds", c.stepSeconds);
    h.line("control.analysis_fraction", c.analysisFraction);
    h.line("control.max_frog_force_step", c.maxFrogForceStep);
    h.line("control.max_bow_speed_step", c.maxBowSpeedStep);
    h.line("control.box.frog_force_min", c.box.frogForceMin);
    h.line("control.box.frog_force_max", c.box.frogForceMax);
    h.line("control.box.bow_speed_min", c.box.bowSpeedMin);
    h.line("control.box.bow_speed_max", c.box.bowSpeedMax);
    h.line("control.alpha_tip", c.alphaTip);
    h.line("control.bow_length", c.bowLength);
    h.line("control.stroke_end", c.strokeEnd);
    h.line("control.max_steps", c.maxSteps);
    h.line("control.stick_tolerance", c.stickTolerance);
    h.line("control.target_f0", c.targetF0);
    h.line("control.target_amplitude", c.targetAmplitude);
    h.line("control.amplitude_reference_speed", c.amplitudeReferenceSpeed);
    h.line("control.frequency_error_clip", c.frequencyErrorClip);
    h.line("control.amplitude_error_clip", c.amplitudeErrorClip);
}

// Explicit little-endian encoding: the file means the same on every machine.
void putU64(std::string& out, std::uint64_t x)
{
    for (int b = 0; b < 8; ++b)
        out.push_back(static_cast<char>((x >> (8 * b)) & 0xff));
}

void putDouble(std::string& out, double x)
{
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    putU64(out, bits);
}

std::string encodePayload(const TrainingData& data)
{
    std::string out;
    out.reserve(8 + data.trajectories.size() * 9 + data.sampleCount() * 9 * 8);
    putU64(out, data.trajectories.size());
    for (const Trajectory& t : data.trajectories) {
        if (t.features.cols() != 7 || t.increments.cols() != 2 || t.increments.rows() != t.features.rows())
            throw std::invalid_argument("dataset cache: trajectory with malformed matrices");
        out.push_back(static_cast<char>(t.kind));
        putU64(out, static_cast<std::uint64_t>(t.features.rows()));
        for (Eigen::Index r = 0; r < t.features.rows(); ++r)
            for (Eigen::Index c = 0; c < 7; ++c)
                putDouble(out, t.features(r, c));
        for (Eigen::Index r = 0; r < t.increments.rows(); ++r)
            for (Eigen::Index c = 0; c < 2; ++c)
                putDouble(out, t.increments(r, c));
    }
    return out;
}

struct Corrupt : std::runtime_error {
    using std::runtime_error::runtime_error;
};

class PayloadReader {
public:
    explicit PayloadReader(std::string_view bytes) : bytes_(bytes) {}
    std::uint64_t u64()
    {
        need(8);
        std::uint64_t x = 0;
        for (int b = 0; b < 8; ++b)
            x |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes_[pos_ + b])) << (8 * b);
        pos_ += 8;
        return x;
    }
    std::uint8_t u8()
    {
        need(1);
        return static_cast<std::uint8_t>(bytes_[pos_++]);
    }
    double real()
    {
        const std::uint64_t bits = u64();
        double x;
        std::memcpy(&x, &bits, sizeof x);
        return x;
    }
    bool atEnd() const { return pos_ == bytes_.size(); }

private:
    void need(std::size_t n) const
    {
        if (bytes_.size() - pos_ < n)
            throw Corrupt("payload ends early");
    }
    std::string_view bytes_;
    std::size_t pos_ = 0;
};

std::vector<Trajectory> decodePayload(std::string_view bytes, const DatasetSettings& settings)
{
    PayloadReader in(bytes);
    const std::uint64_t count = in.u64();
    if (count != static_cast<std::uint64_t>(settings.trajectories))
        throw Corrupt("payload holds " + std::to_string(count) + " trajectories, header says " +
                      std::to_string(settings.trajectories));
    std::vector<Trajectory> out(count);
    for (Trajectory& t : out) {
        const std::uint8_t kind = in.u8();
        if (kind > static_cast<std::uint8_t>(TrajectoryKind::Recovery))
            throw Corrupt("unknown trajectory kind " + std::to_string(kind));
        t.kind = static_cast<TrajectoryKind>(kind);
        const std::uint64_t rows = in.u64();
        if (rows != static_cast<std::uint64_t>(settings.steps))
            throw Corrupt("trajectory of " + std::to_string(rows) + " rows, header says " + std::to_string(settings.steps));
        const auto n = static_cast<Eigen::Index>(rows);
        t.features.resize(n, 7);
        t.increments.resize(n, 2);
        for (Eigen::Index r = 0; r < n; ++r)
            for (Eigen::Index c = 0; c < 7; ++c)
                t.features(r, c) = in.real();
        for (Eigen::Index r = 0; r < n; ++r)
            for (Eigen::Index c = 0; c < 2; ++c)
                t.increments(r, c) = in.real();
    }
    if (!in.atEnd())
        throw Corrupt("payload has trailing bytes");
    return out;
}

// Why the header on disk differs from the expected one, phrased for whatHappened.
std::string mismatchReason(const std::string& key)
{
    if (key == "format_version")
        return "has another format version";
    if (key == "generator_version")
        return "is from another generator version";
    if (key.rfind("string.", 0) == 0)
        return "is for another string setup (" + key + ")";
    if (key == "seed")
        return "is for another seed";
    if (key == "map")
        return "is for another map";
    return "was made with other settings (" + key + ")";
}

std::vector<std::string_view> splitLines(std::string_view text)
{
    std::vector<std::string_view> lines;
    std::size_t start = 0;
    while (start < text.size()) {
        const std::size_t end = text.find('\n', start);
        lines.push_back(text.substr(start, end - start));
        start = end + 1;
    }
    return lines;
}

std::string_view keyOf(std::string_view line) { return line.substr(0, line.find(',')); }

enum class CacheVerdict { Reused, Mismatch, Corrupt };

// Reads the cache if it is for exactly these inputs; the verdict and, when not reused, why.
CacheVerdict readCache(const std::string& bytes, const std::string& expectedHeader, const DatasetSettings& settings,
                       std::vector<Trajectory>& out, std::string& why)
{
    try {
        const std::string dataMarker = "\ndata\n";
        const std::size_t marker = bytes.find(dataMarker);
        if (marker == std::string::npos)
            throw Corrupt("no end of header (truncated?)");
        const std::string_view header(bytes.data(), marker + 1);
        const std::vector<std::string_view> found = splitLines(header);
        const std::vector<std::string_view> expected = splitLines(expectedHeader);
        if (found.empty() || found.front() != kMagic)
            throw Corrupt("not an arco training-data file");
        for (std::size_t k = 0; k < expected.size(); ++k) {
            if (k >= found.size() || keyOf(found[k]) == "payload_bytes")
                throw Corrupt("header ends early");
            if (found[k] != expected[k]) {
                // A line only one header has (the fast solve's) is named as the difference.
                const bool extraFound = keyOf(found[k]) != keyOf(expected[k]) && keyOf(found[k]).rfind("string.", 0) == 0;
                why = mismatchReason(std::string(keyOf(extraFound ? found[k] : expected[k])));
                return CacheVerdict::Mismatch;
            }
        }
        if (found.size() != expected.size() + 2 || keyOf(found[expected.size()]) != "payload_bytes" ||
            keyOf(found[expected.size() + 1]) != "payload_fnv1a64")
            throw Corrupt("malformed payload description");
        const std::string_view lengthText = found[expected.size()].substr(std::strlen("payload_bytes,"));
        const std::string_view hashText = found[expected.size() + 1].substr(std::strlen("payload_fnv1a64,"));
        std::size_t length = 0;
        try {
            std::size_t used = 0;
            length = std::stoull(std::string(lengthText), &used);
            if (used != lengthText.size())
                throw Corrupt("bad payload length");
        } catch (const std::logic_error&) {
            throw Corrupt("bad payload length");
        }
        const std::size_t payloadStart = marker + dataMarker.size();
        const std::string trailer = "end\n";
        if (bytes.size() != payloadStart + length + trailer.size())
            throw Corrupt("file is " + std::to_string(bytes.size()) + " bytes, header implies " +
                          std::to_string(payloadStart + length + trailer.size()) + " (truncated?)");
        if (bytes.compare(payloadStart + length, trailer.size(), trailer) != 0)
            throw Corrupt("trailer missing");
        const std::string_view payload(bytes.data() + payloadStart, length);
        if (hex64(fnv1a64(payload)) != hashText)
            throw Corrupt("payload checksum mismatch");
        out = decodePayload(payload, settings);
        return CacheVerdict::Reused;
    } catch (const Corrupt& e) {
        why = e.what();
        return CacheVerdict::Corrupt;
    }
}

std::string uniqueSuffix()
{
    static std::atomic<unsigned> counter{0};
    const auto ticks = static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
    const auto thread = static_cast<std::uint64_t>(std::hash<std::thread::id>{}(std::this_thread::get_id()));
    return hex64(ticks ^ (thread * 0x9e3779b97f4a7c15ull) ^ (static_cast<std::uint64_t>(++counter) << 48));
}

} // namespace

std::filesystem::path datasetCachePath(const std::filesystem::path& cacheDir, const BowedStringSetup& string)
{
    return cacheDir / ("training-" + std::string(1, string.geometry.string.name) + "+" +
                       std::to_string(string.geometry.semitones) + ".arcodata");
}

std::string datasetCacheHeader(const BowedStringSetup& string, const PlayabilityMap& teacherMap,
                               const DatasetSettings& settings)
{
    HeaderWriter h;
    h.line("format_version", kDatasetCacheFormatVersion);
    h.line("generator_version", kDatasetGeneratorVersion);
    writeString(h, string);
    h.line("seed", std::to_string(settings.seed));
    h.line("map", mapIdentity(teacherMap));
    writeSettings(h, settings);
    return std::string(kMagic) + "\n" + h.text();
}

void writeDatasetCache(const std::filesystem::path& file, const std::string& header, const TrainingData& data)
{
    const std::string payload = encodePayload(data);
    const std::filesystem::path temp = file.string() + ".tmp-" + uniqueSuffix();
    {
        std::ofstream out(temp, std::ios::binary | std::ios::trunc);
        if (!out)
            throw std::runtime_error("cannot write " + temp.string());
        out << header << "payload_bytes," << payload.size() << "\n"
            << "payload_fnv1a64," << hex64(fnv1a64(payload)) << "\n"
            << "data\n";
        out.write(payload.data(), static_cast<std::streamsize>(payload.size()));
        out << "end\n";
        out.flush();
        if (!out) {
            out.close();
            std::error_code ignored;
            std::filesystem::remove(temp, ignored);
            throw std::runtime_error("cannot write " + temp.string());
        }
    }
    std::error_code ec;
    std::filesystem::rename(temp, file, ec);
    if (ec) {
        std::error_code ignored;
        std::filesystem::remove(temp, ignored);
        throw std::runtime_error("cannot replace " + file.string() + ": " + ec.message());
    }
}

TrainingData loadOrGenerate(const std::filesystem::path& cacheDir, const BowedStringSetup& string,
                            const PlayabilityMap& teacherMap, const DatasetSettings& settings, std::string* whatHappened,
                            const std::function<void(std::size_t done, std::size_t total)>& progress)
{
    const std::filesystem::path file = datasetCachePath(cacheDir, string);
    const std::string header = datasetCacheHeader(string, teacherMap, settings);
    std::string report;

    std::ifstream in(file, std::ios::binary);
    if (in) {
        const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        in.close();
        std::vector<Trajectory> trajectories;
        std::string why;
        switch (readCache(bytes, header, settings, trajectories, why)) {
        case CacheVerdict::Reused: {
            TrainingData data;
            data.string = string.geometry.string.name;
            data.seed = settings.seed;
            data.mapIdentity = mapIdentity(teacherMap);
            data.trajectories = std::move(trajectories);
            if (whatHappened)
                *whatHappened = "reused cache " + file.string();
            return data;
        }
        case CacheVerdict::Mismatch: report = "cache " + file.string() + " " + why + ": regenerated"; break;
        case CacheVerdict::Corrupt: report = "cache " + file.string() + " is corrupt (" + why + "): regenerated"; break;
        }
    } else {
        report = "no cache at " + file.string() + ": generated";
    }

    TrainingData data = generateTrainingData(string, teacherMap, settings, progress);
    try {
        std::filesystem::create_directories(cacheDir);
        writeDatasetCache(file, header, data);
    } catch (const std::exception& e) {
        report += "; could not write the cache: " + std::string(e.what());
    }
    if (whatHappened)
        *whatHappened = report;
    return data;
}

} // namespace arco
