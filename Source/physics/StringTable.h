#pragma once
// The one table of violin string constants, with their sources, used everywhere in Arco.

#include <array>
#include <string_view>

namespace arco {

struct OpenString {
    char name;                // 'G', 'D', 'A' or 'E'
    std::string_view note;    // scientific pitch of the open string
    int midiNote;             // MIDI number of the open string
    double f0;                // Hz, nominal fundamental
    double impedance;         // Z = rho*A*c, N*s/m
    double length;            // m, sounding length of the open string
    double q1;                // quality factor of mode 1
    double q2;                // quality factor of mode 2
    double forceFloor;        // N, lowest frog force the control box allows on this string
};

// Paper, Table "params" and section "Parameters and Validation":
//  - L = 0.33 m for all four strings (violin, Cremer 1984).
//  - Z on A = 0.2001 N*s/m (0.2 quoted for a typical violin string, Pickering 1992); G, D and E
//    impedances as listed in the paper's Table "schelleng".
//  - Q = 900 on modes 1 and 2 of every string (monochord decay, Bavu et al. 2005); the paper notes
//    that one Q for all four strings is an assumption, not a measurement.
//  - Force floor 0.40 N on G and 0.05 N on the other three (the command box).
inline constexpr std::array<OpenString, 4> kOpenStrings{{
    {'G', "G3", 55, 196.0, 0.3178, 0.33, 900.0, 900.0, 0.40},
    {'D', "D4", 62, 294.0, 0.2490, 0.33, 900.0, 900.0, 0.05},
    {'A', "A4", 69, 440.0, 0.2001, 0.33, 900.0, 900.0, 0.05},
    {'E', "E5", 76, 660.0, 0.1795, 0.33, 900.0, 900.0, 0.05},
}};

// Grid and time step: 51 points and a Courant number of 11/12 (0.9167), which puts the A string at
// exactly 48 kHz. The sample rate scales with the fundamental so lambda is the same on every string.
inline constexpr int kGridPoints = 51;
inline constexpr double kCourantNumber = 11.0 / 12.0;
inline constexpr double kBowLength = 0.65;   // m, L_bow
inline constexpr double kDefaultBeta = 0.1;  // bow position as a fraction of the sounding length

// Looks a string up by name (case-insensitive 'G', 'D', 'A', 'E'). Throws std::invalid_argument
// naming the bad value.
const OpenString& openString(std::string_view name);

// Semitones above the open string for a note name such as "C5", "F#5" or "Bb4". Throws
// std::invalid_argument for a malformed name or a note below the open string.
int semitonesAbove(const OpenString& string, std::string_view noteName);

} // namespace arco
