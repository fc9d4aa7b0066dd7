#include "diagnostics/StickSlipAnalysis.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace arco {

namespace {

// Error paths may allocate (the exception does anyway); the analysis itself never does.
// C varargs rather than a template so the compiler can check each format against its arguments.
[[noreturn, gnu::format(printf, 1, 2)]] void fail(const char* format, ...)
{
    char message[256];
    std::va_list arguments;
    va_start(arguments, format);
    std::vsnprintf(message, sizeof message, format, arguments);
    va_end(arguments);
    throw std::invalid_argument(message);
}

void requirePositive(const char* context, const char* problem, double value)
{
    // Written as !(x > 0) so NaN is rejected along with zero and negatives.
    if (!(value > 0.0) || !std::isfinite(value))
        fail("%s: %s, got %.10g", context, problem, value);
}

// A slip onset located between two samples: the integer index of the sample before the crossing
// plus the interpolated fraction of a sample after it. Keeping the index as an integer makes
// onset spacings exact in their integer part however long the window, which is what lets a
// steady Helmholtz motion show its true ~1e-14 jitter instead of rounding noise.
struct OnsetTime {
    std::size_t sampleBefore = 0;
    double fraction = 0.0;
};

double samplesBetween(const OnsetTime& earlier, const OnsetTime& later)
{
    return static_cast<double>(later.sampleBefore - earlier.sampleBefore)
         + (later.fraction - earlier.fraction);
}

// Welford's running mean and variance: one pass, no storage, no cancellation from summing squares.
struct RunningSpacingStatistics {
    std::size_t count = 0;
    double mean = 0.0;
    double sumSquaredDeviations = 0.0;

    void add(double spacing)
    {
        ++count;
        const double deviationFromOldMean = spacing - mean;
        mean += deviationFromOldMean / static_cast<double>(count);
        sumSquaredDeviations += deviationFromOldMean * (spacing - mean);
    }
};

std::size_t windowSamples(const char* which, double amount, AnalysisWindow::Unit unit,
                          double sampleRate, double nominalF0)
{
    requirePositive("AnalysisWindow", "sampleRate must be finite and > 0", sampleRate);
    // In seconds the string's frequency plays no part, so a caller without one is not rejected.
    if (unit == AnalysisWindow::Unit::Periods)
        requirePositive("AnalysisWindow", "nominalF0 must be finite and > 0 for a window in periods",
                        nominalF0);
    if (!std::isfinite(amount) || amount < 0.0)
        fail("AnalysisWindow: %s, got %.10g", which, amount);

    const double samples = unit == AnalysisWindow::Unit::Seconds
                               ? std::round(amount * sampleRate)
                               : std::round(amount * sampleRate / nominalF0);
    // Converting a double beyond size_t's range is undefined behaviour, not a large number.
    if (!(samples < static_cast<double>(std::numeric_limits<std::size_t>::max())))
        fail("AnalysisWindow: %.10g is too long a window to count in samples", amount);
    return static_cast<std::size_t>(samples);
}

void validate(const StickSlipInput& input)
{
    constexpr const char* context = "analyseStickSlip";
    requirePositive(context, "sampleRate must be finite and > 0", input.sampleRate);
    requirePositive(context, "nominalF0 must be finite and > 0", input.nominalF0);
    requirePositive(context, "tolerance must be finite and > 0", input.tolerance);
    if (input.relativeVelocity.empty())
        fail("%s: relativeVelocity is empty; the window needs at least one sample", context);
    if (!input.bowDisplacement.empty()
        && input.bowDisplacement.size() != input.relativeVelocity.size())
        fail("%s: bowDisplacement has %zu samples but relativeVelocity has %zu; pass both over the "
             "same window, or no displacement",
             context, input.bowDisplacement.size(), input.relativeVelocity.size());
}

[[noreturn]] void failNonFinite(const char* signal, std::size_t index, double value)
{
    fail("analyseStickSlip: %s[%zu] is not finite (%g); the simulation has diverged", signal, index,
         value);
}

double peakToPeak(std::span<const double> displacement)
{
    if (displacement.empty())
        return 0.0;
    double lowest = displacement[0];
    double highest = displacement[0];
    for (std::size_t i = 0; i < displacement.size(); ++i) {
        const double u = displacement[i];
        // A NaN would slip through both comparisons and leave a plausible-looking result.
        if (!std::isfinite(u))
            failNonFinite("bowDisplacement", i, u);
        lowest = std::min(lowest, u);
        highest = std::max(highest, u);
    }
    return highest - lowest;
}

} // namespace

