#pragma once
// The forty chromatic positions of the paper's section "Fingered Notes": each string from its own
// open pitch up to the next string's open pitch (seven semitones), and E, which has no string above
// it, fifteen semitones up to G6. D4, A4 and E5 therefore appear twice, open and stopped on the
// string below. Four positions are open, thirty-six stopped.

#include <string>
#include <vector>

#include "physics/StringTable.h"

namespace arco {

struct FingeredPosition {
    int stringIndex = 0;   // into kOpenStrings
    int semitones = 0;     // rigid stop above the open string; 0 is the open string
    std::string note;      // scientific pitch with sharps, "G3", "C#4", ...
    bool open() const { return semitones == 0; }
    const OpenString& string() const { return kOpenStrings[static_cast<std::size_t>(stringIndex)]; }
};

// The highest stop on each string: seven semitones on G, D and A, fifteen on E (to G6).
int highestStop(int stringIndex);

// G3 .. G6 in string order (G, D, A, E), each string from its open pitch upward.
std::vector<FingeredPosition> fingeredPositions();

// "G3", "C#4", ...: the note `semitones` above the open string, named with sharps.
std::string chromaticNoteName(const OpenString& string, int semitones);

} // namespace arco
