#pragma once
// The six controller architectures of the paper's "Architecture Comparison", at matched capacity.

#include <array>
#include <string_view>

namespace arco {

enum class Architecture {
    Mlp,      // feedforward 7 -> 32 -> 32 -> 2, tanh (1378 parameters)
    Gru,      // gated recurrent unit, 17 units, two bias vectors per gate, linear readout (1362)
    MinGru,   // minimal GRU whose gates see the input only, 76 units (1370)
    MinGru2,  // minimal GRU stacked 2 x 22 (1410)
    MinGru3,  // minimal GRU stacked 3 x 16 (1378)
    Ssm,      // selective state-space model, two heads of width 12 (~1382; see Ssm.h)
};

inline constexpr std::array<Architecture, 6> kArchitectures{Architecture::Mlp,     Architecture::Gru,
                                                            Architecture::MinGru,  Architecture::MinGru2,
                                                            Architecture::MinGru3, Architecture::Ssm};

// Stable ids: mlp, gru, mingru, mingru2, mingru3, ssm.
std::string_view architectureId(Architecture a);
bool architectureFromId(std::string_view id, Architecture& a);

// Whether the model carries state from one control step to the next.
inline bool isRecurrent(Architecture a) { return a != Architecture::Mlp; }

inline constexpr int kModelInputs = 7;   // the feature vector z
inline constexpr int kModelOutputs = 2;  // [Delta F_frog, Delta v_b]

} // namespace arco
