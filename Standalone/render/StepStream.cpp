#include "render/StepStream.h"

#include <cmath>
#include <limits>
#include <string>

#include "io/CsvWriter.h"

namespace arco::cli {

namespace {

constexpr const char* kStringNames[] = {"G", "D", "A", "E"};

} // namespace

void SummaryAccumulator::add(const StepReport& r)
{
    if (r.string < 0 || r.string >= kStringCount || !bowedStep(r))
        return;
    const auto s = static_cast<std::size_t>(r.string);
    ++bowed_[s];
    eta_[s] += r.stickFraction;
    helmholtz_[s] += r.regime == Regime::Helmholtz ? 1.0 : 0.0;
    // A prominence of exactly 0 is the instrument saying it has not measured one (no frame yet).
    if (std::isfinite(r.cepstralPeakProminence) && r.cepstralPeakProminence != 0.0) {
        cpp_ += r.cepstralPeakProminence;
        ++cppCount_;
    }
}

RenderSummary SummaryAccumulator::summary() const
{
    RenderSummary summary;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t k = 0; k < summary.strings.size(); ++k) {
        StringSummary& s = summary.strings[k];
        s.bowedSteps = bowed_[k];
        s.meanStickFraction = bowed_[k] ? eta_[k] / static_cast<double>(bowed_[k]) : nan;
        s.helmholtzShare = bowed_[k] ? helmholtz_[k] / static_cast<double>(bowed_[k]) : nan;
    }
    summary.meanCepstralPeakProminence = cppCount_ ? cpp_ / static_cast<double>(cppCount_) : nan;
    return summary;
}

void StepStream::add(const StepReport& step)
{
    ++count_;
    summary_.add(step);
    if (meters_)
        meters_->textRow(meterRow(step));
    if (keep_ && step.string >= 0 && step.string < kStringCount) {
        std::size_t& seen = seen_[static_cast<std::size_t>(step.string)];
        if (seen++ % stride_ == 0)
            figure_.push_back(step);
        if (figure_.size() >= 2 * kFigureSteps)
            thin();
    }
}

void StepStream::thin()
{
    // Every other kept report of each string goes, and from now on every (2k)-th is kept.
    std::array<std::size_t, kStringCount> index{};
    std::size_t kept = 0;
    for (const StepReport& r : figure_)
        if (index[static_cast<std::size_t>(r.string)]++ % 2 == 0)
            figure_[kept++] = r;
    figure_.resize(kept);
    stride_ *= 2;
    for (std::size_t& seen : seen_)
        seen = seen % stride_ == 0 ? seen : seen + (stride_ - seen % stride_);  // the next kept one is a multiple
}

std::vector<std::string> meterColumns()
{
    return {"time_s", "string", "note", "eta", "regime", "frog_force_N", "bow_speed_m_per_s",
            "stroke_position", "direction", "slip_frequency_Hz", "cpp_Np"};
}

std::vector<std::string> meterRow(const StepReport& r)
{
    return {formatCsvNumber(r.time), kStringNames[r.string & 3], std::to_string(r.note), formatCsvNumber(r.stickFraction),
            std::string(regimeId(r.regime)), formatCsvNumber(r.frogForce), formatCsvNumber(r.bowSpeed),
            formatCsvNumber(r.strokePosition), r.direction > 0 ? "down" : "up", formatCsvNumber(r.slipFrequency),
            formatCsvNumber(r.cepstralPeakProminence)};
}

} // namespace arco::cli
