#include "experiments/FingeredPositions.h"

namespace arco {

int highestStop(int stringIndex)
{
    // The paper: each string up to the next string's open pitch; E, with none above, to G6.
    return stringIndex + 1 < static_cast<int>(kOpenStrings.size())
               ? kOpenStrings[static_cast<std::size_t>(stringIndex) + 1].midiNote -
                     kOpenStrings[static_cast<std::size_t>(stringIndex)].midiNote
               : 15;
}

std::string chromaticNoteName(const OpenString& string, int semitones)
{
    static const char* const kNames[12] = {"C", "C#", "D", "D#", "E", "F", "F#", "G", "G#", "A", "A#", "B"};
    const int midi = string.midiNote + semitones;
    return std::string(kNames[midi % 12]) + std::to_string(midi / 12 - 1);
}

std::vector<FingeredPosition> fingeredPositions()
{
    std::vector<FingeredPosition> positions;
    for (int s = 0; s < static_cast<int>(kOpenStrings.size()); ++s)
        for (int k = 0; k <= highestStop(s); ++k)
            positions.push_back({s, k, chromaticNoteName(kOpenStrings[static_cast<std::size_t>(s)], k)});
    return positions;
}

} // namespace arco
