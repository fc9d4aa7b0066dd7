#pragma once
// Reading a JSON file field by field with the path of each field at hand, so that a rejection names
// the file and the field ("controller file 'm.json': field 'training.seed': must be a whole number
// from 0 to ..., got -3") and quotes at most a short escaped excerpt of the value. Every access
// checks the type first, so nlohmann's own type_error (which names nothing) cannot escape.

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <string>

namespace arco {

// Parses `text`, refusing (std::runtime_error "<file>: not valid JSON at line L, column C: <why>,
// near '<excerpt>'") a syntax error, a number too large for a double (1e400, which nlohmann
// reports without a position) and nesting deeper than `maxDepth`, which no file of ours has and
// which costs memory per level.
// A key given twice in one object is refused too, naming the field ("<file>: field 'notes[2].time'
// is given twice"): nlohmann would let the last one win. No message quotes more than a short,
// escaped excerpt of the file, and none is nlohmann's own text (which echoes the file's bytes).
nlohmann::json parseJsonFile(const std::string& text, const std::string& file, int maxDepth);

// readBoundedFile (the size checked before the first byte is read), then parseJsonFile with the
// file named as "<what> '<path>'".
nlohmann::json readJsonFile(const std::filesystem::path& path, std::uintmax_t maxBytes, const std::string& what,
                            int maxDepth);

class JsonField {
public:
    // `file` names the file in messages ("controller file 'm.json'"); it must outlive the field.
    JsonField(const nlohmann::json& value, const std::string& file, std::string path = {})
        : value_(value), file_(file), path_(std::move(path))
    {
    }

    // A member of an object that has exactly `keys` (a missing or an unknown key is refused).
    JsonField member(const char* key) const;
    void requireKeys(std::initializer_list<const char*> keys) const;
    // An element of an array that has exactly `size` elements (checked by requireArray).
    JsonField element(std::size_t index) const;
    void requireArray(std::size_t size) const;

    double number(double lo, double hi) const;                        // finite, in [lo, hi]
    std::uint64_t wholeNumber(std::uint64_t lo, std::uint64_t hi) const;  // an integer in [lo, hi]
    std::string text(std::size_t maxLength) const;                   // a string of at most maxLength bytes

    const nlohmann::json& value() const { return value_; }
    [[noreturn]] void reject(const std::string& what) const;

private:
    const nlohmann::json& value_;
    const std::string& file_;
    std::string path_;
};

// A value as a message may quote it: a number or literal as it is, a short escaped excerpt of a
// string, or "an array of N" / "an object" (never the dump of a whole structure).
std::string describeJson(const nlohmann::json& value);

} // namespace arco
