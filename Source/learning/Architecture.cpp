#include "learning/Architecture.h"

namespace arco {

std::string_view architectureId(Architecture a)
{
    switch (a) {
    case Architecture::Mlp: return "mlp";
    case Architecture::Gru: return "gru";
    case Architecture::MinGru: return "mingru";
    case Architecture::MinGru2: return "mingru2";
    case Architecture::MinGru3: return "mingru3";
    case Architecture::Ssm: return "ssm";
    }
    return "mlp";
}

bool architectureFromId(std::string_view id, Architecture& a)
{
    for (Architecture x : kArchitectures)
        if (architectureId(x) == id) {
            a = x;
            return true;
        }
    return false;
}

} // namespace arco
