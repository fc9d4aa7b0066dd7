#include "util/RoundTripNumber.h"
#include "control/MapFile.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace arco {

namespace {

constexpr const char* kMagic = "# arco playability map";
constexpr const char* kCellHeader =
    "force_index,speed_index,contact_force_n,bow_speed_m_per_s,regime,stick_fraction,slip_frequency_hz,jitter,slips_per_period";

std::string number(double x) { return roundTripNumber(x); }

class Reader {
public:
    Reader(std::string_view text, std::string source) : text_(text), source_(std::move(source)) {}

    [[noreturn]] void fail(const std::string& what) const
    {
        throw std::runtime_error(source_ + ":" + std::to_string(line_) + ": " + what);
    }

    // The next line, without its end of line; fails at the end of the text.
    std::string_view next(const char* expecting)
    {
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
            fail(std::string("expected '") + key + ",<value>', got '" + std::string(l) + "'");
        return f[1];
    }

    double toNumber(std::string_view s, const char* what) const
    {
        if (s == "nan")
            return std::nan("");
        double x = 0.0;
        const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
        if (ec != std::errc() || p != s.data() + s.size() || !std::isfinite(x))
            fail(std::string("bad ") + what + " '" + std::string(s) + "'");
        return x;
    }

    int toInt(std::string_view s, const char* what) const
    {
        int x = 0;
        const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
        if (ec != std::errc() || p != s.data() + s.size())
            fail(std::string("bad ") + what + " '" + std::string(s) + "'");
        return x;
    }

    bool atEnd() const { return pos_ >= text_.size(); }

private:
    std::string_view text_;
    std::string source_;
    std::size_t pos_ = 0;
    int line_ = 0;
};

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
    out << "end," << m.grid.cellCount() << '\n';
    return out.str();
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
               std::to_string(PlayabilityMap::kFormatVersion) + ")");
    const std::string_view name = r.keyValue("string");
    if (name.size() != 1 || std::string_view("GDAE").find(name[0]) == std::string_view::npos)
        r.fail("bad string '" + std::string(name) + "'");
    m.string = name[0];
    m.semitones = r.toInt(r.keyValue("semitones"), "semitones");
    m.beta = r.toNumber(r.keyValue("beta"), "beta");
    m.f0 = r.toNumber(r.keyValue("f0_hz"), "f0");
    const std::string_view unit = r.keyValue("window_unit");
    if (unit == "seconds")
        m.window.unit = AnalysisWindow::Unit::Seconds;
    else if (unit == "periods")
        m.window.unit = AnalysisWindow::Unit::Periods;
    else
        r.fail("window unit must be seconds or periods, got '" + std::string(unit) + "'");
    m.window.settle = r.toNumber(r.keyValue("window_settle"), "settle");
    m.window.length = r.toNumber(r.keyValue("window_length"), "window length");
    m.tolerance = r.toNumber(r.keyValue("stick_tolerance_m_per_s"), "tolerance");
    m.grid.forceMin = r.toNumber(r.keyValue("force_min_n"), "force_min");
    m.grid.forceMax = r.toNumber(r.keyValue("force_max_n"), "force_max");
    m.grid.forces = r.toInt(r.keyValue("forces"), "force count");
    m.grid.speedMin = r.toNumber(r.keyValue("speed_min_m_per_s"), "speed_min");
    m.grid.speedMax = r.toNumber(r.keyValue("speed_max_m_per_s"), "speed_max");
    m.grid.speeds = r.toInt(r.keyValue("speeds"), "speed count");
    if (m.grid.forces < 1 || m.grid.forces > 1000 || m.grid.speeds < 1 || m.grid.speeds > 1000)
        r.fail("grid size out of range");
    if (!(m.grid.forceMax >= m.grid.forceMin) || !(m.grid.speedMax >= m.grid.speedMin))
        r.fail("grid range is empty");
    if (r.next("'cells'") != "cells")
        r.fail("expected 'cells'");
    if (r.next("the cell header") != kCellHeader)
        r.fail("unexpected cell header");

    m.cells.assign(static_cast<std::size_t>(m.grid.cellCount()), MapCell{});
    std::vector<bool> seen(m.cells.size(), false);
    for (int k = 0; k < m.grid.cellCount(); ++k) {
        const std::string_view l = r.next("a cell line");
        const auto f = r.fields(l);
        if (f.size() == 2 && f[0] == "end")
            r.fail("only " + std::to_string(k) + " of " + std::to_string(m.grid.cellCount()) + " cells");
        if (f.size() != 9)
            r.fail("a cell line has 9 fields, this one has " + std::to_string(f.size()));
        const int i = r.toInt(f[0], "force index"), j = r.toInt(f[1], "speed index");
        if (i < 0 || i >= m.grid.forces || j < 0 || j >= m.grid.speeds)
            r.fail("cell index out of range");
        const std::size_t idx = static_cast<std::size_t>(i * m.grid.speeds + j);
        if (seen[idx])
            r.fail("cell " + std::to_string(i) + "," + std::to_string(j) + " appears twice");
        seen[idx] = true;
        const double force = r.toNumber(f[2], "force"), speed = r.toNumber(f[3], "speed");
        if (std::fabs(force - m.grid.force(i)) > 1e-9 || std::fabs(speed - m.grid.speed(j)) > 1e-9)
            r.fail("cell coordinates do not match the grid");
        MapCell& c = m.cells[idx];
        if (!regimeFromId(f[4], c.regime))
            r.fail("unknown regime '" + std::string(f[4]) + "'");
        c.stickFraction = r.toNumber(f[5], "stick fraction");
        if (!(c.stickFraction >= 0.0 && c.stickFraction <= 1.0))
            r.fail("stick fraction outside [0, 1]");
        c.slipFrequency = r.toNumber(f[6], "slip frequency");
        c.jitter = r.toNumber(f[7], "jitter");
        c.slipsPerPeriod = r.toNumber(f[8], "slips per period");
    }
    const auto trailer = r.fields(r.next("the 'end' trailer"));
    if (trailer.size() != 2 || trailer[0] != "end" || r.toInt(trailer[1], "cell count") != m.grid.cellCount())
        r.fail("expected 'end," + std::to_string(m.grid.cellCount()) + "'");
    return m;
}

PlayabilityMap loadMap(const std::filesystem::path& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw std::runtime_error("cannot read map '" + path.string() + "'");
    std::ostringstream text;
    text << in.rdbuf();
    return parseMap(text.str(), path.string());
}

} // namespace arco
