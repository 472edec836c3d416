// Gauss-Legendre rules on [-1, 1] and their tensor products on the square [-1, 1]^2;
// symmetric rules on the triangle (0,0), (1,0), (0,1) for the wedges of the 3-D mesh.
#pragma once
#include <vector>

namespace ew::fe {

struct Rule1D {
    std::vector<double> x, w;  // abscissae ascending, weights
};

struct Point2D {
    double xi, eta, w;
};

// n-point Gauss-Legendre rule (exact for polynomials of degree 2n-1), n in 1..64.
// Computed by Newton iteration on P_n, so every n gives points to round-off.
const Rule1D& gauss_legendre(int n);

// n x n tensor rule; the xi index runs fastest.
std::vector<Point2D> gauss_square(int n);

// Rules on the triangle (0,0), (1,0), (0,1) (weights sum to its area 1/2), exact for
// polynomials in (xi, eta) of total degree `degree`: 2 (3 points, on the medians) or
// 5 (7 points: Radon's rule). UsageError for other degrees.
const std::vector<Point2D>& triangle_rule(int degree);

}  // namespace ew::fe
