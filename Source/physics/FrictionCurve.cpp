#include "physics/FrictionCurve.h"

#include <stdexcept>
#include <string>

namespace arco {

FrictionCurve::FrictionCurve(const FrictionConstants& constants, double scale)
    : c_(constants), scale_(scale)
{
    auto positive = [](double value, const char* what) {
        if (!(value > 0.0) || !std::isfinite(value))
            throw std::invalid_argument(std::string("friction ") + what + " must be positive and finite, got " +
                                        std::to_string(value));
    };
    positive(c_.v1, "v1");
    positive(c_.v2, "v2");
    positive(c_.vEps, "v_eps");
    if (!(scale >= 0.0) || !std::isfinite(scale))
        throw std::invalid_argument("friction scale must be >= 0, got " + std::to_string(scale));
    a1_ = c_.a1 * scale;
    a2_ = c_.a2 * scale;
    invV1_ = 1.0 / c_.v1;
    invV2_ = 1.0 / c_.v2;
    invVEps_ = 1.0 / c_.vEps;
}

double FrictionCurve::curvaturePositive(double v) const
{
    const double e1 = std::exp(-v * invV1_);
    const double e2 = std::exp(-v * invV2_);
    const double s = a1_ * e1 + a2_ * e2 + c_.muC;
    const double ds = -(a1_ * invV1_ * e1 + a2_ * invV2_ * e2);
    const double d2s = a1_ * invV1_ * invV1_ * e1 + a2_ * invV2_ * invV2_ * e2;
    const double x = v * invVEps_;
    const double a = kTwoOverPi * std::atan(x);
    const double da = kTwoOverPi * invVEps_ / (1.0 + x * x);
    const double d2a = -kTwoOverPi * 2.0 * x * invVEps_ * invVEps_ / ((1.0 + x * x) * (1.0 + x * x));
    return d2s * a + 2.0 * ds * da + s * d2a;
}

} // namespace arco
