#pragma once
// Which string plays a note: the highest open string at or below its pitch, as a violinist's
// first position would, unless a string is chosen ("sul G"), when that string plays everything at
// or above its open pitch. Returns 0..3 (G D A E), or -1 when no string can play the note.

#include <cmath>

#include "instrument/Parameters.h"
#include "physics/StringTable.h"

namespace arco {

// How MIDI chooses the string. Keyswitches: C1 = auto, C#1 = G, D1 = D, D#1 = A, E1 = E (below the
// violin's range). CC16 over 0..1 steps through the same five choices.
inline constexpr int kKeyswitchFirst = 24;
inline constexpr int kCcStringSelect = 16;
inline bool isStringKeyswitch(int midiNote) { return midiNote >= kKeyswitchFirst && midiNote < kKeyswitchFirst + 5; }
inline double stringChoiceFromKeyswitch(int midiNote) { return midiNote - kKeyswitchFirst; }
inline double stringChoiceFromCc(double value) { return std::round(value * 4.0); }

inline int assignString(int midiNote, StringChoice choice)
{
    if (choice != StringChoice::Auto) {
        const int forced = static_cast<int>(choice) - 1;
        return midiNote >= kOpenStrings[static_cast<std::size_t>(forced)].midiNote ? forced : -1;
    }
    for (int k = static_cast<int>(kOpenStrings.size()) - 1; k >= 0; --k)
        if (midiNote >= kOpenStrings[static_cast<std::size_t>(k)].midiNote)
            return k;
    return -1;
}

} // namespace arco
