#pragma once
// Distribution tails for the experiments' significance tests (the F test of the Schelleng law, the
// t test of a seed mean, the p value of a rank correlation). One implementation, so every table's
// p values agree to the last digit.

namespace arco {

// Regularized incomplete beta function I_x(a, b), a, b > 0, x in [0, 1]; throws std::invalid_argument otherwise.
double incompleteBeta(double x, double a, double b);
// Upper tail P(F > f) of the F distribution with (d1, d2) degrees of freedom.
double fDistributionUpperTail(double f, double d1, double d2);
// P(|T| >= |t|) for Student's t with `dof` degrees of freedom: 0 for an infinite t, NaN for a NaN t
// or dof <= 0.
double studentTwoSidedP(double t, double dof);

} // namespace arco
