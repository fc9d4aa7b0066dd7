#pragma once
// GCC 12 reports -W(maybe-)uninitialized inside its own AVX-512 intrinsics (the deliberately
// undefined register of _mm512_undefined_pd) wherever Eigen 3.4's matrix-product kernels or its
// packet exp are instantiated with -march=native on an AVX-512 machine: hundreds of lines per file,
// none about this code. GCC attributes those warnings to the intrinsics' own source lines, so it is
// enough to silence them while the intrinsics (through Eigen/Core) are first read; the warnings
// stay on for everything else. Include this first, before anything that includes Eigen.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#include <Eigen/Core>
#pragma GCC diagnostic pop
#endif
