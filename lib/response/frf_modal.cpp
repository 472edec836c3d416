// Model 2 receptances: the modal equations in the basis' travelling waves (see frf.hpp).
#include "response/frf.hpp"

#include "core/connected_blocks.hpp"
#include "core/errors.hpp"
#include "core/parallel.hpp"
#include "core/units.hpp"
#include "response/frf_common.hpp"
#include "response/point_loads.hpp"
#include "solve/sparse_cholesky.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace ew::response {

namespace {

using Cplx = std::complex<double>;

// The travelling-wave basis: z = U y, U unitary. A basis mode a with quadrature partner b
// (phi_a + i phi_b a wave of signed harmonic sense * h) gives (phi_a +- i phi_b)/sqrt 2 of
// harmonics +-sense*h; a mode without partner stays (harmonic 0 if h = 0; a lone h > 0
// mode, which a cyclic wheel does not have, is taken as standing).
struct WaveBasis {
    Eigen::MatrixXcd U;
    std::vector<int> s;       // signed harmonic of each wave
    std::vector<double> eta;  // modal loss factor (modal damping; 0 rigid)
};

WaveBasis wave_basis(const models::ModalMatrices& m, const Damping& d) {
    const Eigen::Index n = m.size();
    WaveBasis w;
    w.U = Eigen::MatrixXcd::Zero(n, n);
    std::vector<bool> done(static_cast<size_t>(n), false);
    Eigen::Index col = 0;
    const double r2 = 1.0 / std::sqrt(2.0);
    for (Eigen::Index a = 0; a < n; ++a) {
        if (done[static_cast<size_t>(a)]) continue;
        const models::ModalBasisMode& ma = m.modes[static_cast<size_t>(a)];
        const double eta =
            ma.family == analysis::Family::Rigid || d.kind != DampingKind::Modal ? 0.0 : d.modal_eta(ma.h, ma.family);
        const int b = ma.quadrature;
        if (b > a && b < n && ma.sense != 0) {
            w.U(a, col) = r2, w.U(b, col) = Cplx(0, r2);
            w.s.push_back(ma.sense * ma.h), w.eta.push_back(eta), ++col;
            w.U(a, col) = r2, w.U(b, col) = Cplx(0, -r2);
            w.s.push_back(-ma.sense * ma.h), w.eta.push_back(eta), ++col;
            done[static_cast<size_t>(b)] = true;
        } else {
            w.U(a, col) = 1.0;
            w.s.push_back(0), w.eta.push_back(eta), ++col;
        }
        done[static_cast<size_t>(a)] = true;
    }
    return w;
}

// Blocks of waves coupled (above `tol` of the largest entry) by the rotating matrices.
std::vector<std::vector<Eigen::Index>> coupled_blocks(const Eigen::MatrixXcd& A, const Eigen::MatrixXcd& B, double tol) {
    const double ta = tol * A.cwiseAbs().maxCoeff(), tb = tol * B.cwiseAbs().maxCoeff();
    return connected_blocks(
        A.rows(), [&](Eigen::Index i, Eigen::Index j) { return std::abs(A(i, j)) > ta || std::abs(B(i, j)) > tb; });
}

Eigen::MatrixXcd sub(const Eigen::MatrixXcd& A, const std::vector<Eigen::Index>& r, const std::vector<Eigen::Index>& c) {
    Eigen::MatrixXcd S(static_cast<Eigen::Index>(r.size()), static_cast<Eigen::Index>(c.size()));
    for (size_t i = 0; i < r.size(); ++i)
        for (size_t j = 0; j < c.size(); ++j) S(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = A(r[i], c[j]);
    return S;
}

struct Block {
    std::vector<Eigen::Index> idx;
    Eigen::MatrixXcd Kt, K, G;  // wave-basis K + Omega^2 Ks, K, G
    Eigen::MatrixXcd Bf, Cr;    // loads at the force point (U^H Phi^T E), selectors (U^T Phi^T E)
    std::vector<int> s;
    std::vector<double> eta;
};

// Damping i (E K + K E)/2, E = diag(g_j(w + s_j Omega)): exactly i g_j omega_j^2 on the
// diagonal of a cyclic basis (K diagonal), and Hermitian-consistent on a perturbed one.
Eigen::MatrixXcd damping_matrix(const Block& b, double w, double Omega, const Damping& d) {
    const auto m = static_cast<Eigen::Index>(b.idx.size());
    Eigen::VectorXd g(m);
    for (Eigen::Index j = 0; j < m; ++j)
        g(j) = d.factor(w + b.s[static_cast<size_t>(j)] * Omega, b.eta[static_cast<size_t>(j)]);
    if (g.isZero(0)) return Eigen::MatrixXcd::Zero(m, m);
    return Cplx(0, 0.5) * (g.asDiagonal() * b.K + b.K * g.asDiagonal());
}

// The static flexibility of the modes left out of the basis, between two points (3 x 3,
// cylindrical directions). The shift s keeps K - s M definite on a free wheel; it is small
// against the basis' top (the truncated modes' terms 1 / (omega^2 - s) ~ 1 / omega^2) and
// large enough that the rigid modes' 1 / (-s), present in both terms, cancel to 1e-12.
Eigen::Matrix3d residual_flexibility(const models::ModalMatrices& m, const models::Fe3dMatrices& full,
                                     const Eigen::MatrixXd& Ef, const Eigen::MatrixXd& Er) {
    if (full.K.rows() != m.Phi.rows())
        throw DataError("frf --residual: the fe3d matrices have " + std::to_string(full.K.rows()) + " DOFs, the basis " +
                        std::to_string(m.Phi.rows()) + ": not the matrices of this basis");
    const double s = -std::pow(units::hz_to_rad(100.0), 2);
    solve::SparseCholesky chol;
    Eigen::MatrixXd X = Ef;
    chol.factorize(io::SparseReal(full.K - s * full.M));  // (SparseCholesky takes the BLAS lock itself)
    chol.solve_in_place(X);
    const Eigen::VectorXd w2 = m.K.diagonal();
    Eigen::MatrixXd PEf = m.Phi.transpose() * Ef;
    for (Eigen::Index j = 0; j < PEf.rows(); ++j) PEf.row(j) /= (w2(j) - s);
    return Er.transpose() * X - (m.Phi.transpose() * Er).transpose() * PEf;
}

}  // namespace

FrfResult frf_modal(const models::ModalMatrices& m, const FrfSpec& spec, const models::Fe3dMatrices* full) {
    FrfResult r = begin_result("modal", spec);
    models::require_frame(m.asymmetry, "fixed", "frf on modal matrices");
    if (!spec.harmonics.empty()) throw UsageError("frf --harmonics is for Model 3; Model 2 sums its whole basis");
    if (spec.basis_fmax_hz > 0)
        throw UsageError("frf --basis-fmax is for Model 3; Model 2's basis is that of its modal matrices");
    locate_fe3d_points(r, m.mesh, spec);
    const Eigen::Index n = m.Phi.rows();
    const Eigen::MatrixXd Ef = fe3d_point_vectors(r.force_point, n), Er = fe3d_point_vectors(r.response_point, n);
    const Eigen::MatrixXd PEf = m.Phi.transpose() * Ef;
    const Eigen::MatrixXd PEr = m.Phi.transpose() * Er;
    const Eigen::Matrix3d residual = full ? residual_flexibility(m, *full, Ef, Er) : Eigen::Matrix3d::Zero();
    const WaveBasis wb = wave_basis(m, spec.damping);
    const Eigen::MatrixXcd& U = wb.U;
    const Eigen::MatrixXcd Kt = U.adjoint() * (m.K + spec.Omega * spec.Omega * m.Ks).cast<Cplx>() * U;
    const Eigen::MatrixXcd Kw = U.adjoint() * m.K.cast<Cplx>() * U;
    const Eigen::MatrixXcd Gw = U.adjoint() * m.G.cast<Cplx>() * U;
    const Eigen::MatrixXcd Bf = U.adjoint() * PEf.cast<Cplx>();
    const Eigen::MatrixXcd Cr = U.transpose() * PEr.cast<Cplx>();
    std::vector<Block> blocks;
    for (const auto& idx : coupled_blocks(Kt, Gw, 1e-8)) {
        Block b;
        b.idx = idx;
        b.Kt = sub(Kt, idx, idx), b.K = sub(Kw, idx, idx), b.G = sub(Gw, idx, idx);
        std::vector<Eigen::Index> cols{0, 1, 2};
        b.Bf = sub(Bf, idx, cols), b.Cr = sub(Cr, idx, cols);
        for (Eigen::Index i : idx)
            b.s.push_back(wb.s[static_cast<size_t>(i)]), b.eta.push_back(wb.eta[static_cast<size_t>(i)]);
        blocks.push_back(std::move(b));
        r.basis_size = std::max(r.basis_size, static_cast<int>(idx.size()));
    }

    const double f_hi = spec.frequencies_hz.empty() ? spec.grid.f_hi : spec.frequencies_hz.back();
    for (const Block& b : blocks) {
        const Eigen::VectorXd w2 = b.K.diagonal().real();
        auto g = [&](double w) {
            Eigen::VectorXd v(static_cast<Eigen::Index>(b.idx.size()));
            for (Eigen::Index j = 0; j < v.size(); ++j)
                v(j) = spec.damping.factor(w + b.s[static_cast<size_t>(j)] * spec.Omega, b.eta[static_cast<size_t>(j)]);
            return v;
        };
        for (const Pole& p : positive_poles(b.Kt, Cplx(0, 2.0 * spec.Omega) * b.G, w2, g)) {
            Resonance res;
            res.freq_hz = units::rad_to_hz(p.w);
            if (res.freq_hz < 0.5 * spec.grid.f_lo || res.freq_hz > 2 * f_hi) continue;
            res.bandwidth_hz = units::rad_to_hz(p.bandwidth);
            res.eta = p.bandwidth / p.w;
            // The dominant signed harmonic of the root; its wave e^{i(s theta + w t)}.
            std::map<int, double> share;
            for (Eigen::Index j = 0; j < p.x.size(); ++j) share[b.s[static_cast<size_t>(j)]] += std::norm(p.x(j));
            const auto top =
                std::max_element(share.begin(), share.end(), [](auto& x, auto& y) { return x.second < y.second; });
            res.h = -top->first;
            res.direction = res.h > 0 ? 1 : (res.h < 0 ? -1 : 0);
            r.resonances.push_back(res);
        }
    }
    sort_resonances(r.resonances);

    const std::vector<double> freqs =
        spec.frequencies_hz.empty() ? frequency_grid(spec.grid, r.resonances) : spec.frequencies_hz;
    require_frequency_memory(freqs.size(), blocks.size());
    const auto N = static_cast<Eigen::Index>(freqs.size());
    r.freq_hz = Eigen::Map<const Eigen::VectorXd>(freqs.data(), N);
    std::vector<Eigen::MatrixXcd> part(blocks.size(), Eigen::MatrixXcd::Zero(N, 9));
    const int chunks = 4;
    parallel_for(static_cast<int>(blocks.size()) * chunks, spec.threads, [&](int task, int) {
        const Block& b = blocks[static_cast<size_t>(task / chunks)];
        Eigen::MatrixXcd& P = part[static_cast<size_t>(task / chunks)];
        for (Eigen::Index k = task % chunks; k < N; k += chunks) {
            const double w = units::hz_to_rad(freqs[static_cast<size_t>(k)]);
            Eigen::MatrixXcd D = b.Kt + Cplx(0, 2.0 * w * spec.Omega) * b.G + damping_matrix(b, w, spec.Omega, spec.damping);
            D.diagonal().array() -= w * w;
            const Eigen::MatrixXcd X = D.partialPivLu().solve(b.Bf);
            const Eigen::Matrix3cd H = b.Cr.transpose() * X;
            for (int a = 0; a < 3; ++a)
                for (int c = 0; c < 3; ++c) P(k, 3 * a + c) = H(a, c);
        }
    });
    r.H = Eigen::MatrixXcd::Zero(N, 9);
    for (const Eigen::MatrixXcd& P : part) r.H += P;
    for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 3; ++c) r.H.col(3 * a + c).array() += residual(a, c);
    check_finite(r);
    char line[400];
    std::snprintf(line, sizeof line,
                  "Model 2, %ld modal coordinates (travelling waves) in %zu uncoupled blocks of at most %d, solved at every "
                  "frequency; %s",
                  static_cast<long>(m.size()), blocks.size(), r.basis_size,
                  full ? "plus the static flexibility of the modes above the basis at the points (residual, at rest)"
                       : "the modes above the basis left out (no residual flexibility)");
    r.method = line;
    return r;
}

}  // namespace ew::response
