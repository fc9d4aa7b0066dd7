#pragma once
// The vertex of the parabola through three equally spaced points (-1, a), (0, b), (1, c): the
// sub-sample refinement of a minimum (pitch trackers) or a maximum (spectral peaks).

#include <algorithm>

namespace arco {

struct ParabolaVertex {
    double offset;  // in [-1, 1], from the middle point
    double value;
};

// A minimum's vertex; when the three points do not curve upwards, the middle point itself.
inline ParabolaVertex parabolaMinimum(double a, double b, double c)
{
    const double curvature = a - 2.0 * b + c;
    if (!(curvature > 0.0))
        return {0.0, b};
    const double offset = std::clamp(0.5 * (a - c) / curvature, -1.0, 1.0);
    return {offset, b - 0.25 * (a - c) * offset};
}

// The minimum of f over integer lags near `guess`: at most `moves` lags downhill within
// [lo + 1, hi - 1], then refined by the parabola through the lag and its neighbours. Returns the
// fractional lag.
template <typename F>
double refinedMinimum(F&& f, long guess, long lo, long hi, int moves = 2)
{
    long lag = std::clamp(guess, lo + 1, hi - 1);
    double at = f(lag), below = f(lag - 1), above = f(lag + 1);
    for (int m = 0; m < moves; ++m) {
        if (below < at && lag - 2 >= lo) {
            --lag;
            above = at;
            at = below;
            below = f(lag - 1);
        } else if (above < at && lag + 2 <= hi) {
            ++lag;
            below = at;
            at = above;
            above = f(lag + 1);
        } else {
            break;
        }
    }
    return static_cast<double>(lag) + parabolaMinimum(below, at, above).offset;
}

} // namespace arco
