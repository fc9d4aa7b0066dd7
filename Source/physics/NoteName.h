#pragma once
// Note names as musicians write them ("A4", "C#5", "Bb3"), as MIDI numbers.

#include <string_view>

namespace arco {

// The MIDI number of a note name ("A4" -> 69, "C#5" -> 73, "Bb3" -> 58), in any octave. Throws
// std::invalid_argument for a malformed name.
int noteNumberFromName(std::string_view noteName);

} // namespace arco
