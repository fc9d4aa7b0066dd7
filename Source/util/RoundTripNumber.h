#pragma once
// A double as text that reads back to the same double (17 significant digits), with "nan" for NaN:
// the number format of Arco's map files and data-set caches.

#include <cmath>
#include <cstdio>
#include <string>

namespace arco {

inline std::string roundTripNumber(double x)
{
    if (std::isnan(x))
        return "nan";
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", x);
    return buffer;
}

} // namespace arco
