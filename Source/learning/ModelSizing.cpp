// Widths other than the paper's, for the capacity ladder and the feature ablation (see the header
// for what each architecture's width is and its parameter count).

#include "learning/models/EigenWarnings.h"  // first: it must precede Eigen

#include "learning/ModelSizing.h"

#include <cstdlib>
#include <stdexcept>

#include "learning/models/Gru.h"
#include "learning/models/MinGru.h"
#include "learning/models/Mlp.h"
#include "learning/models/Ssm.h"

namespace arco {

namespace {

int minGruLayers(Architecture a) { return a == Architecture::MinGru3 ? 3 : a == Architecture::MinGru2 ? 2 : 1; }

int widthOf(const ModelShape& s) { return s.width == 0 ? paperWidth(s.architecture) : s.width; }

// No width needs to be larger to reach any budget the ladder uses; the search stops here.
constexpr int kMaxWidth = 4096;

} // namespace

int paperWidth(Architecture a)
{
    switch (a) {
    case Architecture::Mlp: return models::Mlp::kPaperHidden;
    case Architecture::Gru: return models::Gru::kPaperUnits;
    case Architecture::MinGru: return 76;
    case Architecture::MinGru2: return 22;
    case Architecture::MinGru3: return 16;
    case Architecture::Ssm: return models::Ssm::kPaperEncoderWidth;
    }
    return 0;
}

long parameterCount(const ModelShape& shape)
{
    const long w = widthOf(shape), i = shape.inputs, out = kModelOutputs;
    switch (shape.architecture) {
    case Architecture::Mlp: return (i * w + w) + (w * w + w) + (w * out + out);
    case Architecture::Gru: return 3 * (i * w) + 3 * (w * w) + 2 * 3 * w + (w * out + out);
    case Architecture::MinGru:
    case Architecture::MinGru2:
    case Architecture::MinGru3: {
        long n = 0, in = i;
        for (int l = 0; l < minGruLayers(shape.architecture); ++l) {
            n += 2 * (in * w + w);
            in = w;
        }
        return n + w * out + out;
    }
    case Architecture::Ssm: {
        const long K = models::Ssm::kPaperHeads, S = models::Ssm::kPaperStateWidth, E = w;
        return i * E + E + K * E + K * E + K + S * K + 2 * (K * S * E + K * S) + out * (K + E) + out;
    }
    }
    return 0;
}

std::unique_ptr<SequenceModel> makeModel(const ModelShape& shape)
{
    const int w = widthOf(shape);
    if (w < 1 || shape.inputs < 1)
        throw std::invalid_argument("model shape needs a width and an input count of at least 1");
    switch (shape.architecture) {
    case Architecture::Mlp: return std::make_unique<models::Mlp>(std::vector<int>{w, w}, shape.inputs);
    case Architecture::Gru: return std::make_unique<models::Gru>(w, shape.inputs);
    case Architecture::MinGru:
    case Architecture::MinGru2:
    case Architecture::MinGru3:
        return std::make_unique<models::MinGru>(minGruLayers(shape.architecture), w, shape.inputs);
    case Architecture::Ssm:
        return std::make_unique<models::Ssm>(models::Ssm::kPaperHeads, models::Ssm::kPaperStateWidth, w, shape.inputs);
    }
    return nullptr;
}

ModelShape shapeForBudget(Architecture architecture, long budget, int inputs)
{
    ModelShape best{architecture, 1, inputs};
    long bestGap = std::labs(parameterCount(best) - budget);
    for (int w = 2; w <= kMaxWidth; ++w) {
        const ModelShape s{architecture, w, inputs};
        const long count = parameterCount(s);
        const long gap = std::labs(count - budget);
        if (gap < bestGap) {
            best = s;
            bestGap = gap;
        }
        if (count > budget)  // every count grows with the width: nothing wider is nearer
            break;
    }
    return best;
}

std::string describeShape(const ModelShape& shape)
{
    const std::string w = std::to_string(widthOf(shape)), i = std::to_string(shape.inputs);
    switch (shape.architecture) {
    case Architecture::Mlp: return i + "-" + w + "-" + w + "-2";
    case Architecture::Gru: return w + " units";
    case Architecture::MinGru: return w + " units";
    case Architecture::MinGru2: return "2 x " + w + " units";
    case Architecture::MinGru3: return "3 x " + w + " units";
    case Architecture::Ssm:
        return "encoder " + w + ", " + std::to_string(models::Ssm::kPaperHeads) + " heads x " +
               std::to_string(models::Ssm::kPaperStateWidth) + " states";
    }
    return w;
}

} // namespace arco
