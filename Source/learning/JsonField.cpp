#include "learning/JsonField.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "util/Excerpt.h"

namespace arco {

namespace {

using nlohmann::json;

// nlohmann reports where a syntax error is only inside what(), and where a number overflows not at
// all; its SAX interface hands the position to parse_error, so the DOM builder is extended to keep it.
struct PositionedParser : nlohmann::detail::json_sax_dom_parser<json> {
    using json_sax_dom_parser::json_sax_dom_parser;
    std::size_t errorOffset = 0;

    template <class Exception>
    bool parse_error(std::size_t position, const std::string& token, const Exception& ex)
    {
        errorOffset = position;
        return json_sax_dom_parser::parse_error(position, token, ex);
    }
};

[[noreturn]] void rejectAt(const std::string& text, std::size_t offset, const std::string& file, const std::string& why)
{
    offset = std::min(offset, text.size());
    const std::size_t lineStart = offset == 0 ? 0 : text.rfind('\n', offset - 1);
    const std::size_t line = 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
    const std::size_t column = lineStart == std::string::npos || offset == 0 ? offset + 1 : offset - lineStart;
    const std::size_t from = offset > 20 ? offset - 20 : 0;
    throw std::runtime_error(file + ": not valid JSON at line " + std::to_string(line) + ", column " + std::to_string(column) +
                             ": " + why + ", near " + excerpt(std::string_view(text).substr(from, 40), 4 * 40));
}

// nlohmann's what() without its "[json.exception...]" tag, position and echoed token (the token
// can be the whole rest of a hostile file).
std::string reasonOf(const std::string& what)
{
    std::string reason = what.substr(what.find(']') == std::string::npos ? 0 : what.find(']') + 2);
    if (const std::size_t at = reason.find(": "); reason.rfind("parse error", 0) == 0 && at != std::string::npos)
        reason = reason.substr(at + 2);
    if (const std::size_t at = reason.find("; last read"); at != std::string::npos)
        reason = reason.substr(0, at);
    return excerpt(reason, 100);
}

void checkNesting(const std::string& text, const std::string& file, int maxDepth)
{
    int depth = 0;
    bool inString = false, escaped = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (inString) {
            if (escaped)
                escaped = false;
            else if (c == '\\')
                escaped = true;
            else if (c == '"')
                inString = false;
            continue;
        }
        if (c == '"')
            inString = true;
        else if (c == '[' || c == '{') {
            if (++depth > maxDepth)
                rejectAt(text, i, file, "nested deeper than " + std::to_string(maxDepth) + " levels");
        } else if (c == ']' || c == '}')
            --depth;
    }
}

} // namespace

json parseJsonFile(const std::string& text, const std::string& file, int maxDepth)
{
    checkNesting(text, file, maxDepth);
    json result;
    PositionedParser parser(result);
    try {
        json::sax_parse(text, &parser);
    } catch (const json::exception& e) {
        rejectAt(text, parser.errorOffset, file, reasonOf(e.what()));
    }
    return result;
}

std::string describeJson(const json& value)
{
    if (value.is_object())
        return "an object";
    if (value.is_array())
        return "an array of " + std::to_string(value.size());
    if (value.is_string())
        return excerpt(value.get_ref<const std::string&>());
    return value.dump();  // a number, true, false or null: short, and plain ASCII
}

void JsonField::reject(const std::string& what) const
{
    throw std::runtime_error(file_ + ": " + (path_.empty() ? "" : "field '" + path_ + "': ") + what);
}

void JsonField::requireKeys(std::initializer_list<const char*> keys) const
{
    if (!value_.is_object())
        reject("must be an object, got " + describeJson(value_));
    for (const char* key : keys)
        if (!value_.contains(key))
            JsonField(value_, file_, path_.empty() ? key : path_ + "." + key).reject("missing");
    if (value_.size() != keys.size())
        for (const auto& [key, unused] : value_.items())
            if (std::none_of(keys.begin(), keys.end(), [&](const char* k) { return key == k; }))
                reject("unknown field " + excerpt(key));
}

JsonField JsonField::member(const char* key) const
{
    if (!value_.is_object() || !value_.contains(key))
        JsonField(value_, file_, path_.empty() ? key : path_ + "." + key).reject("missing");
    return JsonField(value_.at(key), file_, path_.empty() ? key : path_ + "." + key);
}

void JsonField::requireArray(std::size_t size) const
{
    if (!value_.is_array() || value_.size() != size)
        reject("must be an array of " + std::to_string(size) + ", got " + describeJson(value_));
}

JsonField JsonField::element(std::size_t index) const
{
    if (!value_.is_array() || index >= value_.size())
        reject("has no element " + std::to_string(index));
    return JsonField(value_.at(index), file_, path_ + "[" + std::to_string(index) + "]");
}

double JsonField::number(double lo, double hi) const
{
    if (!value_.is_number())
        reject("must be a number, got " + describeJson(value_));
    const double x = value_.get<double>();
    if (!(std::isfinite(x) && x >= lo && x <= hi))
        reject("must be a number in [" + json(lo).dump() + ", " + json(hi).dump() + "], got " + describeJson(value_));
    return x;
}

std::uint64_t JsonField::wholeNumber(std::uint64_t lo, std::uint64_t hi) const
{
    const std::string range = "a whole number from " + std::to_string(lo) + " to " + std::to_string(hi);
    // The parser stores every non-negative integer as unsigned; a negative one or a float is not one.
    if (!value_.is_number_unsigned())
        reject("must be " + range + ", got " + describeJson(value_));
    const auto x = value_.get<std::uint64_t>();
    if (x < lo || x > hi)
        reject("must be " + range + ", got " + describeJson(value_));
    return x;
}

std::string JsonField::text(std::size_t maxLength) const
{
    if (!value_.is_string())
        reject("must be a string, got " + describeJson(value_));
    const std::string& s = value_.get_ref<const std::string&>();
    if (s.size() > maxLength)
        reject("longer than " + std::to_string(maxLength) + " bytes: " + excerpt(s));
    return s;
}

} // namespace arco
