#pragma once
// A note as a listener judges it, from the pitch track (diagnostics/PitchTracker.h): where it
// sounds against its target, how much of its steady part is periodic, and how long its attack
// takes to settle.
//
//   steady pitch     the median f0 of the periodic frames in [steadyFrom, steadyTo] (all frames
//                    there when none is periodic); cents = 1200 log2(f0 / target)
//   spread           the 10th to 90th percentile range of those frames' cents
//   periodic share   periodic frames / voiced frames in [steadyFrom, steadyTo]
//   settled frame    periodic, and within settleCents (15 c) of the steady pitch
//   settling time    from the onset to the first frame from which every frame up to steadyTo
//                    is settled: the moment the note stops changing and stays clean. NaN when
//                    the last frame is not settled.

#include <span>

#include "diagnostics/PitchTracker.h"

namespace arco {

struct NoteWindow {
    double onset = 0.0;      // s, the note-on
    double steadyFrom = 0.0; // s
    double steadyTo = 0.0;   // s
    double targetHz = 440.0;
    double settleCents = 15.0;
};

struct NoteMeasure {
    double f0 = 0.0;               // Hz, steady pitch; NaN when no voiced frame
    double cents = 0.0;            // steady pitch against the target
    double spreadCents = 0.0;      // 10-90 % range of the frames' cents
    double periodicShare = 0.0;    // of the steady frames
    double settlingSeconds = 0.0;  // from the onset; NaN if it never settles
    int frames = 0;                // voiced frames in the steady window
};

// Throws std::invalid_argument for a window with steadyTo <= steadyFrom or a non-positive target.
NoteMeasure measureNote(std::span<const PitchFrame> frames, const NoteWindow& window);

// Cents of f against a reference frequency.
double centsBetween(double f, double reference);
// 12-TET: the frequency of a MIDI note with A4 (69) at `a4` Hz.
double equalTemperedHz(double midiNote, double a4 = 440.0);

} // namespace arco
