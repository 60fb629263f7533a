// Real roots of low-order polynomials, for the minimal solvers.
#pragma once

namespace uno {

constexpr int kMaxCubicRoots = 3;

// Real roots of c2 x^2 + c1 x + c0 (degenerates to linear); returns the count (0..2).
int solve_quadratic_real(double c2, double c1, double c0, double (&roots)[2]);

// Real roots of c3 x^3 + c2 x^2 + c1 x + c0, closed form then Newton-polished,
// sorted by decreasing magnitude; returns the count (0..3).
int solve_cubic_real(double c3, double c2, double c1, double c0, double (&roots)[kMaxCubicRoots]);

}  // namespace uno
