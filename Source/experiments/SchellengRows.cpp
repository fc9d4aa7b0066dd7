#include "experiments/SchellengRows.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "physics/StringTable.h"

namespace arco {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string fixed(double v, int decimals = 3)
{
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
    return buffer;
}

std::string signedFixed(double v, int decimals = 2)
{
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%+.*f", decimals, v);
    return buffer;
}

ResultRow row(std::string id, std::string quantity, std::string unit, double paper, double measured, std::string note)
{
    ResultRow r{std::move(id), std::move(quantity), std::move(unit), {}, {}, std::move(note)};
    if (std::isfinite(paper))
        r.paper = paper;
    if (std::isfinite(measured))
        r.measured = measured;
    return r;
}

// Table "schelleng": exponent (paper) and its standard error, per string, edge and axis.
struct PaperExponent {
    char string;
    double fmaxBeta, fmaxBetaSe, fminBeta, fminBetaSe, fmaxVb, fmaxVbSe, fminVb, fminVbSe;
};
constexpr std::array<PaperExponent, 4> kPaperExponents{{
    {'G', -1.02, 0.17, -0.83, 0.16, 0.89, 0.05, 0.82, 0.10},
    {'D', -1.17, 0.08, -1.00, 0.18, 0.95, 0.08, 1.14, 0.09},
    {'A', -1.12, 0.12, -1.08, 0.18, 0.99, 0.08, 1.13, 0.03},
    {'E', -0.98, 0.15, -0.60, 0.28, 1.26, 0.15, 1.06, 0.03},
}};
constexpr std::array<double, 4> kPaperMinimumForce{0.996, 0.808, 0.702, 0.570};  // N, G D A E at beta 0.10, 0.30 m/s

void exponentRows(ResultTable& rows, const std::vector<SchellengCell>& cells)
{
    for (const PaperExponent& p : kPaperExponents)
        for (BandEdge edge : {BandEdge::Maximum, BandEdge::Minimum})
            for (CellAxis axis : {CellAxis::Beta, CellAxis::Speed}) {
                const bool max = edge == BandEdge::Maximum, beta = axis == CellAxis::Beta;
                const double paper = max ? (beta ? p.fmaxBeta : p.fmaxVb) : (beta ? p.fminBeta : p.fminVb);
                const double paperSe = max ? (beta ? p.fmaxBetaSe : p.fmaxVbSe) : (beta ? p.fminBetaSe : p.fminVbSe);
                const double predicted = beta ? (max ? -1.0 : -2.0) : 1.0;
                const std::string id = std::string("schelleng.") + p.string + (max ? ".fmax" : ".fmin") + (beta ? ".beta" : ".vb");
                const std::string quantity = std::string(1, p.string) + ": exponent of " + (max ? "F_max" : "F_min") +
                                             " against " + (beta ? "beta (v_b 0.30 m/s)" : "v_b (beta 0.10)");
                int n = 0;
                const LinearFit fit = fitEdgeExponent(cells, p.string, edge, axis, &n);
                if (fit.coefficients.empty()) {
                    rows.push_back(row(id, quantity, "", paper, kNaN,
                                       "only " + std::to_string(n) + " cells with a bounded edge; no fit"));
                    rows.push_back(row(id + ".se", "standard error of that exponent", "", paperSe, kNaN, ""));
                    continue;
                }
                const double e = fit.coefficients[1], se = fit.standardErrors[1];
                rows.push_back(row(id, quantity, "", paper, e,
                                   "+/- " + fixed(se, 2) + " over " + std::to_string(n) + " cells; Schelleng predicts " +
                                       signedFixed(predicted, 0) + ", " + fixed(std::fabs(e - predicted) / se, 1) +
                                       " SE away; paper " + signedFixed(paper) + " +/- " + fixed(paperSe, 2)));
                rows.push_back(row(id + ".se", "standard error of that exponent", "", paperSe, se, ""));
            }
}

const SchellengCell* findCell(const std::vector<SchellengCell>& cells, char string, double beta, double speed)
{
    for (const SchellengCell& c : cells)
        if (c.string == string && !c.heldOut && std::fabs(c.beta - beta) < 1e-12 && std::fabs(c.speed - speed) < 1e-12)
            return &c;
    return nullptr;
}

void crossingRows(ResultTable& rows, const SchellengProtocol& protocol, const std::vector<SchellengCell>& cells)
{
    std::vector<double> all, fast, slow, far;
    const double fastest = *std::max_element(protocol.speeds.begin(), protocol.speeds.end());
    const double slowest = *std::min_element(protocol.speeds.begin(), protocol.speeds.end());
    const double farthest = *std::max_element(protocol.betas.begin(), protocol.betas.end());
    int resolved = 0;
    for (const SchellengCell& c : cells) {
        if (!c.inCross())
            continue;
        const double n = c.band.verdictChanges;
        all.push_back(n);
        resolved += c.band.verdictChanges <= kWellResolvedCrossings;
        if (c.onSpeedAxis && c.speed == fastest)
            fast.push_back(n);
        if (c.onSpeedAxis && c.speed == slowest)
            slow.push_back(n);
        if (c.onBetaAxis && c.beta == farthest)
            far.push_back(n);
    }
    const std::string cellCount = std::to_string(all.size()) + " cells of the cross";
    rows.push_back(row("schelleng.crossings.min", "fewest verdict changes in a cell", "", 2, *std::min_element(all.begin(), all.end()),
                       cellCount + "; a clean band has 2"));
    rows.push_back(row("schelleng.crossings.median", "median verdict changes per cell", "", 4, median(all), cellCount));
    rows.push_back(row("schelleng.crossings.max", "most verdict changes in a cell", "", 16, *std::max_element(all.begin(), all.end()),
                       cellCount));
    rows.push_back(row("schelleng.crossings.vb_fast", "median verdict changes at the fastest bow", "", 2, median(fast),
                       "v_b " + fixed(fastest, 2) + " m/s, four strings"));
    rows.push_back(row("schelleng.crossings.vb_slow", "median verdict changes at the slowest bow", "", 8, median(slow),
                       "v_b " + fixed(slowest, 2) + " m/s, four strings"));
    rows.push_back(row("schelleng.crossings.beta_far", "median verdict changes at the largest beta", "", 7, median(far),
                       "beta " + fixed(farthest, 2) + ", four strings"));
    rows.push_back(row("schelleng.resolved_cells", "cells of the cross with at most 4 verdict changes", "", 33, resolved,
                       "the joint fit and the law use those of them with a bounded lower edge"));
}

std::string drift(const std::vector<EdgePoint>& points, double (*regressor)(const EdgePoint&), double& p)
{
    std::vector<double> x, y;
    const double m = mean([&] {
        std::vector<double> r;
        for (const EdgePoint& e : points)
            r.push_back(logConstant(e));
        return r;
    }());
    for (const EdgePoint& e : points) {
        x.push_back(regressor(e));
        y.push_back(logConstant(e) - m);
    }
    const LinearFit fit = fitOrEmpty([&] { return fitLine(x, y); });
    if (fit.coefficients.empty()) {
        p = kNaN;
        return "no fit: the cells do not vary in it";
    }
    p = studentTwoSidedP(fit.coefficients[1] / fit.standardErrors[1], fit.degreesOfFreedom());
    return "slope of log C on it " + signedFixed(fit.coefficients[1], 3) + " +/- " + fixed(fit.standardErrors[1], 3);
}

// One-way analysis of variance of log C across the strings.
double stringAnovaP(const std::vector<EdgePoint>& points)
{
    std::vector<double> all;
    for (const EdgePoint& e : points)
        all.push_back(logConstant(e));
    const double grand = mean(all);
    double between = 0.0, within = 0.0;
    int groups = 0;
    for (const OpenString& s : kOpenStrings) {
        std::vector<double> g;
        for (const EdgePoint& e : points)
            if (e.string == s.name)
                g.push_back(logConstant(e));
        if (g.empty())
            continue;
        ++groups;
        const double m = mean(g);
        between += static_cast<double>(g.size()) * (m - grand) * (m - grand);
        for (double x : g)
            within += (x - m) * (x - m);
    }
    const int n = static_cast<int>(all.size());
    if (groups < 2 || n <= groups || !(within > 0.0))
        return kNaN;
    const double f = (between / (groups - 1)) / (within / (n - groups));
    return fDistributionUpperTail(f, groups - 1, n - groups);
}

double logImpedance(const EdgePoint& e) { return std::log(e.impedance); }
double logSpeed(const EdgePoint& e) { return std::log(e.speed); }
double logBeta(const EdgePoint& e) { return std::log(e.beta); }

void lawRows(ResultTable& rows, const SchellengProtocol& protocol, const std::vector<SchellengCell>& cells,
             const ZScalingCheck& zScaling)
{
    const std::vector<EdgePoint> resolved = minimumPoints(cells, false, kWellResolvedCrossings);
    if (resolved.size() < 6) {
        rows.push_back(row("schelleng.joint.z", "joint fit: exponent of Z in F_min", "", 1.064, kNaN,
                           "only " + std::to_string(resolved.size()) + " well-resolved cells; no joint fit"));
        return;
    }
    const LinearFit joint = fitOrEmpty([&] { return fitJointPowerLaw(resolved); });
    if (joint.coefficients.empty()) {
        rows.push_back(row("schelleng.joint.z", "joint fit: exponent of Z in F_min", "", 1.064, kNaN,
                           "the " + std::to_string(resolved.size()) + " well-resolved cells do not vary in Z, v_b and beta"));
        return;
    }
    const ConstantLaw law = fitConstantLaw(resolved);
    const std::string over = "over " + std::to_string(resolved.size()) + " well-resolved cells (paper 33)";
    const auto jointRow = [&](const char* id, const char* what, int k, double paper, double paperSe, double predicted,
                              const std::string& extra) {
        const double e = joint.coefficients[static_cast<std::size_t>(k)], se = joint.standardErrors[static_cast<std::size_t>(k)];
        rows.push_back(row(std::string("schelleng.joint.") + id, std::string("joint fit: exponent of ") + what + " in F_min", "",
                           paper, e,
                           "+/- " + fixed(se, 3) + " " + over + "; paper +/- " + fixed(paperSe, 3) + "; Schelleng " +
                               signedFixed(predicted, 0) + " is " + fixed(std::fabs(e - predicted) / se, 1) + " SE away" + extra));
    };
    jointRow("z", "Z", 1, 1.064, 0.073, 2.0,
             ". Not a measurement about strings: Z enters this model only through F_N / Z (docs/scaling.md), so every "
             "force threshold scales exactly as Z^1 and any departure from 1 here is the force grid, fixed in newtons, sampling "
             "that one function at different offsets on each string (" + std::to_string(zScaling.differing) + " of " +
                 std::to_string(zScaling.verdicts) + " verdicts differ when " + zScaling.reference +
                 "'s cross is bowed on the other strings at forces x Z_other / Z_" + zScaling.reference + ")");
    const std::vector<EdgePoint> aligned = minimumPoints(zScaling.alignedCells, false, kWellResolvedCrossings);
    if (aligned.size() >= 6) {
        const LinearFit a = fitOrEmpty([&] { return fitJointPowerLaw(aligned); });
        if (!a.coefficients.empty())
        rows.push_back(row("schelleng.joint.z_aligned", "joint fit on a force grid proportional to Z: exponent of Z", "", kNaN,
                           a.coefficients[1],
                           "+/- " + fixed(a.standardErrors[1], 3) + " over " + std::to_string(aligned.size()) +
                               " well-resolved cells: " + zScaling.reference +
                               "'s cross and the same cells bowed on the other strings at forces x Z_other / Z_" +
                               zScaling.reference + " (measured, not copied). The same model and fit as schelleng.joint.z; "
                               "only the force grid moved with Z, and the exponent is 1"));
    }
    jointRow("vb", "v_b", 2, 1.035, 0.068, 1.0, "");
    jointRow("beta", "beta", 3, -1.009, 0.082, -2.0, "");
    rows.push_back(row("schelleng.joint.r2", "joint fit: R^2 of log F_min", "", 0.950, joint.rSquared(), over));

    // Where in the step the edge sits is a choice the paper leaves open: at the first passing force
    // rather than the geometric midpoint, every lower edge is half a step higher.
    const double halfStep = std::pow(protocol.maxForce / protocol.minForce, 0.5 / (protocol.forces - 1));
    rows.push_back(row("schelleng.C", "C in F_min = C Z v_b / beta", "", 1.112, law.c,
                       "+/- " + fixed(law.standardError, 3) + " (paper +/- 0.017), geometric mean " + over +
                           "; edges at the geometric midpoint of the step, at the first passing force instead C = " +
                           fixed(law.c * halfStep)));
    rows.push_back(row("schelleng.C.se", "standard error of C", "", 0.017, law.standardError, ""));
    rows.push_back(row("schelleng.C.residual_sd", "residual standard deviation of the law", "", 0.084, law.residualSd,
                       "standard deviation of log(F / C Z v_b / beta)"));
    rows.push_back(row("schelleng.C.median_error", "median relative error of the law", "", 0.038, law.medianError, ""));
    const double lawR2 = joint.totalSumOfSquares > 0.0 ? 1.0 - law.residualSumOfSquares / joint.totalSumOfSquares : kNaN;
    rows.push_back(row("schelleng.law.r2", "the law: R^2 of log F_min", "", 0.948, lawR2, "one parameter against four"));
    const NestedFTest f = nestedFTest(joint, law.residualSumOfSquares, 3);
    rows.push_back(row("schelleng.ftest.F", "nested F: integer exponents (1, 1, -1) against three free ones", "", 0.32, f.f,
                       "on " + std::to_string(f.numeratorDof) + " and " + std::to_string(f.denominatorDof) +
                           " degrees of freedom (paper 3 and 29)"));
    rows.push_back(row("schelleng.ftest.p", "p of that F", "", 0.81, f.p, ""));
    const int n = joint.observations;
    rows.push_back(row("schelleng.delta_bic", "BIC of the fit minus BIC of the law", "", 9.4,
                       bayesian(joint.residualSumOfSquares, n, 4) - bayesian(law.residualSumOfSquares, n, 1),
                       "positive favours the one-parameter law; 4 against 1 parameters"));
    rows.push_back(row("schelleng.delta_aic", "AIC of the fit minus AIC of the law", "", 4.9,
                       akaike(joint.residualSumOfSquares, n, 4) - akaike(law.residualSumOfSquares, n, 1), ""));
    double p = 0.0;
    std::string how = drift(resolved, logSpeed, p);
    rows.push_back(row("schelleng.C.drift_vb", "p of a drift of C with v_b", "", 0.81, p, how));
    how = drift(resolved, logBeta, p);
    rows.push_back(row("schelleng.C.drift_beta", "p of a drift of C with beta", "", 0.66, p, how));
    how = drift(resolved, logImpedance, p);
    rows.push_back(row("schelleng.C.drift_z", "p of a drift of C with Z", "", 0.42, p,
                       how + "; by the Z-scaling only the force grid can make one"));
    rows.push_back(row("schelleng.C.anova_strings", "p of an analysis of variance of C across the strings", "", 0.80,
                       stringAnovaP(resolved), "likewise: the strings differ only through F_N / Z"));

    const std::vector<EdgePoint> all = minimumPoints(cells, false, 1 << 30);
    if (all.size() >= 2) {
        const ConstantLaw a = fitConstantLaw(all);
        rows.push_back(row("schelleng.C_all", "C over every cross cell with a lower edge", "", 1.115, a.c,
                           "+/- " + fixed(a.standardError, 3) + " over " + std::to_string(all.size()) +
                               " cells (paper 1.115 +/- 0.022 over 48)"));
        rows.push_back(row("schelleng.C_all.residual_sd", "residual standard deviation over them", "", 0.128, a.residualSd, ""));
        std::vector<double> crossings, errors;
        for (const EdgePoint& e : all) {
            crossings.push_back(e.crossings);
            errors.push_back(std::fabs(std::exp(logConstant(e)) / law.c - 1.0));
        }
        const LinearFit slope = fitOrEmpty([&] { return fitLine(crossings, errors); });
        if (slope.coefficients.empty())
            rows.push_back(row("schelleng.crossings.error_slope", "slope of the law's |relative error| on a cell's crossings",
                               "1/crossing", 0.016, kNaN, "no fit: every cell has the same crossing count"));
        else
            rows.push_back(row("schelleng.crossings.error_slope", "slope of the law's |relative error| on a cell's crossings",
                               "1/crossing", 0.016, slope.coefficients[1],
                               "t = " + signedFixed(slope.coefficients[1] / slope.standardErrors[1]) + " (paper +3.61)"));
    }

    const std::vector<EdgePoint> heldOut = minimumPoints(cells, true, 1 << 30);
    if (heldOut.size() >= 2) {
        const ConstantLaw h = fitConstantLaw(heldOut);
        rows.push_back(row("schelleng.C_heldout", "C refitted on the held-out cells alone", "", 1.099, h.c,
                           "+/- " + fixed(h.standardError, 3) + " over " + std::to_string(heldOut.size()) +
                               " cells with a lower edge (paper 1.099 +/- 0.031 over 64); " +
                               fixed(std::fabs(h.c - law.c) / h.standardError, 2) +
                               " of its SE from the cross's C (paper 0.41)"));
        rows.push_back(row("schelleng.C_heldout.se", "standard error of that C", "", 0.031, h.standardError, ""));
    }
    const std::vector<EdgePoint> heldOutResolved = minimumPoints(cells, true, kWellResolvedCrossings);
    if (heldOutResolved.size() >= 2) {
        const ConstantLaw h = fitConstantLaw(heldOutResolved);
        rows.push_back(row("schelleng.C_heldout_resolved", "C on the well-resolved held-out cells", "", 1.162, h.c,
                           "+/- " + fixed(h.standardError, 3) + " over " + std::to_string(heldOutResolved.size()) +
                               " cells (paper 1.162 +/- 0.014)"));
    }
}

void minimumForceRows(ResultTable& rows, const SchellengProtocol& protocol, const std::vector<SchellengCell>& cells)
{
    std::vector<double> logZ, logF, overZ, overZ2;
    for (std::size_t k = 0; k < kOpenStrings.size(); ++k) {
        const OpenString& s = kOpenStrings[k];
        const SchellengCell* c = findCell(cells, s.name, protocol.referenceBeta, protocol.referenceSpeed);
        double f = kNaN;
        const bool have = c && edgeOf(*c, BandEdge::Minimum, f);
        std::string note = "beta " + fixed(protocol.referenceBeta, 2) + ", v_b " + fixed(protocol.referenceSpeed, 2) + " m/s";
        if (have) {
            note += ", " + std::to_string(c->band.verdictChanges) + " verdict changes; F_min / Z = " + fixed(f / s.impedance);
            logZ.push_back(std::log(s.impedance));
            logF.push_back(std::log(f));
            overZ.push_back(f / s.impedance);
            overZ2.push_back(f / (s.impedance * s.impedance));
        } else {
            note += ": no bounded lower edge";
            f = kNaN;
        }
        rows.push_back(row(std::string("schelleng.fmin.") + s.name, std::string(1, s.name) + ": minimum bow force", "N",
                           kPaperMinimumForce[k], f, note));
    }
    if (logZ.size() >= 3) {
        const LinearFit fit = fitOrEmpty([&] { return fitLine(logZ, logF); });
        if (!fit.coefficients.empty())
            rows.push_back(row("schelleng.fmin.z_exponent", "exponent of Z in those four minima", "", 0.91, fit.coefficients[1],
                           "+/- " + fixed(fit.standardErrors[1], 2) + " (paper +/- 0.13; Schelleng +2); exactly 1 up to the "
                                                                     "force grid, by the Z-scaling"));
        const auto spread = [](const std::vector<double>& v) {
            return *std::max_element(v.begin(), v.end()) / *std::min_element(v.begin(), v.end());
        };
        rows.push_back(row("schelleng.fmin.spread_z2", "max / min of F_min / Z^2 across the strings", "", 1.79, spread(overZ2),
                           "constant under Schelleng's Z^2"));
        rows.push_back(row("schelleng.fmin.spread_z", "max / min of F_min / Z across the strings", "", 1.12, spread(overZ),
                           "constant under Z^1; one force step is 1.072"));
    }
}

} // namespace

