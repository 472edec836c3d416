#include "response/frf_common.hpp"

#include "core/errors.hpp"
#include "core/memory_budget.hpp"
#include "core/units.hpp"
#include "solve/sym_modes.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <tuple>

namespace ew::response {

Psi rayleigh_ritz(const io::SparseReal& K, const io::SparseReal& M, const Eigen::MatrixXd& Q0) {
    // Columns to unit M-norm first: static responses are ~1e-9 m against M-normalised modes,
    // and the dependence test below must see directions, not sizes.
    Eigen::MatrixXd Q = Q0;
    for (Eigen::Index j = 0; j < Q.cols(); ++j) {
        const double nm = std::sqrt(Q.col(j).dot(M * Q.col(j)));
        if (nm > 0) Q.col(j) /= nm;
    }
    const Eigen::MatrixXd MQ = M * Q;
    Eigen::MatrixXd Gm = Q.transpose() * MQ;
    Gm = 0.5 * (Gm + Gm.transpose()).eval();
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> gram(Gm);
    if (gram.info() != Eigen::Success) throw NumericalError("frf: the basis' Gram matrix has no eigen-decomposition");
    const double top = gram.eigenvalues().maxCoeff();
    std::vector<Eigen::Index> keep;
    for (Eigen::Index k = 0; k < Gm.rows(); ++k)
        if (gram.eigenvalues()(k) > 1e-10 * top) keep.push_back(k);
    Eigen::MatrixXd Q2(Q.rows(), static_cast<Eigen::Index>(keep.size()));
    for (size_t j = 0; j < keep.size(); ++j)
        Q2.col(static_cast<Eigen::Index>(j)) = Q * gram.eigenvectors().col(keep[j]) / std::sqrt(gram.eigenvalues()(keep[j]));
    Eigen::MatrixXd A = Q2.transpose() * (K * Q2);
    A = 0.5 * (A + A.transpose()).eval();
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ritz(A);
    if (ritz.info() != Eigen::Success) throw NumericalError("frf: the Rayleigh-Ritz problem did not converge");
    Psi p;
    p.X = Q2 * ritz.eigenvectors();
    p.w2 = ritz.eigenvalues();
    for (Eigen::Index j = 0; j < p.X.cols(); ++j) solve::normalise_sign(p.X.col(j));
    return p;
}

std::vector<Pole> positive_poles(const Eigen::MatrixXcd& A0, const Eigen::MatrixXcd& A1, const Eigen::VectorXd& w2,
                                 const std::function<Eigen::VectorXd(double)>& g) {
    const Eigen::Index m = A0.rows();
    std::vector<Pole> out;
    if (m == 0) return out;
    // w [x; y] = [[0, I], [A0, A1]] [x; y], y = w x.
    Eigen::MatrixXcd L = Eigen::MatrixXcd::Zero(2 * m, 2 * m);
    L.topRightCorner(m, m).setIdentity();
    L.bottomLeftCorner(m, m) = A0;
    L.bottomRightCorner(m, m) = A1;
    Eigen::ComplexEigenSolver<Eigen::MatrixXcd> es(L);
    if (es.info() != Eigen::Success) throw NumericalError("frf: the eigen-solution of a reduced block did not converge");
    const double scale = std::sqrt(std::max(1.0, A0.cwiseAbs().maxCoeff()));
    for (Eigen::Index k = 0; k < 2 * m; ++k) {
        const std::complex<double> lam = es.eigenvalues()(k);
        // Undamped gyroscopic roots are real; a complex pair (a paper-stiffening flutter)
        // has no resonance peak to refine.
        if (!(lam.real() > 1e-9 * scale) || std::abs(lam.imag()) > 1e-6 * std::abs(lam)) continue;
        Pole p;
        p.w = lam.real();
        p.x = es.eigenvectors().col(k).head(m);
        p.x.normalize();
        const Eigen::VectorXd gk = g(p.w);
        std::complex<double> dP = 0;
        for (Eigen::Index j = 0; j < m; ++j) dP += std::norm(p.x(j)) * std::complex<double>(0, gk(j) * w2(j));
        const std::complex<double> dPdw = p.x.dot((A1 - 2.0 * p.w * Eigen::MatrixXcd::Identity(m, m)) * p.x);
        p.bandwidth = std::abs(dPdw) > 0 ? 2.0 * std::abs((dP / dPdw).imag()) : 0.0;
        out.push_back(std::move(p));
    }
    std::sort(out.begin(), out.end(), [](const Pole& a, const Pole& b) { return a.w < b.w; });
    return out;
}

std::vector<Resonance> gyroscopic_resonances(const Eigen::MatrixXd& Kt, const Eigen::MatrixXd& G, const Eigen::VectorXd& w2,
                                             int sigma, int h, double Omega,
                                             const std::function<Eigen::VectorXd(double)>& g) {
    std::vector<Resonance> out;
    for (const Pole& p :
         positive_poles(Kt.cast<std::complex<double>>(), (-2.0 * sigma * Omega * G).cast<std::complex<double>>(), w2, g)) {
        Resonance r;
        r.freq_hz = units::rad_to_hz(p.w);
        r.bandwidth_hz = units::rad_to_hz(p.bandwidth);
        r.eta = p.bandwidth / p.w;
        r.h = -sigma * h;  // the wave e^{i(sigma h theta + w t)} is e^{i(-sigma h theta - w t)} conjugated
        r.direction = h == 0 ? 0 : -sigma;
        out.push_back(r);
    }
    return out;
}

void sort_resonances(std::vector<Resonance>& r) {
    std::sort(r.begin(), r.end(), [](const Resonance& a, const Resonance& b) {
        return std::tie(a.freq_hz, a.h, a.direction) < std::tie(b.freq_hz, b.h, b.direction);
    });
}

void check_finite(const FrfResult& r) {
    for (Eigen::Index k = 0; k < r.H.rows(); ++k)
        for (int j = 0; j < 9; ++j)
            if (!std::isfinite(r.H(k, j).real()) || !std::isfinite(r.H(k, j).imag()))
                throw NumericalError("frf: term " + std::string(kTermNames[j]) + " is not finite at " +
                                     std::to_string(r.freq_hz(k)) + " Hz (an undamped resonance hit exactly? add damping)");
}

FrfResult begin_result(const char* model, const FrfSpec& spec) {
    FrfResult r;
    r.model = model;
    r.speed_kmh = spec.speed_kmh;
    r.Omega = spec.Omega;
    r.quantity = spec.quantity;
    r.damping = spec.damping.describe();
    return r;
}

void locate_fe3d_points(FrfResult& r, const mesh::SolidMesh& m, const FrfSpec& spec) {
    r.response_point = spec.point ? mesh::locate_in_solid(m, (*spec.point)(0), (*spec.point)(1), (*spec.point)(2))
                                  : mesh::solid_contact_point(m);
    r.force_point = spec.force_point
                        ? mesh::locate_in_solid(m, (*spec.force_point)(0), (*spec.force_point)(1), (*spec.force_point)(2))
                        : r.response_point;
}

void require_frequency_memory(std::size_t frequencies, std::size_t shares) {
    const double n = static_cast<double>(frequencies), term = 9.0 * 16.0;
    process_memory_budget().require(
        {{std::to_string(frequencies) + " frequencies x " + std::to_string(shares) + " parts summed",
          term * n * static_cast<double>(shares)},
         {"H, its quantity and output", 3 * term * n + 520 * n}},
        "ask for fewer frequencies (--ppd, --per-bandwidth, --freq)");
}

}  // namespace ew::response
