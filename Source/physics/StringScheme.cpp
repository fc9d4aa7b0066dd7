#include "physics/StringScheme.h"

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>

namespace arco {

StringScheme makeStringScheme(const StringGeometry& g)
{
    if (!(g.beta > 0.0 && g.beta < 0.5))
        throw std::invalid_argument("beta must lie in (0, 0.5), got " + std::to_string(g.beta));
    if (g.gridPoints < 5 || g.gridPoints > 1024)
        throw std::invalid_argument("grid points must be in 5..1024, got " + std::to_string(g.gridPoints));
    if (!(g.courant > 0.0 && g.courant <= 1.0))
        throw std::invalid_argument("Courant number must be in (0, 1], got " + std::to_string(g.courant));
    if (g.semitones < 0 || g.semitones > 24)
        throw std::invalid_argument("stop must be 0..24 semitones, got " + std::to_string(g.semitones));

    constexpr double pi = std::numbers::pi;
    StringScheme s{};
    // A rigid stop shortens the sounding length at unchanged tension and density, so c and Z are
    // unchanged and f0 rises as 1/length.
    const double pitchRatio = std::exp2(g.semitones / 12.0);
    s.f0 = g.string.f0 * pitchRatio;
    s.length = g.string.length / pitchRatio;
    s.impedance = g.string.impedance;
    s.waveSpeed = 2.0 * s.length * s.f0;
    s.linearDensity = s.impedance / s.waveSpeed;
    s.tension = s.linearDensity * s.waveSpeed * s.waveSpeed;

    // Losses matched to Q on modes 1 and 2 of the continuous string: mode m decays at
    // sigma0 + sigma1 (m pi / L)^2, and Q_m = pi f_m / decay_m.
    const double decay1 = pi * s.f0 / g.string.q1;
    const double decay2 = pi * 2.0 * s.f0 / g.string.q2;
    const double beta1 = pi / s.length;
    s.sigma1 = (decay2 - decay1) / (3.0 * beta1 * beta1);
    s.sigma0 = decay1 - s.sigma1 * beta1 * beta1;

    s.intervals = g.gridPoints - 1;
    s.h = s.length / s.intervals;
    s.lambda = g.courant;
    s.k = s.lambda * s.h / s.waveSpeed;
    s.sampleRate = 1.0 / s.k;
    s.bowNode = static_cast<int>(std::lround(g.beta * s.intervals));
    if (s.bowNode < 1 || s.bowNode >= s.intervals)
        throw std::invalid_argument("beta " + std::to_string(g.beta) + " puts the bow on a fixed end of a " +
                                    std::to_string(g.gridPoints) + "-point grid");

    s.gamma = 1.0 / (1.0 + s.sigma0 * s.k);
    s.mu = 2.0 * s.sigma1 * s.k / (s.h * s.h);
    const double l2 = s.lambda * s.lambda;
    s.cU = s.gamma * (2.0 - 2.0 * l2 - 2.0 * s.mu);
    s.cUn = s.gamma * (l2 + s.mu);
    s.cP = s.gamma * (-(1.0 - s.sigma0 * s.k) + 2.0 * s.mu);
    s.cPn = -s.gamma * s.mu;
    s.forceGain = s.gamma * s.k * s.k / (s.linearDensity * s.h);
    s.aPerNewton = s.gamma * s.k / (2.0 * s.linearDensity * s.h);
    return s;
}

SchemeMode schemeMode(const StringScheme& s, int m)
{
    // Mode shape sin(m pi l / N) is an eigenvector of delta_xx with eigenvalue -kappa/h^2.
    const double kappa = 4.0 * std::pow(std::sin(m * std::numbers::pi / (2.0 * s.intervals)), 2);
    const double sk = s.sigma0 * s.k;
    // (1 + sk) z^2 - (2 - lambda^2 kappa - mu kappa) z + (1 - sk - mu kappa) = 0
    const double A = 1.0 + sk;
    const double B = -(2.0 - s.lambda * s.lambda * kappa - s.mu * kappa);
    const double C = 1.0 - sk - s.mu * kappa;
    const std::complex<double> disc = std::sqrt(std::complex<double>(B * B - 4.0 * A * C));
    const std::complex<double> z = (-B + disc) / (2.0 * A);
    const double theta = std::abs(std::arg(z));
    const double radius = std::abs(z);
    SchemeMode mode{};
    mode.frequency = theta * s.sampleRate / (2.0 * std::numbers::pi);
    const double decay = -std::log(radius) * s.sampleRate;
    mode.q = std::numbers::pi * mode.frequency / decay;
    return mode;
}

} // namespace arco
