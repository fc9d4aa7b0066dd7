#pragma once
// The controller half of the paper's section "Fingered Notes": an open-string controller deployed
// zero-shot at all forty positions, from the four starts, on two arms:
//  - zero-shot: the amplitude target as trained, the fixed displacement A* = v_ref (1 - beta) / f0 of
//    the open string. Displacement under Helmholtz motion scales as 1/f0, so a stopped note looks
//    too quiet by log(f / f_open);
//  - referred: the target referred to the training pitch, A* = v_ref (1 - beta) / f, which is the
//    control loop's default (ControlSettings.h).
// Scored as the paper scores it: only episodes that reached the tip count, and the transfer loss is
// the string's own open pitch minus the mean over its fingered notes.

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "control/BowController.h"
#include "control/Episode.h"
#include "experiments/FingeredPositions.h"
#include "experiments/ResultRow.h"

namespace arco {

enum class TransferArm { ZeroShot, Referred };
inline constexpr std::array<TransferArm, 2> kTransferArms{TransferArm::ZeroShot, TransferArm::Referred};
const char* transferArmId(TransferArm arm);  // "zeroshot", "referred"

// A fresh controller for one string's episodes. Called from worker threads: must be thread-safe.
using StringControllerFactory = std::function<std::unique_ptr<BowController>(int stringIndex)>;

struct TransferEpisode {
    std::size_t position = 0;  // into TransferResult::positions
    EpisodeStart start = EpisodeStart::Band;
    TransferArm arm = TransferArm::ZeroShot;
    double targetAmplitude = 0.0;  // m, the A* the loop used
    EpisodeSummary summary;
};

struct TransferResult {
    std::vector<FingeredPosition> positions;
    std::vector<TransferEpisode> episodes;  // position-major, then arm, then start (kEpisodeStarts)
    std::string controller;                 // what was deployed, for notes and figures
};

// The loop settings of one arm at one position: the paper's defaults, with the amplitude target
// fixed at the open string's on the zero-shot arm.
ControlSettings transferControlSettings(const FingeredPosition& position, TransferArm arm);

// The four starts of the paper's boards: band, cold, hot (high-force corner) and disturbance.
TransferResult runFingeringTransfer(const StringControllerFactory& makeController, const std::string& controllerName,
                                    unsigned threads = 0, const std::function<void(int, int)>& progress = {});

struct PositionScore {
    double helmholtz = 0.0;  // mean percent of steps in Helmholtz over the episodes that reached the tip; NaN if none
    int excluded = 0;        // starts whose stroke never reached the tip
};
// Per position, for one arm.
std::vector<PositionScore> positionScores(const TransferResult& result, TransferArm arm);

// fingering.transfer.<S>.loss.<arm>, fingering.transfer.loss.<arm>[.by_position], fingering.transfer.recovery,
// fingering.transfer.incomplete.<arm>, fingering.transfer.pair.<note>.<arm>.
ResultTable fingeringTransferRows(const TransferResult& result);

} // namespace arco