StickSlipMetrics analyseStickSlip(const StickSlipInput& input, const RegimeThresholds& thresholds)
{
    validate(input);
    const std::span<const double> velocity = input.relativeVelocity;
    const double epsilon = input.tolerance;

    std::size_t stickSamples = 0;
    int onsets = 0;
    OnsetTime firstOnset;
    OnsetTime previousOnset;
    RunningSpacingStatistics spacings;

    double previousSpeed = 0.0;
    for (std::size_t i = 0; i < velocity.size(); ++i) {
        const double v = velocity[i];
        if (!std::isfinite(v))
            failNonFinite("relativeVelocity", i, v);
        const double speed = std::abs(v);
        if (speed < epsilon) {
            ++stickSamples;
        } else if (i > 0 && previousSpeed < epsilon) {
            // Upward crossing between samples i-1 and i; speed > previousSpeed here, so the
            // fraction lies in (0, 1] and the division is safe.
            const OnsetTime onset{i - 1, (epsilon - previousSpeed) / (speed - previousSpeed)};
            if (onsets == 0)
                firstOnset = onset;
            else
                spacings.add(samplesBetween(previousOnset, onset));
            previousOnset = onset;
            ++onsets;
        }
        previousSpeed = speed;
    }

    StickSlipMetrics metrics;
    const double sampleCount = static_cast<double>(velocity.size());
    metrics.stickFraction = static_cast<double>(stickSamples) / sampleCount;
    metrics.slipOnsets = onsets;
    metrics.windowSeconds = sampleCount / input.sampleRate;
    metrics.slipsPerPeriod = static_cast<double>(onsets) / (metrics.windowSeconds * input.nominalF0);

    constexpr double notMeasurable = std::numeric_limits<double>::quiet_NaN();
    if (onsets >= 2) {
        // The telescoped span first-to-last equals the sum of spacings but without its rounding.
        const double meanSpacing = samplesBetween(firstOnset, previousOnset) / (onsets - 1);
        metrics.slipFrequency = input.sampleRate / meanSpacing;
    } else {
        metrics.slipFrequency = notMeasurable;
    }
    metrics.jitter = spacings.count >= 2
                         ? std::sqrt(spacings.sumSquaredDeviations / static_cast<double>(spacings.count))
                               / spacings.mean
                         : notMeasurable;

    metrics.displacementPeakToPeak = peakToPeak(input.bowDisplacement);
    metrics.regime = classifyRegime(metrics.stickFraction, metrics.slipsPerPeriod, metrics.jitter,
                                    thresholds);
    return metrics;
}

double StickTolerance::at(double bowSpeed) const
{
    if (mode == Mode::Absolute)
        return absolute;
    // The floor keeps a bow at rest from making every sample count as slipping.
    return std::max(floor, fraction * std::abs(bowSpeed));
}

std::size_t AnalysisWindow::settleSamples(double sampleRate, double nominalF0) const
{
    return windowSamples("settle must be finite and >= 0", settle, unit, sampleRate, nominalF0);
}

std::size_t AnalysisWindow::lengthSamples(double sampleRate, double nominalF0) const
{
    return windowSamples("length must be finite and >= 0", length, unit, sampleRate, nominalF0);
}

} // namespace arco
