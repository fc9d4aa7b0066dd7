#pragma once
// The architectures at other sizes: widened to a parameter budget (the paper's capacity ladder,
// Table "ladder") and/or built for fewer inputs (the feature ablation). makeModel(Architecture) is
// the paper's board at 1362-1410 parameters; this is the same code at another width.
//
// What "width" means, per architecture (the one number the ladder turns; everything else stays):
//   mlp             the hidden width of both layers (7 -> w -> w -> 2):       w^2 + (i + 4) w + 2
//   gru             the number of units:                                    3 n^2 + (3 i + 8) n + 2
//   mingru[2|3]     the units of every layer (layers fixed):   sum_l 2 (i_l w + w) + 2 w + 2
//   ssm             the encoder width E, heads K = 2 and state width S = 12 fixed (Mamba's
//                   convention: the model width grows, d_state stays):
//                                                   (i + 3 + 2 K + 2 K S) E + 3 K + 3 K S + 2
// where i is the number of inputs (7 for the full z). The counts are exact (parameterCount()).

#include <memory>
#include <string>

#include "learning/Architecture.h"
#include "learning/SequenceModel.h"

namespace arco {

struct ModelShape {
    Architecture architecture = Architecture::Mlp;
    int width = 0;               // 0: the paper's width for the architecture (paperWidth)
    int inputs = kModelInputs;   // columns of z the model reads
};

// 32 (mlp), 17 (gru), 76, 22, 16 (mingru, mingru2, mingru3), 21 (ssm encoder).
int paperWidth(Architecture architecture);

// The exact parameter count of the shape, from the formulas above (no model is built).
long parameterCount(const ModelShape& shape);

// The model; throws std::invalid_argument for a width or input count below 1.
std::unique_ptr<SequenceModel> makeModel(const ModelShape& shape);

// The shape whose parameter count is nearest `budget` (the smaller width on a tie), for `inputs`.
ModelShape shapeForBudget(Architecture architecture, long budget, int inputs = kModelInputs);

// "7-50-50-2", "27 units", "3 x 22 units", "encoder 47, 2 heads x 12 states".
std::string describeShape(const ModelShape& shape);

} // namespace arco
