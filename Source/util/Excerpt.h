#pragma once
// A short, printable quotation of untrusted text for an error message. A corrupt or hostile file
// can hold a 100 MB line or raw binary: quoting it whole floods the terminal, and control bytes can
// drive it. So bytes outside printable ASCII become \xNN, a backslash becomes \\, and the quotation
// stops after `limit` characters with the full length said.

#include <cstddef>
#include <cstdio>
#include <string>
#include <string_view>

namespace arco {

inline constexpr std::size_t kExcerptLimit = 60;

// 'text', escaped and cut as above, quotes included.
inline std::string excerpt(std::string_view text, std::size_t limit = kExcerptLimit)
{
    std::string out = "'";
    std::size_t shown = 0;
    for (; shown < text.size() && out.size() <= limit; ++shown) {
        const auto c = static_cast<unsigned char>(text[shown]);
        if (c == '\\') {
            out += "\\\\";
        } else if (c >= 0x20 && c < 0x7f) {
            out += static_cast<char>(c);
        } else {
            char escaped[8];
            std::snprintf(escaped, sizeof escaped, "\\x%02X", c);
            out += escaped;
        }
    }
    out += "'";
    if (shown < text.size())
        out += "... (" + std::to_string(text.size()) + " bytes)";
    return out;
}

// A name from the file (a JSON key) as a message shows it inside its own quotes or a field path:
// escaped as excerpt() does, unquoted, cut after `limit` characters with "...".
inline std::string escapedName(std::string_view text, std::size_t limit = 40)
{
    const std::string quoted = excerpt(text, limit);
    const std::size_t close = quoted.rfind('\'');
    std::string inner = quoted.substr(1, close - 1);
    if (close + 1 < quoted.size())
        inner += "...";
    return inner;
}

} // namespace arco
