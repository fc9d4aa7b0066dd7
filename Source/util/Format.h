#pragma once
// printf into a std::string, for the notes of reproduction rows. The attribute makes the compiler
// check every format string against its arguments.

#include <cstdarg>
#include <cstdio>
#include <string>

namespace arco {

__attribute__((format(printf, 1, 2))) inline std::string formatText(const char* format, ...)
{
    char buffer[1024];
    va_list args;
    va_start(args, format);
    std::vsnprintf(buffer, sizeof buffer, format, args);
    va_end(args);
    return buffer;
}

} // namespace arco
