// The paper's six controllers at matched capacity (section "Architecture Comparison"); each
// header in learning/models states its equations and its exact parameter count.

#include "learning/models/EigenWarnings.h"  // first: it must precede Eigen

#include <memory>

#include "learning/SequenceModel.h"
#include "learning/models/Gru.h"
#include "learning/models/MinGru.h"
#include "learning/models/Mlp.h"
#include "learning/models/Ssm.h"

namespace arco {

std::unique_ptr<SequenceModel> makeModel(Architecture architecture)
{
    // The widths that put every architecture at 1362-1410 parameters.
    constexpr int kMinGruWidth1 = 76, kMinGruWidth2 = 22, kMinGruWidth3 = 16;
    switch (architecture) {
    case Architecture::Mlp: return std::make_unique<models::Mlp>();
    case Architecture::Gru: return std::make_unique<models::Gru>();
    case Architecture::MinGru: return std::make_unique<models::MinGru>(1, kMinGruWidth1);
    case Architecture::MinGru2: return std::make_unique<models::MinGru>(2, kMinGruWidth2);
    case Architecture::MinGru3: return std::make_unique<models::MinGru>(3, kMinGruWidth3);
    case Architecture::Ssm: return std::make_unique<models::Ssm>();
    }
    return nullptr;
}

} // namespace arco