ResultTable schellengRows(const SchellengProtocol& protocol, const std::vector<SchellengCell>& cells,
                          const ZScalingCheck& zScaling)
{
    ResultTable rows;
    exponentRows(rows, cells);
    crossingRows(rows, protocol, cells);
    lawRows(rows, protocol, cells, zScaling);
    minimumForceRows(rows, protocol, cells);
    rows.push_back(row(
        "schelleng.z_scaling",
        std::string("verdicts that differ when ") + zScaling.reference +
            "'s cross cells are bowed on the other strings at forces x Z_other / Z_" + zScaling.reference,
        "", kNaN, zScaling.differing,
        "of " + std::to_string(zScaling.verdicts) + " (" + std::to_string(zScaling.cells) +
            " cell scans). What this implies for the impedance exponent, whose cause the paper calls unidentified: Z "
            "enters this model only through the contact coefficient a = Gamma lambda F_N / (2 Z), every other "
            "coefficient being the same on every string (one Q, lambda, N_x and beta), so string S bowed at F is string R "
            "bowed at F Z_R / Z_S, verdict for verdict. Every force threshold is exactly proportional to Z: the exponent "
            "is 1 by construction, not a property of strings, and a four-string fit returns 1 plus the error of a force "
            "grid fixed in newtons (schelleng.joint.z against schelleng.joint.z_aligned). Schelleng's second Z comes "
            "with the bridge resistance, which rigid terminations leave out; only what breaks the scaling (per-string "
            "Q, a bridge admittance, bending stiffness) can make the exponent a measurement (docs/schelleng.md)"));
    return rows;
}

} // namespace arco
