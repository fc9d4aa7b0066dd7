#pragma once
// Eight doubles in one AVX-512 register ("lanes"), and lane-parallel versions of the two kernels
// of ScalarMath.h that the friction law uses (expNegativeFast, atanFast), for the batched string
// engine (BowedStringBatch). AVX-512 only: without it the batch runs scalar strings instead.
//
// The point is bit-identity with the scalar engine, so every lane must see exactly the IEEE
// operations the scalar code performs, including where they are fused. That needs care, because
// the scalar code's FMAs are not all written in its source: GCC contracts a*b+c in C++ even under
// -std=c++20 (-ffp-contract=fast is its default outside ISO C), and it picks which product of a
// sum to fuse by statement order, after inlining and tail duplication. So here:
//  - a product is never fused implicitly: operator* is an opaque builtin (same vmulpd), which GCC's
//    contraction cannot see through;
//  - every FMA is explicit (madd), placed where ScalarMath.h calls madd/std::fma or where GCC 12
//    -O3 -march=native fuses the scalar source (read off -fdump-tree-optimized; each such place is
//    marked "contracted" in the code).
// If ScalarMath.h, FrictionCurve, ContactSolver, BowedString, the compiler or its flags change, the
// scalar bits may move and this code must follow: the bit-identity test (Tests/test_batch.cpp) is
// what notices.

#include <cmath>
#include <cstdint>

#include "physics/ScalarMath.h"

#if defined(__AVX512F__) && defined(__FMA__)
#define ARCO_LANE_MATH_AVX512 1
#include <immintrin.h>
#else
#define ARCO_LANE_MATH_AVX512 0
#endif

#if ARCO_LANE_MATH_AVX512

