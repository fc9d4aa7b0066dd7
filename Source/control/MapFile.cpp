#include "control/MapFile.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "physics/StringScheme.h"
#include "simulation/Render.h"
#include "util/BoundedFile.h"
#include "util/Excerpt.h"
#include "util/Fnv1a64.h"
#include "util/RoundTripNumber.h"

namespace arco {

namespace {

constexpr const char* kMagic = "# arco playability map";
constexpr const char* kCellHeader =
    "force_index,speed_index,contact_force_n,bow_speed_m_per_s,regime,stick_fraction,slip_frequency_hz,jitter,slips_per_period";
constexpr int kMaxSemitones = 24;   // two octaves, as semitonesAbove() allows
constexpr int kMaxGridSize = 1000;  // per axis
// A shipped 33 x 33 map is 140 KB; this admits grids far finer than any arco map makes, and refuses
// a 100 MB file by its size before reading it.
constexpr std::uintmax_t kMaxMapBytes = 64u << 20;

std::string number(double x) { return roundTripNumber(x); }
std::string range(double lo, double hi) { return std::string("[") + number(lo) + ", " + number(hi) + "]"; }

class Reader {
public:
    Reader(std::string_view text, std::string source) : text_(text), source_(std::move(source)) {}

    [[noreturn]] void fail(const std::string& what) const
    {
        throw std::runtime_error(source_ + ":" + std::to_string(line_) + ": " + what);
    }
    void require(bool ok, const std::string& what) const
    {
        if (!ok)
            fail(what);
    }

    // The next line, without its end of line; fails at the end of the text.
    std::string_view next(const char* expecting)
    {
        lineStart_ = pos_;
        if (pos_ >= text_.size()) {
            ++line_;
            fail(std::string("file ends early (truncated?): expected ") + expecting);
        }
        const std::size_t end = text_.find('\n', pos_);
        std::string_view l = text_.substr(pos_, end == std::string_view::npos ? std::string_view::npos : end - pos_);
        pos_ = end == std::string_view::npos ? text_.size() : end + 1;
        ++line_;
        if (!l.empty() && l.back() == '\r')
            l.remove_suffix(1);
        return l;
    }

