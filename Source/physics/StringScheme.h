#pragma once
// The finite-difference scheme of the paper's section "String Model": every coefficient of the
// update, derived from the physical constants of one (possibly stopped) string.

#include "physics/StringTable.h"

namespace arco {

struct StringGeometry {
    OpenString string = kOpenStrings[2];  // A
    int semitones = 0;                    // rigid stop this many semitones above the open string
    double beta = kDefaultBeta;           // bow position / sounding length, in (0, 0.5)
    int gridPoints = kGridPoints;         // N_x, including both fixed ends
    double courant = kCourantNumber;      // lambda = c k / h
};

struct StringScheme {
    // Physical
    double f0;          // Hz, nominal fundamental of the sounding length
    double length;      // m, sounding length (shortened by the stop)
    double impedance;   // N*s/m
    double waveSpeed;   // m/s, c = 2 L f0
    double linearDensity; // kg/m, rho A = Z / c
    double tension;     // N, rho A c^2
    double sigma0;      // 1/s
    double sigma1;      // m^2/s
    // Discrete
    int intervals;      // N = N_x - 1
    int bowNode;        // l_B, grid point nearest beta L
    double sampleRate;  // Hz
    double k;           // s
    double h;           // m
    double lambda;      // Courant number
    double gamma;       // 1 / (1 + sigma0 k)
    double mu;          // 2 sigma1 k / h^2
    // Update u^{n+1}_l = cU u_l + cUn (u_{l-1}+u_{l+1}) + cP u^{n-1}_l + cPn (u^{n-1}_{l-1}+u^{n-1}_{l+1})
    double cU, cUn, cP, cPn;
    double forceGain;   // Gamma k^2 / (rho A h): displacement per newton of bow force at l_B
    double aPerNewton;  // Gamma k / (2 rho A h) = Gamma lambda / (2 Z): implicit coefficient per N
};

// Throws std::invalid_argument naming the bad value (beta outside (0, 0.5), too few grid points,
// a Courant number outside (0, 1], a bow node that falls on a fixed end).
StringScheme makeStringScheme(const StringGeometry& geometry);

// The frequency and quality factor of mode m of the discrete scheme, from the roots of its
// per-mode recurrence (the "analytic eigenvalue" the free-vibration test compares against).
struct SchemeMode {
    double frequency;  // Hz
    double q;          // pi f / decay rate
};
SchemeMode schemeMode(const StringScheme& scheme, int m);

} // namespace arco
