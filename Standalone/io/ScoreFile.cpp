#include "io/ScoreFile.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>
#include <stdexcept>

#include "instrument/Parameters.h"
#include "util/BoundedFile.h"
#include "physics/StringTable.h"
#include "render/Timeline.h"

namespace arco::cli {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr double kLongestScoreSeconds = 3600.0;
constexpr double kRampStepSeconds = 0.01;  // ramps are sent as a value every 10 ms

enum Rank { ParameterRank, ControlRank, BendRank, NoteOffRank, NoteOnRank };

class ScoreParser {
public:
    explicit ScoreParser(const std::string& name) : name_(name) {}

    [[noreturn]] void fail(const std::string& field, const std::string& what) const
    {
        throw std::runtime_error("'" + name_ + "': " + (field.empty() ? "" : field + " ") + what);
    }

    static std::string shown(const json& v)
    {
        std::string s = v.dump();
        return s.size() > 40 ? s.substr(0, 37) + "..." : s;
    }

    void onlyFields(const json& object, const std::string& where, std::initializer_list<std::string_view> allowed) const
    {
        if (!object.is_object())
            fail(where, "must be an object, got " + shown(object));
        for (const auto& item : object.items()) {
            if (std::find(allowed.begin(), allowed.end(), item.key()) == allowed.end()) {
                std::string list;
                for (std::string_view a : allowed)
                    list += (list.empty() ? "" : ", ") + std::string(a);
                fail(where + "." + item.key(), "is not a field of " + (where.empty() ? std::string("a score") : where) +
                                                   " (the fields are " + list + ")");
            }
        }
    }

    double number(const json& object, const std::string& where, const char* key, double lo, double hi,
                  const std::string& range) const
    {
        const json& v = object.at(key);
        if (!v.is_number())
            fail(where + "." + key, "must be a number " + range + ", got " + shown(v));
        const double x = v.get<double>();
        if (!std::isfinite(x) || x < lo || x > hi)
            fail(where + "." + key, "must be " + range + ", got " + shown(v));
        return x;
    }

    std::int64_t sampleCount(const json& object, const std::string& where, const char* key) const
    {
        const json& v = object.at(key);
        if (!v.is_number_integer() || v.get<std::int64_t>() < 0)
            fail(where + "." + key, "must be a whole number of samples >= 0, got " + shown(v));
        const std::int64_t n = v.get<std::int64_t>();
        if (n > static_cast<std::int64_t>(kLongestScoreSeconds * 192000))
            fail(where + "." + key, "is more than an hour at any rate, got " + shown(v));
        return n;
    }

    // Exactly one of `secondsKey` and `samplesKey`; absent both: nullopt unless required.
    std::optional<ScoreTime> time(const json& object, const std::string& where, const char* secondsKey,
                                  const char* samplesKey, bool required, bool positive) const
    {
        const bool s = object.contains(secondsKey), n = object.contains(samplesKey);
        if (s && n)
            fail(where, std::string("has both '") + secondsKey + "' and '" + samplesKey + "'; give one");
        if (!s && !n) {
            if (required)
                fail(where, std::string("needs '") + secondsKey + "' (seconds) or '" + samplesKey + "' (samples)");
            return std::nullopt;
        }
        ScoreTime t;
        if (s) {
            t.seconds = number(object, where, secondsKey, 0.0, kLongestScoreSeconds,
                               positive ? "in (0, 3600] seconds" : "in [0, 3600] seconds");
            if (positive && !(t.seconds > 0.0))
                fail(where + "." + secondsKey, "must be more than 0 seconds, got " + shown(object.at(secondsKey)));
        } else {
            t.inSamples = true;
            t.samples = sampleCount(object, where, samplesKey);
            if (positive && t.samples == 0)
                fail(where + "." + samplesKey, "must be at least 1 sample, got 0");
        }
        return t;
    }