namespace arco::lane_math {

inline constexpr int kLanes = 8;

// One bit per lane, bit j for lane j (the layout of an AVX-512 mask register).
using Mask = std::uint8_t;
inline constexpr Mask kAllLanes = 0xFF;
inline Mask invert(Mask m) { return static_cast<Mask>(~m); }
inline bool hasLane(Mask m, int lane) { return (m >> lane) & 1u; }

struct Lanes {
    __m512d v;
};

inline Lanes broadcast(double x) { return {_mm512_set1_pd(x)}; }
inline Lanes load(const double* p) { return {_mm512_loadu_pd(p)}; }
inline void store(double* p, Lanes x) { _mm512_storeu_pd(p, x.v); }

inline Lanes operator+(Lanes a, Lanes b) { return {_mm512_add_pd(a.v, b.v)}; }
inline Lanes operator-(Lanes a, Lanes b) { return {_mm512_sub_pd(a.v, b.v)}; }
// The rounding-control form with "current direction" is a plain vmulpd, but a builtin rather than
// a vector '*', so GCC never contracts it into an FMA. (maskz_ with a full mask, here and below:
// GCC 12's unmasked forms trip a false -Wuninitialized inside its own header.)
inline Lanes operator*(Lanes a, Lanes b)
{
    return {_mm512_maskz_mul_round_pd(kAllLanes, a.v, b.v, _MM_FROUND_CUR_DIRECTION)};
}
inline Lanes operator/(Lanes a, Lanes b) { return {_mm512_div_pd(a.v, b.v)}; }
// Negation flips the sign bit, as scalar -x does.
inline Lanes operator-(Lanes a)
{
    return {_mm512_castsi512_pd(_mm512_xor_si512(_mm512_castpd_si512(a.v), _mm512_set1_epi64(INT64_MIN)))};
}
inline Lanes abs(Lanes a) { return {_mm512_abs_pd(a.v)}; }
// Lanes of `ifTrue` where the mask is set, else of `ifFalse`: the scalar `m ? ifTrue : ifFalse`.
inline Lanes select(Mask m, Lanes ifTrue, Lanes ifFalse) { return {_mm512_mask_blend_pd(m, ifFalse.v, ifTrue.v)}; }

inline Lanes operator+(Lanes a, double b) { return a + broadcast(b); }
inline Lanes operator+(double a, Lanes b) { return broadcast(a) + b; }
inline Lanes operator-(Lanes a, double b) { return a - broadcast(b); }
inline Lanes operator-(double a, Lanes b) { return broadcast(a) - b; }
inline Lanes operator*(Lanes a, double b) { return a * broadcast(b); }
inline Lanes operator*(double a, Lanes b) { return broadcast(a) * b; }
inline Lanes operator/(Lanes a, double b) { return a / broadcast(b); }
inline Lanes operator/(double a, Lanes b) { return broadcast(a) / b; }

// a * b + c with one rounding.
inline Lanes madd(Lanes a, Lanes b, Lanes c) { return {_mm512_fmadd_pd(a.v, b.v, c.v)}; }
inline Lanes madd(Lanes a, double b, double c) { return madd(a, broadcast(b), broadcast(c)); }
inline Lanes madd(Lanes a, double b, Lanes c) { return madd(a, broadcast(b), c); }
inline Lanes madd(double a, Lanes b, Lanes c) { return madd(broadcast(a), b, c); }
inline Lanes madd(Lanes a, Lanes b, double c) { return madd(a, b, broadcast(c)); }
inline Lanes madd(double a, Lanes b, double c) { return madd(broadcast(a), b, broadcast(c)); }

// Ordered comparisons: false for NaN, like the scalar operators.
inline Mask lessThan(Lanes a, Lanes b) { return _mm512_cmp_pd_mask(a.v, b.v, _CMP_LT_OQ); }
inline Mask lessEqual(Lanes a, Lanes b) { return _mm512_cmp_pd_mask(a.v, b.v, _CMP_LE_OQ); }
inline Mask greaterThan(Lanes a, Lanes b) { return _mm512_cmp_pd_mask(a.v, b.v, _CMP_GT_OQ); }
inline Mask greaterEqual(Lanes a, Lanes b) { return _mm512_cmp_pd_mask(a.v, b.v, _CMP_GE_OQ); }
inline Mask equalTo(Lanes a, Lanes b) { return _mm512_cmp_pd_mask(a.v, b.v, _CMP_EQ_OQ); }
// std::isfinite: |x| < inf is false for both infinities and NaN.
inline Mask isFinite(Lanes a) { return lessThan(abs(a), broadcast(INFINITY)); }

// scalar_math::expNegativeFast for each lane. Lanes outside its range (!(x < 708): a subnormal or
// NaN result) are handed to the scalar kernel itself, exactly as the scalar code branches to
// expNegative for them; in a string simulation they never occur.
inline Lanes expNegativeFast(Lanes x)
{
    using namespace scalar_math::detail;
    const Lanes t = madd(x, kLog2e, kRoundShifter);
    const Lanes kd = t - kRoundShifter;
    // 2^-k from the low bits of t.
    const __m512i kShifted = _mm512_maskz_slli_epi64(kAllLanes, _mm512_castpd_si512(t.v), 52);
    const Lanes scale{_mm512_castsi512_pd(_mm512_sub_epi64(_mm512_set1_epi64(std::int64_t{1023} << 52), kShifted))};
    const Lanes s = madd(kd, kLn2Lo, madd(kd, kLn2Hi, -x));  // kd * kLn2Hi - x: contracted
    const Lanes s2 = s * s, s3 = s2 * s, s4 = s2 * s2, s7 = s3 * s4;
    const Lanes a0 = madd(kExpQ2, s, kExpQ1), a1 = madd(kExpQ4, s, kExpQ3), a2 = madd(kExpQ6, s, kExpQ5);
    const Lanes a3 = madd(kExpQ8, s, kExpQ7), a4 = madd(kExpQ10, s, kExpQ9);
    const Lanes low = madd(s2, a1, a0);
    const Lanes high = madd(s4, a4, madd(s2, a3, a2));
    const Lanes expm1 = madd(s7, high, madd(s3, low, madd(0.5, s2, s)));
    Lanes r = madd(expm1, scale, scale);

    const Mask outside = invert(lessThan(x, broadcast(708.0)));
    if (outside != 0) [[unlikely]] {
        alignas(64) double xs[kLanes], rs[kLanes];
        store(xs, x);
        store(rs, r);
        for (int j = 0; j < kLanes; ++j)
            if (hasLane(outside, j))
                rs[j] = scalar_math::expNegativeFast(xs[j]);
        r = load(rs);
    }
    return r;
}

// scalar_math::atanFast for each lane, with the same branch-free range selection.
inline Lanes atanFast(Lanes x)
{
    using namespace scalar_math::detail;
    // vminpd returns its second operand when either is NaN, so NaN is kept, as minKeepNaN does.
    const Lanes a{_mm512_maskz_min_pd(kAllLanes, _mm512_set1_pd(kAtanClamp), abs(x).v)};
    const Mask above0 = greaterThan(a, broadcast(kTanPi12));
    const Mask above1 = greaterThan(a, broadcast(1.0));
    const Mask above2 = greaterThan(a, broadcast(kTan5Pi12));
    const auto pick = [&](double range0, double range1, double range2, double range3) {
        return select(above2, broadcast(range3),
                      select(above1, broadcast(range2), select(above0, broadcast(range1), broadcast(range0))));
    };
    const Lanes p = select(above2, broadcast(0.0), broadcast(1.0));
    const Lanes q = pick(0.0, kInvSqrt3Hi, kSqrt3Hi, 1.0);
    const Lanes c = pick(0.0, kPiOver6Hi, kPiOver3Hi, kPiOver2Hi);
    const Lanes u = madd(p, a, -q) / madd(q, a, p);
    const Lanes z = u * u, z2 = z * z, z4 = z2 * z2;
    const Lanes b0 = madd(kAtanP1, z, kAtanP0), b1 = madd(kAtanP3, z, kAtanP2);
    const Lanes b2 = madd(kAtanP5, z, kAtanP4), b3 = madd(kAtanP7, z, kAtanP6);
    const Lanes poly = madd(z4, madd(z4, kAtanP8, madd(z2, b3, b2)), madd(z2, b1, b0));
    const Lanes result = c + madd(u * z, poly, u);
    // std::copysign(result, x): bitwise select (0xCA = "A ? B : C") of the sign bit from x, the
    // rest from result.
    const __m512i signBit = _mm512_set1_epi64(INT64_MIN);
    return {_mm512_castsi512_pd(_mm512_ternarylogic_epi64(signBit, _mm512_castpd_si512(x.v),
                                                          _mm512_castpd_si512(result.v), 0xCA))};
}

} // namespace arco::lane_math

#endif
