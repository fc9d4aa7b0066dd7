#pragma once
// What a render keeps of its control-step reports, in memory bounded whatever its length: the
// running summary (per-string mean eta, Helmholtz share, mean CPP), the meters CSV written row by
// row as the reports arrive, and for the figure at most 2 * kFigureSteps of them (every k-th report
// of each string; k doubles, and every other kept report goes, each time the figure's share fills
// up). Keeping every report cost 30-55 KB per second of audio, without end.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "instrument/Meters.h"
#include "render/OfflineRender.h"

namespace arco::cli {

class CsvWriter;

// The running sums behind RenderSummary.
class SummaryAccumulator {
public:
    void add(const StepReport& step);
    RenderSummary summary() const;

private:
    std::array<std::size_t, kStringCount> bowed_{};
    std::array<double, kStringCount> eta_{}, helmholtz_{};
    double cpp_ = 0.0;
    std::size_t cppCount_ = 0;
};

class StepStream {
public:
    static constexpr std::size_t kFigureSteps = 40000;

    // `meters` (may be null) gets one row per report; `keepForFigure` keeps a thinned copy.
    StepStream(CsvWriter* meters, bool keepForFigure) : meters_(meters), keep_(keepForFigure) {}

    void add(const StepReport& step);

    std::size_t count() const { return count_; }
    RenderSummary summary() const { return summary_.summary(); }
    const std::vector<StepReport>& figureSteps() const { return figure_; }
    std::size_t figureStride() const { return stride_; }

private:
    void thin();

    CsvWriter* meters_;
    bool keep_;
    std::size_t stride_ = 1;
    std::array<std::size_t, kStringCount> seen_{};
    std::size_t count_ = 0;
    SummaryAccumulator summary_;
    std::vector<StepReport> figure_;
};

// The meters CSV's header, and one report as its row.
std::vector<std::string> meterColumns();
std::vector<std::string> meterRow(const StepReport& step);

} // namespace arco::cli
