#include "render/ReferenceCompare.h"

#include <sndfile.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "io/WavStream.h"

namespace arco::cli {

namespace {

double decibels(double amplitude)
{
    return amplitude > 0.0 ? 20.0 * std::log10(amplitude) : -std::numeric_limits<double>::infinity();
}

} // namespace

void checkReference(const std::filesystem::path& reference, int sampleRate, std::int64_t frames, int channels)
{
    const std::string name = "--compare '" + reference.string() + "'";
    std::error_code ec;
    if (!std::filesystem::is_regular_file(reference, ec))
        throw std::invalid_argument(name + ": no such file");
    SF_INFO info{};
    SNDFILE* file = sf_open(reference.c_str(), SFM_READ, &info);
    if (!file)
        throw std::invalid_argument(name + ": not a sound file libsndfile can read (" + sf_strerror(nullptr) + ")");
    sf_close(file);
    if (info.samplerate != sampleRate)
        throw std::invalid_argument(name + ": sample rate " + std::to_string(info.samplerate) +
                                    " Hz, the render's is " + std::to_string(sampleRate) + " Hz");
    if (info.channels != channels)
        throw std::invalid_argument(name + ": " + std::to_string(info.channels) + " channels, the render has " +
                                    std::to_string(channels));
    if (frames >= 0 && info.frames != frames)
        throw std::invalid_argument(name + ": length " + std::to_string(info.frames) + " samples, the render's is " +
                                    std::to_string(frames));
}

Comparison compareWithReference(const std::filesystem::path& rendered, const std::filesystem::path& reference,
                                double toleranceDb)
{
    // Block by block, so a comparison takes as little memory as the render did (docs/render.md).
    WavReader a(rendered), b(reference);
    if (a.frames() != b.frames() || a.sampleRate() != b.sampleRate())
        throw std::runtime_error("'" + reference.string() + "' changed while it was being compared");
    Comparison c;
    c.reference = reference.string();
    c.toleranceDb = toleranceDb;
    constexpr std::size_t kBlock = 65536;
    std::vector<double> x(kBlock), y(kBlock);
    double maxDifference = 0.0, sumOfSquares = 0.0;
    std::int64_t at = 0;
    for (;;) {
        const std::size_t n = a.read(x.data(), kBlock);
        if (n == 0)
            break;
        if (b.read(y.data(), n) != n)
            throw std::runtime_error("'" + reference.string() + "' changed while it was being compared");
        for (std::size_t i = 0; i < n; ++i, ++at) {
            const double d = std::abs(x[i] - y[i]);
            if (d > 0.0 && c.firstDifference < 0) {
                c.firstDifference = at;
                c.renderAtFirst = x[i];
                c.referenceAtFirst = y[i];
            }
            maxDifference = std::max(maxDifference, d);
            sumOfSquares += d * d;
        }
    }
    c.maxDifferenceDb = decibels(maxDifference);
    c.rmsDifferenceDb = at == 0 ? decibels(0.0) : decibels(std::sqrt(sumOfSquares / static_cast<double>(at)));
    return c;
}

} // namespace arco::cli
