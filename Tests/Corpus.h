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
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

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

struct Tally {
    int variants = 0;
    int rejected = 0;
    int identical = 0;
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