    int note(const json& object, const std::string& where) const
    {
        if (!object.contains("note"))
            fail(where, "needs 'note' (a MIDI number 0-127 or a name such as \"A4\")");
        const json& v = object.at("note");
        if (v.is_number_integer()) {
            const auto n = v.get<std::int64_t>();
            if (n < 0 || n > 127)
                fail(where + ".note", "must be a MIDI note 0-127, got " + shown(v));
            return static_cast<int>(n);
        }
        if (v.is_string()) {
            try {
                return midiNoteFromName(v.get<std::string>());
            } catch (const std::invalid_argument& e) {
                fail(where + ".note", std::string("is not a playable note: ") + e.what());
            }
        }
        fail(where + ".note", "must be a MIDI number 0-127 or a note name such as \"A4\", got " + shown(v));
    }

    const json& array(const json& root, const char* key) const
    {
        const json& v = root.at(key);
        if (!v.is_array())
            fail(key, "must be an array, got " + shown(v));
        return v;
    }

    // A parameter's value: a number in its range, or for a discrete one a choice name or index.
    double parameterValue(const ParameterInfo& p, const json& v, const std::string& field) const
    {
        if (p.discrete() && v.is_string()) {
            const std::string word = v.get<std::string>();
            for (std::size_t i = 0; i < p.choices.size(); ++i)
                if (p.choices[i] == word)
                    return static_cast<double>(i);
            std::string list;
            for (std::string_view c : p.choices)
                list += (list.empty() ? "\"" : ", \"") + std::string(c) + "\"";
            fail(field, "must be one of " + list + " for '" + std::string(p.key) + "', got " + shown(v));
        }
        if (!v.is_number())
            fail(field, std::string("must be ") + (p.discrete() ? "a choice name or index" : "a number") + " for '" +
                            std::string(p.key) + "', got " + shown(v));
        const double x = v.get<double>();
        if (!std::isfinite(x) || x < p.minimum || x > p.maximum || (p.discrete() && x != std::floor(x)))
            fail(field, "must be " + std::string(p.discrete() ? "an index" : "a value") + " in [" + fmt(p.minimum) + ", " +
                            fmt(p.maximum) + "]" + (p.unit.empty() ? "" : " " + std::string(p.unit)) + " for '" +
                            std::string(p.key) + "', got " + shown(v));
        return x;
    }

    const ParameterInfo& parameter(const json& v, const std::string& field) const
    {
        if (!v.is_string())
            fail(field, "must be a parameter key such as \"vibrato_depth\", got " + shown(v));
        const ParameterInfo* p = findParameter(v.get<std::string>());
        if (!p) {
            std::string list;
            for (const ParameterInfo& q : parameterTable())
                list += (list.empty() ? "" : ", ") + std::string(q.key);
            fail(field, "names no parameter: " + shown(v) + " (the keys are " + list + ")");
        }
        return *p;
    }

    static std::string fmt(double x)
    {
        std::ostringstream s;
        s << x;
        return s.str();
    }

private:
    const std::string& name_;
};

} // namespace

std::int64_t ScoreTime::at(double sampleRate) const
{
    return inSamples ? samples : std::llround(seconds * sampleRate);
}

int midiNoteFromName(std::string_view name)
{
    const OpenString& lowest = kOpenStrings.front();
    return lowest.midiNote + semitonesAbove(lowest, name);
}

