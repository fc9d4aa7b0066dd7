// The batched engine against the scalar one: eight lanes must reproduce eight BowedStrings bit
// for bit, with the AVX-512 kernel (where the CPU has it) and with the scalar one, and
// measureSteadyStates must reproduce measureSteadyState cell by cell.

#include <catch2/catch.hpp>

#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "simulation/BatchSteadyState.h"
#include "physics/BowedStringBatch.h"

using namespace arco;

namespace {

using LaneValues = BowedStringBatch::LaneValues;
constexpr int kLanes = BowedStringBatch::kLanes;

bool sameBits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

// BowedString is held by pointer: its grid pointers point into itself, so a copy is not a string.
using ScalarStrings = std::vector<std::unique_ptr<BowedString>>;

ScalarStrings makeStrings(const BowedStringSetup& setup)
{
    ScalarStrings strings;
    for (int j = 0; j < kLanes; ++j)
        strings.push_back(std::make_unique<BowedString>(setup));
    return strings;
}

// Steps a batch and eight scalar strings with the same inputs; returns the number of samples at
// which some lane differed in any bit of any output (and reports the first).
int countMismatches(BowedStringBatch& batch, ScalarStrings& strings, const LaneValues& force,
                    const LaneValues& speed, int samples)
{
    batch.setForces(force);
    int mismatches = 0;
    BatchSample out;
    for (int i = 0; i < samples; ++i) {
        batch.step(speed, out);
        bool same = true;
        for (int j = 0; j < kLanes; ++j) {
            const StringSample s = strings[static_cast<std::size_t>(j)]->step(force[j], speed[j]);
            const bool laneSame = sameBits(s.relativeVelocity, out.relativeVelocity[j]) &&
                                  sameBits(s.bowDisplacement, out.bowDisplacement[j]) &&
                                  sameBits(s.bridgeForce, out.bridgeForce[j]) && s.phase == out.phase[j];
            if (!laneSame && mismatches == 0 && same) {
                UNSCOPED_INFO("first mismatch: sample " << i << " lane " << j << " v_rel " << s.relativeVelocity
                                                        << " vs " << out.relativeVelocity[j]);
            }
            same = same && laneSame;
        }
        mismatches += same ? 0 : 1;
    }
    return mismatches;
}

bool sameOrBothNaN(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

// Every kernel this CPU runs: the scalar one always, AVX-512 where available.
std::vector<BatchKernel> kernelsToCompare()
{
    std::vector<BatchKernel> kernels{BatchKernel::Scalar};
    if (BowedStringBatch::avx512Available())
        kernels.push_back(BatchKernel::Avx512);
    else
        WARN("this CPU has no AVX-512: only the scalar batch kernel is compared");
    return kernels;
}

} // namespace

TEST_CASE("the batch runs the AVX-512 kernel exactly where /proc/cpuinfo lists AVX-512", "[batch]")
{
    std::ifstream cpuinfo("/proc/cpuinfo");
    std::string line;
    std::set<std::string> flags;
    while (std::getline(cpuinfo, line))
        if (line.rfind("flags", 0) == 0) {
            std::istringstream words(line.substr(line.find(':') + 1));
            for (std::string flag; words >> flag;)
                flags.insert(flag);
            break;
        }
    if (flags.empty()) {
        WARN("no /proc/cpuinfo flags: detection not cross-checked");
        return;
    }
    const bool listed = flags.count("avx512f") && flags.count("avx512dq") && flags.count("avx512vl") &&
                        flags.count("avx512bw");
    CHECK(BowedStringBatch::avx512Available() == listed);
    const BowedStringBatch automatic(BowedStringSetup{});
    CHECK(automatic.kernel() == (listed ? BatchKernel::Avx512 : BatchKernel::Scalar));
    CHECK(BowedStringBatch(BowedStringSetup{}, BatchKernel::Scalar).kernel() == BatchKernel::Scalar);
    if (!listed)
        CHECK_THROWS_AS(BowedStringBatch(BowedStringSetup{}, BatchKernel::Avx512), std::invalid_argument);
}

TEST_CASE("batch lanes are bit-identical to scalar strings", "[batch]")
{
    BowedStringSetup setup;  // A string, beta = 0.1
    // 0.01 N must be a single-root lane (the fold-free bracket [min(0, v*), max(0, v*)]).
    ContactSolver probe(FrictionCurve(setup.friction, setup.frictionScale), setup.solver);
    probe.setCoefficient(makeStringScheme(setup.geometry).aPerNewton * 0.01);
    REQUIRE_FALSE(probe.folds().multipleRoots);

    for (const BatchKernel kernel : kernelsToCompare()) {
        INFO("kernel " << batchKernelName(kernel));
        const auto batch = std::make_unique<BowedStringBatch>(setup, kernel);
        REQUIRE(batch->kernel() == kernel);
        ScalarStrings strings = makeStrings(setup);

        const LaneValues force{0.0, 0.01, 0.3, 0.8, 1.2, 2.0, 3.0, 4.0};
        const LaneValues speed{0.3, 0.05, 0.1, 0.2, 0.4, 0.0, -0.25, 0.3};
        CHECK(countMismatches(*batch, strings, force, speed, 20000) == 0);

        // New forces and speeds mid-note: branch changes, re-seeding and a lane dropping to 0 N.
        const LaneValues force2{1.5, 0.0, 4.0, 0.01, 0.5, 2.5, 1.0, 0.3};
        const LaneValues speed2{-0.1, 0.3, 0.05, 0.4, 0.0, 0.2, 0.35, -0.4};
        CHECK(countMismatches(*batch, strings, force2, speed2, 10000) == 0);
        // The comparison covered the bisection fallback, not only Halley steps.
        std::uint64_t bisections = 0;
        for (const auto& s : strings)
            bisections += s->counters().bisections;
        CHECK(bisections > 0);

        // reset() is BowedString::reset for every lane, whichever comes first of it and new forces:
        // the fold history starts again from the forces the next step applies.
        batch->reset();
        for (auto& s : strings)
            s->reset();
        CHECK(countMismatches(*batch, strings, force, speed, 3000) == 0);
        batch->setForces(force2);
        batch->reset();
        for (auto& s : strings)
            s->reset();
        CHECK(countMismatches(*batch, strings, force, speed, 3000) == 0);
    }
}

TEST_CASE("batch lanes match scalar strings with the tolerance phase rule and another geometry", "[batch]")
{
    BowedStringSetup setup;
    setup.geometry.string = openString("E");
    setup.geometry.semitones = 5;
    setup.geometry.beta = 0.13;
    setup.frictionScale = 0.8;
    setup.solver.phaseRule = PhaseRule::Tolerance;
    for (const BatchKernel kernel : kernelsToCompare()) {
        INFO("kernel " << batchKernelName(kernel));
        const auto batch = std::make_unique<BowedStringBatch>(setup, kernel);
        ScalarStrings strings = makeStrings(setup);
        const LaneValues force{0.2, 0.6, 1.0, 1.5, 2.0, 0.0, 3.5, 0.05};
        const LaneValues speed{0.1, 0.2, 0.3, 0.15, -0.3, 0.2, 0.25, 0.02};
        CHECK(countMismatches(*batch, strings, force, speed, 12000) == 0);
    }
}

TEST_CASE("batch lanes match scalar strings when the iteration cap binds", "[batch]")
{
    BowedStringSetup setup;
    setup.solver.maxIterations = 2;  // most slip onsets need more: capped lanes stop mid-bracket
    for (const BatchKernel kernel : kernelsToCompare()) {
        INFO("kernel " << batchKernelName(kernel));
        const auto batch = std::make_unique<BowedStringBatch>(setup, kernel);
        ScalarStrings strings = makeStrings(setup);
        const LaneValues force{0.4, 0.9, 1.4, 1.9, 2.4, 2.9, 3.4, 3.9};
        const LaneValues speed{0.35, 0.3, 0.25, 0.2, 0.15, 0.1, 0.05, -0.2};
        CHECK(countMismatches(*batch, strings, force, speed, 8000) == 0);
        std::uint64_t capped = 0;
        for (const auto& s : strings)
            capped += s->counters().capped;
        CHECK(capped > 0);  // the test is only worth its name if the cap was reached
    }
}

TEST_CASE("batch lanes match scalar strings while every lane's force changes every sample", "[batch]")
{
    // A new force every sample: the scalar strings find the folds through their table, the batch
    // locates them for every lane at every change; the roots must agree bit for bit.
    BowedStringSetup setup;
    for (const BatchKernel kernel : kernelsToCompare()) {
        INFO("kernel " << batchKernelName(kernel));
        const auto batch = std::make_unique<BowedStringBatch>(setup, kernel);
        ScalarStrings strings = makeStrings(setup);
        const LaneValues speed{0.3, 0.2, 0.1, 0.4, 0.25, 0.15, 0.35, 0.05};
        BatchSample out;
        int mismatches = 0;
        for (int i = 0; i < 6000; ++i) {
            LaneValues force;
            for (int j = 0; j < kLanes; ++j)
                force[j] = 0.2 * (j + 1) + 1e-4 * i * (j % 2 == 0 ? 1.0 : -0.1);
            batch->setForces(force);
            batch->step(speed, out);
            for (int j = 0; j < kLanes; ++j) {
                const StringSample s = strings[static_cast<std::size_t>(j)]->step(force[j], speed[j]);
                mismatches += !sameBits(s.relativeVelocity, out.relativeVelocity[j]) ||
                              !sameBits(s.bridgeForce, out.bridgeForce[j]) || s.phase != out.phase[j];
            }
        }
        CHECK(mismatches == 0);
    }
}

TEST_CASE("measureSteadyStates equals measureSteadyState cell by cell", "[batch]")
{
    BowedStringSetup setup;
    const AnalysisWindow window{AnalysisWindow::Unit::Periods, 60.0, 30.0};
    std::vector<HeldBowing> bowings;
    for (int i = 0; i < 11; ++i) {  // not a multiple of eight: the last block is padded
        HeldBowing b;
        b.force = 0.1 + 0.35 * i;
        b.speed = 0.05 + 0.03 * ((i * 7) % 11);
        bowings.push_back(b);
    }
    const StickTolerance tolerance{StickTolerance::Mode::ProportionalToBowSpeed};
    // One thread: its batch runs the second block after the first, so a lane's forces change
    // between blocks; two threads: each batch runs one block from new.
    const unsigned threads = GENERATE(1u, 2u);
    INFO(threads << " threads");
    std::atomic<std::size_t> done{0};
    const std::vector<SteadyState> batched =
        measureSteadyStates(setup, bowings, window, tolerance, {}, threads, [&](std::size_t n) { done += n; });
    REQUIRE(batched.size() == bowings.size());
    CHECK(done == bowings.size());
    for (std::size_t i = 0; i < bowings.size(); ++i) {
        const SteadyState scalar = measureSteadyState(setup, bowings[i], window, tolerance);
        const StickSlipMetrics& a = scalar.metrics;
        const StickSlipMetrics& b = batched[i].metrics;
        INFO("cell " << i << ": F = " << bowings[i].force << " N, v = " << bowings[i].speed << " m/s");
        CHECK(batched[i].settleSamples == scalar.settleSamples);
        CHECK(batched[i].windowSamples == scalar.windowSamples);
        CHECK(batched[i].tolerance == scalar.tolerance);
        CHECK(b.stickFraction == a.stickFraction);
        CHECK(b.regime == a.regime);
        CHECK(b.slipOnsets == a.slipOnsets);
        // Bit-identical traces give identical metrics: no tolerance needed, not even on frequencies.
        CHECK(sameOrBothNaN(b.slipFrequency, a.slipFrequency));
        CHECK(sameOrBothNaN(b.jitter, a.jitter));
        CHECK(b.slipsPerPeriod == a.slipsPerPeriod);
        CHECK(b.displacementPeakToPeak == a.displacementPeakToPeak);
        CHECK(b.windowSeconds == a.windowSeconds);
    }
}

TEST_CASE("batch outputs stay finite over forces 0-10 N and speeds 0-1 m/s", "[batch]")
{
    BowedStringSetup setup;
    const auto batch = std::make_unique<BowedStringBatch>(setup);  // the automatic kernel
    const LaneValues force{0.0, 0.5, 1.5, 3.0, 5.0, 7.0, 9.0, 10.0};
    const LaneValues speeds[2] = {{0.0, 0.15, 0.3, 0.45, 0.6, 0.75, 0.9, 1.0}, {1.0, 0.9, 0.75, 0.6, 0.45, 0.3, 0.15, 0.0}};
    for (const LaneValues& speed : speeds) {
        batch->reset();
        batch->setForces(force);
        BatchSample out;
        bool finite = true;
        for (int i = 0; i < 20000; ++i) {
            batch->step(speed, out);
            for (int j = 0; j < kLanes; ++j)
                finite = finite && std::isfinite(out.relativeVelocity[j]) && std::isfinite(out.bowDisplacement[j]) &&
                         std::isfinite(out.bridgeForce[j]);
        }
        CHECK(finite);
    }
}

TEST_CASE("batch rejects invalid inputs", "[batch]")
{
    BowedStringSetup explicitSetup;
    explicitSetup.contact = ContactMode::Explicit;
    CHECK_THROWS_AS(std::make_unique<BowedStringBatch>(explicitSetup), std::invalid_argument);

    BowedStringSetup setup;
    const auto batch = std::make_unique<BowedStringBatch>(setup);
    CHECK_THROWS_AS(batch->setForces({1.0, -0.1, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0}), std::invalid_argument);
    CHECK_THROWS_AS(batch->setForces({1.0, 1.0, NAN, 1.0, 1.0, 1.0, 1.0, 1.0}), std::invalid_argument);
    CHECK_THROWS_AS(batch->setForces({1.0, 1.0, 1.0, INFINITY, 1.0, 1.0, 1.0, 1.0}), std::invalid_argument);

    const AnalysisWindow window{AnalysisWindow::Unit::Periods, 10.0, 5.0};
    auto rejects = [&](auto change) {
        std::vector<HeldBowing> bowings(3);
        change(bowings[1]);
        CHECK_THROWS_AS(measureSteadyStates(setup, bowings, window), std::invalid_argument);
    };
    rejects([](HeldBowing& b) { b.atFrog = true; });
    rejects([](HeldBowing& b) { b.onset.kind = BowOnset::Kind::Ramp; });
    rejects([](HeldBowing& b) { b.force = -1.0; });
    rejects([](HeldBowing& b) { b.force = NAN; });
    rejects([](HeldBowing& b) { b.speed = NAN; });
    CHECK_THROWS_AS(measureSteadyStates(explicitSetup, std::vector<HeldBowing>(2), window), std::invalid_argument);
    CHECK_THROWS_AS(measureSteadyStates(setup, std::vector<HeldBowing>(2), {AnalysisWindow::Unit::Periods, 10.0, 0.0}),
                    std::invalid_argument);
    CHECK(measureSteadyStates(setup, {}, window).empty());
}
