#include "fe/quadrature.hpp"

#include "core/errors.hpp"

#include <array>
#include <cmath>
#include <mutex>
#include <numbers>
#include <string>

namespace ew::fe {
namespace {

// P_n(x) by the three-term recurrence, and P_{n-1}(x) in *prev (the pair gives P_n').
double legendre(int n, double x, double* prev) {
    double p0 = 1.0, p1 = x;
    for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
    }
    *prev = p0;
    return p1;
}

Rule1D compute_rule(int n) {
    Rule1D r;
    r.x.resize(n);
    r.w.resize(n);
    for (int i = 0; i < (n + 1) / 2; ++i) {
        // Chebyshev-like initial guess for the i-th largest root, then Newton on P_n.
        double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
        double dp = 1.0;
        for (int it = 0; it < 100; ++it) {
            double p0;
            const double p1 = legendre(n, x, &p0);
            dp = n * (x * p1 - p0) / (x * x - 1.0);
            const double dx = p1 / dp;
            x -= dx;
            if (std::abs(dx) < 1e-16) break;
        }
        // Recompute the derivative at the converged root for the weight.
        double p0;
        const double p1 = legendre(n, x, &p0);
        dp = n * (x * p1 - p0) / (x * x - 1.0);
        const double w = 2.0 / ((1.0 - x * x) * dp * dp);
        // Symmetric pair; the middle root of odd n is exactly 0.
        r.x[i] = -x;
        r.x[n - 1 - i] = x;
        r.w[i] = w;
        r.w[n - 1 - i] = w;
        if (2 * i + 1 == n) r.x[i] = 0.0;
    }
    return r;
}

// Degree 2: the three points (1/6, 1/6), (2/3, 1/6), (1/6, 2/3), weight 1/6 each
// (Strang & Fix, An Analysis of the Finite Element Method, 1973, table 4.1).
std::vector<Point2D> triangle_degree2() {
    const double a = 1.0 / 6, b = 2.0 / 3, w = 1.0 / 6;
    return {{a, a, w}, {b, a, w}, {a, b, w}};
}

// Degree 5: J. Radon, "Zur mechanischen Kubatur", Monatsh. Math. 52 (1948) 286-300; as
// tabulated by A. H. Stroud, Approximate Calculation of Multiple Integrals (1971),
// formula T2:5-1. Centroid with weight 9/40 of the area; two orbits of three points
// (a, a), (1 - 2a, a), (a, 1 - 2a) with a = (6 -+ sqrt 15) / 21 and weights
// (155 -+ sqrt 15) / 1200 of the area. Exact for the mass of a straight-sided W15
// (N_a N_b: degree 4).
std::vector<Point2D> triangle_degree5() {
    const double s = std::sqrt(15.0), area = 0.5;
    const double a1 = (6 - s) / 21, w1 = area * (155 - s) / 1200;
    const double a2 = (6 + s) / 21, w2 = area * (155 + s) / 1200;
    return {{1.0 / 3, 1.0 / 3, area * 9.0 / 40},
            {a1, a1, w1},
            {1 - 2 * a1, a1, w1},
            {a1, 1 - 2 * a1, w1},
            {a2, a2, w2},
            {1 - 2 * a2, a2, w2},
            {a2, 1 - 2 * a2, w2}};
}

}  // namespace

const std::vector<Point2D>& triangle_rule(int degree) {
    static const std::vector<Point2D> d2 = triangle_degree2(), d5 = triangle_degree5();
    if (degree == 2) return d2;
    if (degree == 5) return d5;
    throw UsageError("triangle rule of degree " + std::to_string(degree) + ": available 2 and 5");
}

const Rule1D& gauss_legendre(int n) {
    constexpr int kMax = 64;
    if (n < 1 || n > kMax)
        throw UsageError("Gauss-Legendre rule with " + std::to_string(n) + " points: supported 1.." + std::to_string(kMax));
    static std::array<Rule1D, kMax + 1> rules;
    static std::array<std::once_flag, kMax + 1> once;
    std::call_once(once[n], [n] { rules[n] = compute_rule(n); });
    return rules[n];
}

std::vector<Point2D> gauss_square(int n) {
    const Rule1D& g = gauss_legendre(n);
    std::vector<Point2D> p;
    p.reserve(static_cast<size_t>(n) * n);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) p.push_back({g.x[i], g.x[j], g.w[i] * g.w[j]});
    return p;
}

}  // namespace ew::fe
