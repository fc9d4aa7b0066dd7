#pragma once
// What the renderer and the live player play: instrument events at host sample times, from a MIDI
// file or a score. The timeline itself and its player are the instrument's
// (instrument/TimelinePlayer.h); reading one from a file is the command line's.

#include "instrument/TimelinePlayer.h"

namespace arco::cli {

struct MidiFile;

using arco::eventsInBlock;
using arco::TimedEvent;

// The command line's name for the instrument's timeline (io/ScoreFile.h declares it ahead).
struct Timeline : arco::Timeline {};

// Every channel-voice message the instrument understands (all channels merged), through the
// file's tempo map, at round(seconds * sampleRate).
Timeline timelineFromMidi(const MidiFile& file, double sampleRate);

} // namespace arco::cli
