#include "pose/polynomial_roots.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/det_math.hpp"

namespace uno {
namespace {

// A leading coefficient this small relative to the others is treated as zero.
constexpr double kNegligibleLeadRatio = 1e-14;
constexpr int kCubicPolishIterations = 3;

double max_abs(double a, double b, double c) { return std::max({std::abs(a), std::abs(b), std::abs(c)}); }

// Newton on the monic cubic; keeps the input if a step would not help.
double polish_cubic_root(double a, double b, double c, double x) {
  for (int it = 0; it < kCubicPolishIterations; ++it) {
    const double f = ((x + a) * x + b) * x + c;
    const double df = (3.0 * x + 2.0 * a) * x + b;
    if (df == 0.0) break;
    const double x_new = x - f / df;
    const double f_new = ((x_new + a) * x_new + b) * x_new + c;
    if (!(std::abs(f_new) < std::abs(f))) break;
    x = x_new;
  }
  return x;
}

}  // namespace

int solve_quadratic_real(double c2, double c1, double c0, double (&roots)[2]) {
  if (std::abs(c2) <= kNegligibleLeadRatio * std::max(std::abs(c1), std::abs(c0))) {
    if (c1 == 0.0) return 0;
    roots[0] = -c0 / c1;
    return 1;
  }
  const double disc = c1 * c1 - 4.0 * c2 * c0;
  if (disc < 0.0) return 0;
  // Citardauq form: no cancellation between -c1 and sqrt(disc).
  const double q = -0.5 * (c1 + std::copysign(std::sqrt(disc), c1));
  if (q == 0.0) {  // c1 == 0 and c0 == 0: double root at zero
    roots[0] = 0.0;
    return 1;
  }
  roots[0] = q / c2;
  roots[1] = c0 / q;
  return 2;
}

int solve_cubic_real(double c3, double c2, double c1, double c0, double (&roots)[kMaxCubicRoots]) {
  if (std::abs(c3) <= kNegligibleLeadRatio * max_abs(c2, c1, c0)) {
    double quad[2];
    const int n = solve_quadratic_real(c2, c1, c0, quad);
    for (int i = 0; i < n; ++i) roots[i] = quad[i];
    if (n == 2 && std::abs(roots[1]) > std::abs(roots[0])) std::swap(roots[0], roots[1]);
    return n;
  }
  const double a = c2 / c3, b = c1 / c3, c = c0 / c3;
  // Depressed cubic t^3 + p t + q with x = t - a/3.
  const double shift = a / 3.0;
  const double p = b - a * a / 3.0;
  const double q = 2.0 * a * a * a / 27.0 - a * b / 3.0 + c;
  const double disc = q * q / 4.0 + p * p * p / 27.0;
  int n = 0;
  if (disc > 0.0) {
    // One real root (Cardano), arranged to avoid cancellation.
    const double u = det_cbrt(-0.5 * q - std::copysign(std::sqrt(disc), q));
    const double v = (u == 0.0) ? 0.0 : -p / (3.0 * u);
    roots[n++] = u + v - shift;
  } else if (p == 0.0) {
    roots[n++] = -shift;  // triple root
  } else {
    // Three real roots (trigonometric form).
    const double r = std::sqrt(-p / 3.0);
    const double arg = std::clamp(1.5 * q / (p * r), -1.0, 1.0);
    const double phi = det_acos(arg) / 3.0;
    for (int k = 0; k < 3; ++k) roots[n++] = 2.0 * r * det_cos(phi - 2.0 * std::numbers::pi * k / 3.0) - shift;
  }
  for (int i = 0; i < n; ++i) roots[i] = polish_cubic_root(a, b, c, roots[i]);
  std::sort(roots, roots + n, [](double x, double y) { return std::abs(x) > std::abs(y); });
  return n;
}

}  // namespace uno