    std::vector<std::string_view> fields(std::string_view l) const
    {
        std::vector<std::string_view> out;
        std::size_t start = 0;
        for (;;) {
            const std::size_t comma = l.find(',', start);
            out.push_back(l.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
            if (comma == std::string_view::npos)
                return out;
            start = comma + 1;
        }
    }

    std::string_view keyValue(const char* key)
    {
        const std::string_view l = next(key);
        const auto f = fields(l);
        if (f.size() != 2 || f[0] != key)
            fail(std::string("expected '") + key + ",<value>', got " + excerpt(l));
        return f[1];
    }

    // A finite number; "nan" is not one (a NaN coordinate or header value would pass every
    // comparison that should catch it).
    double toNumber(std::string_view s, const char* what) const
    {
        double x = 0.0;
        const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
        if (ec != std::errc() || p != s.data() + s.size() || !std::isfinite(x))
            fail(std::string("bad ") + what + " " + excerpt(s) + " (a finite number)");
        return x + 0.0;  // -0 reads as 0: the same value, and it must load to the same map
    }

    // A measurement that may be missing: "nan", or a finite number in [lo, hi].
    double toMeasurement(std::string_view s, const char* what, double lo, double hi) const
    {
        if (s == "nan")
            return std::nan("");
        const double x = toNumber(s, what);
        require(x >= lo && x <= hi, std::string(what) + " " + number(x) + " is outside " + range(lo, hi));
        return x;
    }

    int toInt(std::string_view s, const char* what) const
    {
        int x = 0;
        const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
        if (ec != std::errc() || p != s.data() + s.size())
            fail(std::string("bad ") + what + " " + excerpt(s) + " (a whole number)");
        return x;
    }

    bool atEnd() const { return pos_ >= text_.size(); }
    // Where the line last returned by next() starts: the checksum covers everything before the trailer.
    std::size_t lineStart() const { return lineStart_; }

private:
    std::string_view text_;
    std::string source_;
    std::size_t pos_ = 0;
    std::size_t lineStart_ = 0;
    int line_ = 0;
};

// One grid axis: its range must lie inside what Arco renders, and its size within kMaxGridSize.
void readAxis(Reader& r, const char* minKey, const char* maxKey, const char* countKey, double limit, double& lo,
              double& hi, int& count)
{
    lo = r.toNumber(r.keyValue(minKey), minKey);
    r.require(lo > 0.0 && lo <= limit, std::string(minKey) + " " + number(lo) + " is outside (0, " + number(limit) + "]");
    hi = r.toNumber(r.keyValue(maxKey), maxKey);
    r.require(hi >= lo && hi <= limit, std::string(maxKey) + " " + number(hi) + " is outside " + range(lo, limit));
    count = r.toInt(r.keyValue(countKey), countKey);
    r.require(count >= 1 && count <= kMaxGridSize,
              std::string(countKey) + " " + std::to_string(count) + " is outside [1, " + std::to_string(kMaxGridSize) + "]");
    r.require(count == 1 || hi > lo, std::string(countKey) + " " + std::to_string(count) + " points on an empty range");
}

} // namespace

std::string formatMap(const PlayabilityMap& m)
{
    std::ostringstream out;
    out << kMagic << '\n';
    out << "format_version," << PlayabilityMap::kFormatVersion << '\n';
    out << "string," << m.string << '\n';
    out << "semitones," << m.semitones << '\n';
    out << "beta," << number(m.beta) << '\n';
    out << "f0_hz," << number(m.f0) << '\n';
    out << "window_unit," << windowConventionName(m.window) << '\n';
    out << "window_settle," << number(m.window.settle) << '\n';
    out << "window_length," << number(m.window.length) << '\n';
    out << "stick_tolerance_m_per_s," << number(m.tolerance) << '\n';
    out << "force_min_n," << number(m.grid.forceMin) << '\n';
    out << "force_max_n," << number(m.grid.forceMax) << '\n';
    out << "forces," << m.grid.forces << '\n';
    out << "speed_min_m_per_s," << number(m.grid.speedMin) << '\n';
    out << "speed_max_m_per_s," << number(m.grid.speedMax) << '\n';
    out << "speeds," << m.grid.speeds << '\n';
    out << "cells\n" << kCellHeader << '\n';
    for (int i = 0; i < m.grid.forces; ++i)
        for (int j = 0; j < m.grid.speeds; ++j) {
            const MapCell& c = m.at(i, j);
            out << i << ',' << j << ',' << number(m.grid.force(i)) << ',' << number(m.grid.speed(j)) << ','
                << regimeId(c.regime) << ',' << number(c.stickFraction) << ',' << number(c.slipFrequency) << ','
                << number(c.jitter) << ',' << number(c.slipsPerPeriod) << '\n';
        }
    const std::string body = out.str();
    return body + "end," + std::to_string(m.grid.cellCount()) + "," + fnv1a64Tag(body) + "\n";
}

PlayabilityMap parseMap(std::string_view text, const std::string& source)
{
    Reader r(text, source);
    if (r.next("the header") != kMagic)
        r.fail("not an arco playability map (first line must be '" + std::string(kMagic) + "')");
    PlayabilityMap m;
    const int version = r.toInt(r.keyValue("format_version"), "format version");
    if (version != PlayabilityMap::kFormatVersion)
        r.fail("format version " + std::to_string(version) + " is not supported (this build reads " +
               std::to_string(PlayabilityMap::kFormatVersion) + "; regenerate the map with arco map)");
    const std::string_view name = r.keyValue("string");
    if (name.size() != 1 || std::string_view("GDAE").find(name[0]) == std::string_view::npos)
        r.fail("bad string " + excerpt(name) + " (G, D, A or E)");
    m.string = name[0];
    m.semitones = r.toInt(r.keyValue("semitones"), "semitones");
    r.require(m.semitones >= 0 && m.semitones <= kMaxSemitones,
              "semitones " + std::to_string(m.semitones) + " is outside [0, " + std::to_string(kMaxSemitones) + "]");
    m.beta = r.toNumber(r.keyValue("beta"), "beta");
    r.require(m.beta > 0.0 && m.beta < 0.5, "beta " + number(m.beta) + " is outside (0, 0.5)");

    // The string, stop and bow position fix the scheme; the file's f0 must be the scheme's, and the
    // scheme's sample rate bounds what a cell can have measured.
    StringGeometry geometry;
    geometry.string = openString(name);
    geometry.semitones = m.semitones;
    geometry.beta = m.beta;
    const StringScheme scheme = makeStringScheme(geometry);
    m.f0 = r.toNumber(r.keyValue("f0_hz"), "f0_hz");
    r.require(std::fabs(m.f0 - scheme.f0) <= 1e-9 * scheme.f0,
              "f0_hz " + number(m.f0) + " is not that of the " + std::string(1, m.string) + " string " +
                  std::to_string(m.semitones) + " semitones up (" + number(scheme.f0) + " Hz)");

    const std::string_view unit = r.keyValue("window_unit");
    if (unit == "seconds")
        m.window.unit = AnalysisWindow::Unit::Seconds;
    else if (unit == "periods")
        m.window.unit = AnalysisWindow::Unit::Periods;
    else
        r.fail("window unit must be seconds or periods, got " + excerpt(unit));
    const double secondsPerUnit = m.window.unit == AnalysisWindow::Unit::Seconds ? 1.0 : 1.0 / scheme.f0;
    m.window.settle = r.toNumber(r.keyValue("window_settle"), "window_settle");
    r.require(m.window.settle >= 0.0 && m.window.settle * secondsPerUnit <= kMaxRenderSeconds,
              "window_settle " + number(m.window.settle) + " is negative or longer than " + number(kMaxRenderSeconds) + " s");
    m.window.length = r.toNumber(r.keyValue("window_length"), "window_length");
    r.require(m.window.length > 0.0 && (m.window.settle + m.window.length) * secondsPerUnit <= kMaxRenderSeconds,
              "window_length " + number(m.window.length) + " is not positive, or settling and window exceed " +
                  number(kMaxRenderSeconds) + " s");
    const std::size_t windowSamples = m.window.lengthSamples(scheme.sampleRate, scheme.f0);
    r.require(windowSamples >= 2, "window_length " + number(m.window.length) + " holds fewer than two samples");
    m.tolerance = r.toNumber(r.keyValue("stick_tolerance_m_per_s"), "stick_tolerance_m_per_s");
    r.require(m.tolerance >= 1e-9 && m.tolerance <= 1.0,
              "stick_tolerance_m_per_s " + number(m.tolerance) + " is outside " + range(1e-9, 1.0));
    readAxis(r, "force_min_n", "force_max_n", "forces", kMaxContactForce, m.grid.forceMin, m.grid.forceMax, m.grid.forces);
    readAxis(r, "speed_min_m_per_s", "speed_max_m_per_s", "speeds", kMaxBowSpeed, m.grid.speedMin, m.grid.speedMax,
             m.grid.speeds);
    if (r.next("'cells'") != "cells")
        r.fail("expected 'cells'");
    if (r.next("the cell header") != kCellHeader)
        r.fail("unexpected cell header");

    // What a window of windowSamples samples can measure: at most one slip per sample (fs), at most
    // fs / f0 slips per period, and a relative spread of slip spacings below sqrt(spacings).
    const double maxSlipFrequency = scheme.sampleRate;
    const double maxSlipsPerPeriod = scheme.sampleRate / scheme.f0;
    const double maxJitter = std::sqrt(static_cast<double>(windowSamples));
    const double windowPeriods = static_cast<double>(windowSamples) / scheme.sampleRate * scheme.f0;
    m.cells.assign(static_cast<std::size_t>(m.grid.cellCount()), MapCell{});
    std::vector<bool> seen(m.cells.size(), false);
    for (int k = 0; k < m.grid.cellCount(); ++k) {
        const std::string_view l = r.next("a cell line");
        const auto f = r.fields(l);
        if (!f.empty() && f[0] == "end")
            r.fail("only " + std::to_string(k) + " of " + std::to_string(m.grid.cellCount()) + " cells");
        if (f.size() != 9)
            r.fail("a cell line has 9 fields, this one has " + std::to_string(f.size()));
        const int i = r.toInt(f[0], "force index"), j = r.toInt(f[1], "speed index");
        if (i < 0 || i >= m.grid.forces || j < 0 || j >= m.grid.speeds)
            r.fail("cell index " + std::to_string(i) + "," + std::to_string(j) + " out of range");
        const std::size_t idx = static_cast<std::size_t>(i * m.grid.speeds + j);
        if (seen[idx])
            r.fail("cell " + std::to_string(i) + "," + std::to_string(j) + " appears twice");
        seen[idx] = true;
        const double force = r.toNumber(f[2], "force"), speed = r.toNumber(f[3], "speed");
        // Written with 17 digits from the same grid, so they read back exactly; the margin only
        // forgives another platform's last-bit rounding.
        if (!(std::fabs(force - m.grid.force(i)) <= 1e-9 && std::fabs(speed - m.grid.speed(j)) <= 1e-9))
            r.fail("cell coordinates " + number(force) + ", " + number(speed) + " do not match the grid (" +
                   number(m.grid.force(i)) + ", " + number(m.grid.speed(j)) + ")");
        MapCell& c = m.cells[idx];
        if (!regimeFromId(f[4], c.regime))
            r.fail("unknown regime " + excerpt(f[4]));
        c.stickFraction = r.toNumber(f[5], "stick fraction");
        r.require(c.stickFraction >= 0.0 && c.stickFraction <= 1.0, "stick fraction " + number(c.stickFraction) + " outside [0, 1]");
        c.slipFrequency = r.toMeasurement(f[6], "slip frequency", 0.0, maxSlipFrequency);
        c.jitter = r.toMeasurement(f[7], "jitter", 0.0, maxJitter);
        c.slipsPerPeriod = r.toNumber(f[8], "slips per period");
        r.require(c.slipsPerPeriod >= 0.0 && c.slipsPerPeriod <= maxSlipsPerPeriod,
                  "slips per period " + number(c.slipsPerPeriod) + " is outside " + range(0.0, maxSlipsPerPeriod));
        // Slips per period is a count of slips over the window's periods, and the count decides which
        // measurements exist: a frequency from two slips on, a jitter from three. So "nan" is the
        // right value in exactly the cells with too few slips, and anywhere else a changed file.
        const double slips = c.slipsPerPeriod * windowPeriods;
        const double wholeSlips = std::round(slips);
        r.require(std::fabs(slips - wholeSlips) <= 1e-6 * std::max(1.0, wholeSlips),
                  "slips per period " + number(c.slipsPerPeriod) + " is not a whole number of slips over the window");
        r.require(std::isnan(c.slipFrequency) == (wholeSlips < 2) && !(c.slipFrequency == 0.0),
                  "slip frequency " + std::string(f[6]) + " with " + number(wholeSlips) + " slips (measured from two on)");
        r.require(std::isnan(c.jitter) == (wholeSlips < 3),
                  "jitter " + std::string(f[7]) + " with " + number(wholeSlips) + " slips (measured from three on)");
    }
    const auto trailer = r.fields(r.next("the 'end' trailer"));
    const std::string expected = "end," + std::to_string(m.grid.cellCount()) + ",fnv1a64:<16 hex digits>";
    if (trailer.size() != 3 || trailer[0] != "end" || trailer[1] != std::to_string(m.grid.cellCount()))
        r.fail("expected '" + expected + "'");
    // The checksum is what catches a changed digit: without it, 0.88 turned into 0.89 is a valid map.
    const std::string checksum = fnv1a64Tag(text.substr(0, r.lineStart()));
    if (trailer[2] != checksum)
        r.fail("checksum " + excerpt(trailer[2]) + " does not match the content (" + checksum +
               "): the file was changed or damaged after it was written");
    if (!r.atEnd())
        r.fail("content after the 'end' line");
    return m;
}

PlayabilityMap loadMap(const std::filesystem::path& path)
{
    return parseMap(readBoundedFile(path, kMaxMapBytes, "map"), path.string());
}

} // namespace arco