Score parseScore(std::string_view text, const std::string& name)
{
    const ScoreParser p(name);
    json root;
    try {
        root = json::parse(text.begin(), text.end());
    } catch (const json::parse_error& e) {
        p.fail("", std::string("is not valid JSON: ") + e.what());
    }
    p.onlyFields(root, "", {"format", "version", "title", "description", "parameters", "notes", "controls", "bends",
                            "changes", "end", "end_sample"});
    if (!root.contains("format") || root["format"] != "arco-score")
        p.fail("format", "must be \"arco-score\"" +
                             (root.contains("format") ? ", got " + ScoreParser::shown(root["format"]) : std::string(" (missing)")));
    if (!root.contains("version") || !root["version"].is_number_integer() || root["version"].get<std::int64_t>() != 1)
        p.fail("version", "must be 1" + (root.contains("version") ? ", got " + ScoreParser::shown(root["version"]) : std::string(" (missing)")));

    Score score;
    for (const char* key : {"title", "description"})
        if (root.contains(key) && !root[key].is_string())
            p.fail(key, "must be a string, got " + ScoreParser::shown(root[key]));
    if (root.contains("title"))
        score.title = root["title"].get<std::string>();

    if (root.contains("parameters")) {
        const json& params = root["parameters"];
        if (!params.is_object())
            p.fail("parameters", "must be an object of parameter keys and values, got " + ScoreParser::shown(params));
        for (const auto& item : params.items()) {
            const std::string field = "parameters." + item.key();
            const ParameterInfo& info = p.parameter(json(item.key()), field);
            ScoreEvent e;
            e.event.type = EventType::Parameter;
            e.event.number = static_cast<int>(info.id);
            e.event.value = p.parameterValue(info, item.value(), field);
            e.rank = ParameterRank;
            score.events.push_back(e);
        }
    }

    if (root.contains("notes")) {
        const json& notes = p.array(root, "notes");
        for (std::size_t i = 0; i < notes.size(); ++i) {
            const std::string where = "notes[" + std::to_string(i) + "]";
            const json& n = notes[i];
            p.onlyFields(n, where, {"time", "sample", "duration", "duration_samples", "note", "velocity"});
            ScoreEvent e;
            e.time = *p.time(n, where, "time", "sample", true, false);
            e.duration = p.time(n, where, "duration", "duration_samples", true, true);
            e.event.type = EventType::NoteOn;
            e.event.number = p.note(n, where);
            e.event.value = n.contains("velocity") ? p.number(n, where, "velocity", 1e-9, 1.0, "in (0, 1]") : 0.8;
            e.rank = NoteOnRank;
            score.events.push_back(e);
        }
    }

    // Controls, bends and parameter changes may ramp: "to" a value over "duration".
    auto ramp = [&](const json& item, const std::string& where, ScoreEvent& e,
                    const std::function<double(const json&, const std::string&)>& value) {
        const bool hasTo = item.contains("to");
        e.duration = p.time(item, where, "duration", "duration_samples", false, true);
        if (hasTo != e.duration.has_value())
            p.fail(where, "a ramp needs both 'to' and 'duration' (or 'duration_samples')");
        if (hasTo)
            e.rampTo = value(item.at("to"), where + ".to");
    };

    if (root.contains("controls")) {
        const json& controls = p.array(root, "controls");
        for (std::size_t i = 0; i < controls.size(); ++i) {
            const std::string where = "controls[" + std::to_string(i) + "]";
            const json& c = controls[i];
            p.onlyFields(c, where, {"time", "sample", "cc", "value", "to", "duration", "duration_samples"});
            ScoreEvent e;
            e.time = *p.time(c, where, "time", "sample", true, false);
            if (!c.contains("cc") || !c["cc"].is_number_integer() || c["cc"].get<std::int64_t>() < 0 ||
                c["cc"].get<std::int64_t>() > 127)
                p.fail(where + ".cc", "must be a controller number 0-127" +
                                          (c.contains("cc") ? ", got " + ScoreParser::shown(c["cc"]) : std::string(" (missing)")));
            if (!c.contains("value"))
                p.fail(where, "needs 'value' in [0, 1] (a MIDI value / 127)");
            e.event.type = EventType::ControlChange;
            e.event.number = c["cc"].get<int>();
            if (e.event.number == 120 || e.event.number == 123)
                e.event.type = EventType::AllNotesOff;
            e.event.value = p.number(c, where, "value", 0.0, 1.0, "in [0, 1] (a MIDI value / 127)");
            e.rank = ControlRank;
            ramp(c, where, e, [&](const json& v, const std::string& field) {
                if (!v.is_number() || !(v.get<double>() >= 0.0 && v.get<double>() <= 1.0))
                    p.fail(field, "must be a number in [0, 1], got " + ScoreParser::shown(v));
                return v.get<double>();
            });
            score.events.push_back(e);
        }
    }

    if (root.contains("bends")) {
        const json& bends = p.array(root, "bends");
        for (std::size_t i = 0; i < bends.size(); ++i) {
            const std::string where = "bends[" + std::to_string(i) + "]";
            const json& b = bends[i];
            p.onlyFields(b, where, {"time", "sample", "value", "to", "duration", "duration_samples"});
            ScoreEvent e;
            e.time = *p.time(b, where, "time", "sample", true, false);
            if (!b.contains("value"))
                p.fail(where, "needs 'value' in [-1, 1] (a full bend is the bend_range parameter)");
            e.event.type = EventType::PitchBend;
            e.event.value = p.number(b, where, "value", -1.0, 1.0, "in [-1, 1]");
            e.rank = BendRank;
            ramp(b, where, e, [&](const json& v, const std::string& field) {
                if (!v.is_number() || !(v.get<double>() >= -1.0 && v.get<double>() <= 1.0))
                    p.fail(field, "must be a number in [-1, 1], got " + ScoreParser::shown(v));
                return v.get<double>();
            });
            score.events.push_back(e);
        }
    }

    if (root.contains("changes")) {
        const json& changes = p.array(root, "changes");
        for (std::size_t i = 0; i < changes.size(); ++i) {
            const std::string where = "changes[" + std::to_string(i) + "]";
            const json& c = changes[i];
            p.onlyFields(c, where, {"time", "sample", "parameter", "value", "to", "duration", "duration_samples"});
            ScoreEvent e;
            e.time = *p.time(c, where, "time", "sample", true, false);
            if (!c.contains("parameter"))
                p.fail(where, "needs 'parameter' (a key such as \"vibrato_depth\")");
            const ParameterInfo& info = p.parameter(c["parameter"], where + ".parameter");
            if (!c.contains("value"))
                p.fail(where, "needs 'value'");
            e.event.type = EventType::Parameter;
            e.event.number = static_cast<int>(info.id);
            e.event.value = p.parameterValue(info, c["value"], where + ".value");
            e.rank = ParameterRank;
            if (info.discrete() && c.contains("to"))
                p.fail(where + ".to", "'" + std::string(info.key) + "' is discrete and cannot ramp");
            ramp(c, where, e, [&](const json& v, const std::string& field) { return p.parameterValue(info, v, field); });
            score.events.push_back(e);
        }
    }

    score.end = p.time(root, "", "end", "end_sample", false, false);
    return score;
}

