#pragma once
// 64-bit FNV-1a: the checksum of Arco's own files (maps, controllers, data-set caches). It guards
// against damage, not against an adversary: it is there so that a changed byte is refused instead
// of being read as a different, plausible number.

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace arco {

inline std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t hash = 0xcbf29ce484222325ull)
{
    for (const char c : bytes) {
        hash ^= static_cast<unsigned char>(c);
        hash *= 0x100000001b3ull;
    }
    return hash;
}

// "fnv1a64:" and the hash as 16 lower-case hex digits, the form the files carry.
inline std::string fnv1a64Tag(std::string_view bytes)
{
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a64(bytes)));
    return std::string("fnv1a64:") + hex;
}

} // namespace arco
