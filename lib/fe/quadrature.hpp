// Gauss-Legendre rules on [-1, 1] and their tensor products on the square [-1, 1]^2.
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

}  // namespace ew::fe