Score readScoreFile(const fs::path& path)
{
    const std::string text = readBoundedFile(path, 64u << 20, "score");
    if (text.empty())
        throw std::runtime_error("'" + path.string() + "': the score is empty");
    return parseScore(text, path.string());
}

Timeline timelineFromScore(const Score& score, double sampleRate)
{
    struct Ranked {
        TimedEvent timed;
        int rank;
    };
    std::vector<Ranked> all;
    std::int64_t last = 0;
    const auto rampStep = std::max<std::int64_t>(1, std::llround(kRampStepSeconds * sampleRate));
    for (const ScoreEvent& e : score.events) {
        const std::int64_t start = e.time.at(sampleRate);
        all.push_back({{start, e.event}, e.rank});
        last = std::max(last, start);
        if (e.event.type == EventType::NoteOn) {
            const std::int64_t stop = start + e.duration->at(sampleRate);
            InstrumentEvent off;
            off.type = EventType::NoteOff;
            off.number = e.event.number;
            all.push_back({{stop, off}, NoteOffRank});
            last = std::max(last, stop);
        } else if (e.rampTo) {
            // A straight line from value to rampTo, sent every 10 ms, ending exactly on rampTo.
            const std::int64_t length = e.duration->at(sampleRate);
            for (std::int64_t k = rampStep; k < length + rampStep; k += rampStep) {
                const std::int64_t at = std::min(k, length);
                InstrumentEvent step = e.event;
                step.value = e.event.value + (*e.rampTo - e.event.value) * static_cast<double>(at) / static_cast<double>(length);
                all.push_back({{start + at, step}, e.rank});
            }
            last = std::max(last, start + length);
        }
    }
    std::stable_sort(all.begin(), all.end(), [](const Ranked& a, const Ranked& b) {
        return a.timed.sample != b.timed.sample ? a.timed.sample < b.timed.sample : a.rank < b.rank;
    });
    Timeline t;
    t.events.reserve(all.size());
    for (const Ranked& r : all)
        t.events.push_back(r.timed);
    t.endSample = std::max(last, score.end ? score.end->at(sampleRate) : 0);
    return t;
}

} // namespace arco::cli
