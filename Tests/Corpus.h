#pragma once
// Corrupted copies of a good file, for the readers' corpus tests, and the verdict every copy must
// get: rejected with the file and the line or field named in a short printable message, or loaded
// to exactly what the good file loads to. A copy that loads to anything else was accepted with a
// changed meaning, the one outcome a reader must never allow.
//
// The corpus is generated from the shipped files on every run, never stored, so it follows the
// formats as they change.

#include <catch2/catch.hpp>

#include <cstddef>
#include <algorithm>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "util/SplitMix64.h"

namespace arco::testing {

struct Variant {
    std::string name;      // what was done, for the failure message
    std::string text;
    std::string mustName;  // what the rejection must mention (a line "src:12:" or a field), or empty
};

// The file cut at `points` evenly spaced places (0 bytes up to all but the last byte), and at every
// one of the last `tail` bytes, where the trailer and the last line live.
inline void addTruncations(std::vector<Variant>& out, const std::string& text, int points, int tail)
{
    for (int k = 0; k < points; ++k) {
        const std::size_t at = text.size() * static_cast<std::size_t>(k) / static_cast<std::size_t>(points);
        out.push_back({"truncated to " + std::to_string(at) + " bytes", text.substr(0, at), ""});
    }
    for (int k = 1; k <= tail && static_cast<std::size_t>(k) < text.size(); ++k)
        out.push_back({"last " + std::to_string(k) + " bytes cut", text.substr(0, text.size() - static_cast<std::size_t>(k)), ""});
}

// `count` single-bit flips at random places, cycling through the eight bits.
inline void addByteFlips(std::vector<Variant>& out, const std::string& text, int count, std::uint64_t seed)
{
    SplitMix64 random(seed);
    for (int k = 0; k < count; ++k) {
        const std::size_t at = random.index(text.size());
        std::string flipped = text;
        flipped[at] = static_cast<char>(static_cast<unsigned char>(flipped[at]) ^ (1u << (k % 8)));
        out.push_back({"bit " + std::to_string(k % 8) + " of byte " + std::to_string(at) + " flipped", flipped, ""});
    }
}

// Files that are not the format at all: empty, random bytes, one huge line, the good file twice,
// and the good file followed by a lot of junk.
inline void addForeignFiles(std::vector<Variant>& out, const std::string& text, std::uint64_t seed)
{
    out.push_back({"empty", "", ""});
    SplitMix64 random(seed);
    std::string binary(4096, '\0');
    for (char& c : binary)
        c = static_cast<char>(random.next() & 0xff);
    out.push_back({"binary noise", binary, ""});
    out.push_back({"one 8 MB line of binary", std::string(8u << 20, '\x01'), ""});
    out.push_back({"the file twice over", text + text, ""});
    out.push_back({"8 MB appended", text + std::string(8u << 20, 'x'), ""});
}

// The path of a JSON pointer as the readers name a field: "/notes/0/time" -> "notes[0].time".
inline std::string fieldPath(const std::string& pointer)
{
    std::string out;
    std::size_t at = 1;
    while (at <= pointer.size() && at > 0) {
        const std::size_t next = pointer.find('/', at);
        const std::string token = pointer.substr(at, next == std::string::npos ? std::string::npos : next - at);
        const bool index = !token.empty() && token.find_first_not_of("0123456789") == std::string::npos;
        out += index ? "[" + token + "]" : (out.empty() ? "" : ".") + token;
        at = next == std::string::npos ? 0 : next + 1;
    }
    return out;
}

// What a hostile JSON file does, at up to `leaves` places of the document spread over it (every
// place gets every hazard):
//   - a value nested 100,000 levels deep (arrays, objects), in a file of a few hundred KB;
//   - the key given twice, with the same and with another value (the reader must name the field);
//   - numbers no double holds (1e309, -1e400), integers past 64 bits;
//   - the non-finite words JSON does not have (NaN, Infinity, -Infinity, nan).
inline void addJsonHazards(std::vector<Variant>& out, const std::string& text, std::size_t leaves)
{
    const nlohmann::json document = nlohmann::json::parse(text);
    const nlohmann::json flat = document.flatten();
    const std::size_t stride = std::max<std::size_t>(1, flat.size() / std::max<std::size_t>(1, leaves));
    const std::string marker = "\"@@hazard@@\"";
    const std::vector<std::string> tokens = {"NaN", "Infinity", "-Infinity", "nan", "1e309", "-1e400",
                                             "18446744073709551616", "-9223372036854775809", "1e999999999"};
    const std::string deepArray = std::string(100000, '[') + std::string(100000, ']');
    std::string deepObject;
    for (int k = 0; k < 30000; ++k)
        deepObject += "{\"a\":";
    deepObject += "1" + std::string(30000, '}');
    std::size_t k = 0;
    for (auto it = flat.begin(); it != flat.end(); ++it, ++k) {
        if (k % stride != 0)
            continue;
        const nlohmann::json::json_pointer pointer(it.key());
        nlohmann::json changed = document;
        changed[pointer] = "@@hazard@@";
        const std::string dumped = changed.dump();
        const std::size_t at = dumped.find(marker);
        const auto with = [&](const std::string& token) {
            return dumped.substr(0, at) + token + dumped.substr(at + marker.size());
        };
        const std::string field = fieldPath(it.key());
        for (const std::string& token : tokens)
            out.push_back({field + " = " + token, with(token), ""});
        if (k / stride < 4) {  // each deep file is large: a few places suffice
            out.push_back({field + " nested 100000 deep", with(deepArray), ""});
            out.push_back({field + " objects nested 30000 deep", with(deepObject), ""});
        }
        // The key twice: "k":v,"k":v. The last key of the path is the one repeated.
        const std::string parent = it.key().substr(0, it.key().rfind('/'));
        if (changed[nlohmann::json::json_pointer(parent.empty() ? "" : parent)].is_object()) {
            const std::string key = it.key().substr(it.key().rfind('/') + 1);
            const std::string quoted = nlohmann::json(key).dump() + ":";
            const std::size_t keyAt = dumped.rfind(quoted, at);
            if (keyAt != std::string::npos && keyAt + quoted.size() == at) {
                const std::string value = it.value().dump();
                out.push_back({field + " given twice", with(value + "," + quoted + value), field});
                out.push_back({field + " given twice, the second different", with(value + "," + quoted + "[]"), field});
            }
        }
    }
}

struct Tally {
    int variants = 0;
    int rejected = 0;
    int identical = 0;
    Tally& operator+=(const Tally& o)
    {
        variants += o.variants;
        rejected += o.rejected;
        identical += o.identical;
        return *this;
    }
};

// A rejection message that is safe to print and says where: it names `source` (and `mustName`),
// holds printable ASCII only, and quotes no more than a short excerpt of the file.
inline void checkRejection(const std::string& message, const std::string& source, const Variant& v)
{
    INFO(v.name << ": " << message.substr(0, 400));
    CHECK(message.find(source) != std::string::npos);
    if (!v.mustName.empty())
        CHECK(message.find(v.mustName) != std::string::npos);
    CHECK(message.size() <= 400);
    bool printable = true;
    for (const char c : message)
        printable = printable && c >= 0x20 && c < 0x7f;
    CHECK(printable);
}

// Every variant through `load`, which returns a canonical form of what was loaded (re-serialised),
// or throws to reject. `where` checks that a message names a line or a field.
inline Tally runCorpus(const std::vector<Variant>& variants, const std::string& source, const std::string& original,
                       const std::function<std::string(const std::string& text)>& load,
                       const std::function<bool(const std::string& message)>& where)
{
    const std::string expected = load(original);
    Tally tally;
    for (const Variant& v : variants) {
        ++tally.variants;
        std::string loaded;
        try {
            loaded = load(v.text);
        } catch (const std::exception& e) {
            ++tally.rejected;
            checkRejection(e.what(), source, v);
            INFO(v.name << ": " << std::string(e.what()).substr(0, 400));
            CHECK(where(e.what()));
            continue;
        }
        const bool same = loaded == expected;  // accepted with a changed meaning otherwise
        INFO(v.name << ": accepted, and loads to something else");
        CHECK(same);
        if (same)
            ++tally.identical;
    }
    return tally;
}

} // namespace arco::testing
