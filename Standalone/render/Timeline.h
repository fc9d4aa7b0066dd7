#pragma once
// What the renderer and the live player play: instrument events at host sample times, from a MIDI
// file or a score, and a score's ramps, whose steps are generated as playing reaches them (never
// expanded into a list: instrument/RampSteps.h). The timeline itself and its player are the
// instrument's (instrument/TimelinePlayer.h); reading one from a file is the command line's.

#include "instrument/TimelinePlayer.h"

namespace arco::cli {

struct MidiFile;

using arco::allEvents;
using arco::EventKey;
using arco::RampCursor;
using arco::TimedEvent;
using arco::TimelineCursor;
using arco::TimelineRamp;

// The command line's name for the instrument's timeline (io/ScoreFile.h declares it ahead).
struct Timeline : arco::Timeline {};

// Every channel-voice message the instrument understands (all channels merged), through the
// file's tempo map, at round(seconds * sampleRate). Throws std::invalid_argument when a time would
// not fit a sample count (callers bound the file's length first: RenderJob.h).
Timeline timelineFromMidi(const MidiFile& file, double sampleRate);

} // namespace arco::cli
