#include "physics/StringTable.h"
#include "physics/NoteName.h"

#include <cctype>
#include <stdexcept>
#include <string>

namespace arco {

const OpenString& openString(std::string_view name)
{
    if (name.size() == 1) {
        const char upper = static_cast<char>(std::toupper(static_cast<unsigned char>(name[0])));
        for (const auto& s : kOpenStrings)
            if (s.name == upper)
                return s;
    }
    throw std::invalid_argument("unknown string '" + std::string(name) + "' (expected G, D, A or E)");
}

int noteNumberFromName(std::string_view noteName)
{
    const std::string original(noteName);
    if (noteName.empty())
        throw std::invalid_argument("empty note name");
    static constexpr int kPitchClass[7] = {9, 11, 0, 2, 4, 5, 7}; // A B C D E F G
    const char letter = static_cast<char>(std::toupper(static_cast<unsigned char>(noteName[0])));
    if (letter < 'A' || letter > 'G')
        throw std::invalid_argument("bad note name '" + original + "' (expected e.g. C5, F#5, Bb4)");
    int pitchClass = kPitchClass[letter - 'A'];
    noteName.remove_prefix(1);
    while (!noteName.empty() && (noteName[0] == '#' || noteName[0] == 'b')) {
        pitchClass += noteName[0] == '#' ? 1 : -1;
        noteName.remove_prefix(1);
    }
    if (noteName.empty())
        throw std::invalid_argument("note name '" + original + "' has no octave (expected e.g. C5)");
    int octave = 0;
    bool negative = false;
    if (noteName[0] == '-') {
        negative = true;
        noteName.remove_prefix(1);
    }
    if (noteName.empty() || noteName.size() > 2)
        throw std::invalid_argument("bad octave in note name '" + original + "'");
    for (char c : noteName) {
        if (!std::isdigit(static_cast<unsigned char>(c)))
            throw std::invalid_argument("bad octave in note name '" + original + "'");
        octave = octave * 10 + (c - '0');
    }
    if (negative)
        octave = -octave;
    return (octave + 1) * 12 + pitchClass;
}

int semitonesAbove(const OpenString& string, std::string_view noteName)
{
    const int semitones = noteNumberFromName(noteName) - string.midiNote;
    if (semitones < 0)
        throw std::invalid_argument("note '" + std::string(noteName) + "' is below the open " +
                                    std::string(1, string.name) + " string (" + std::string(string.note) + ")");
    if (semitones > 24)
        throw std::invalid_argument("note '" + std::string(noteName) + "' is more than two octaves above the open " +
                                    std::string(1, string.name) + " string");
    return semitones;
}

} // namespace arco
