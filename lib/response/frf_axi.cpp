// Model 3 receptances: one small system per signed harmonic (see frf.hpp).
#include "response/frf.hpp"
#include "response/frf_axi_harmonic.hpp"

#include "analysis/modes_axi.hpp"
#include "analysis/labels_axi.hpp"
#include "core/errors.hpp"
#include "core/parallel.hpp"
#include "core/progress.hpp"
#include "core/units.hpp"
#include "models/axis_regularity.hpp"
#include "response/frf_common.hpp"
#include "solve/sym_modes.hpp"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ew::response {

namespace {
using Cplx = std::complex<double>;
using Harmonic = AxiHarmonic;
}  // namespace

Eigen::MatrixXd section_point_vectors(const std::vector<int>& nodes, const std::vector<double>& weights, Eigen::Index n) {
    Eigen::MatrixXd E = Eigen::MatrixXd::Zero(n, 3);
    for (size_t k = 0; k < nodes.size(); ++k)
        for (int c = 0; c < 3; ++c) E(3 * static_cast<Eigen::Index>(nodes[k]) + c, c) += weights[k];
    return E;
}

AxiHarmonic build_axi_harmonic(const models::AxiMatrices& m, int h, double Omega, double basis_fmax_hz,
                               const Eigen::MatrixXd& Ef_full, const Eigen::MatrixXd& Er_full, bool same_point,
                               const Damping& damping, bool keep_sparse, bool keep_vectors) {
    const models::HarmonicBlocks& b = m.harmonic.at(h);
    const models::AxisReduction ax = models::axis_reduction(m.mesh, h);
    Harmonic s;
    s.h = h;
    const io::SparseReal K = models::reduce(ax, b.K), M = models::reduce(ax, m.M);
    const io::SparseReal Kt = models::reduce(ax, io::SparseReal(b.K + Omega * Omega * b.Ks));
    const io::SparseReal Gs = models::reduce(ax, b.Gs);
    const Eigen::MatrixXd Ef = ax.trivial ? Ef_full : Eigen::MatrixXd(ax.T.transpose() * Ef_full);
    const Eigen::MatrixXd Er = ax.trivial ? Er_full : Eigen::MatrixXd(ax.T.transpose() * Er_full);

    // Non-rotating modes of the band, and the static responses to the point loads: what
    // the modes above the band contribute at low frequency (their stiffness).
    const double wb = units::hz_to_rad(basis_fmax_hz);
    const solve::SymModes sm = solve::lowest_modes(K, M, wb * wb);
    s.modes_in_basis = static_cast<int>(sm.lambda.size());
    const double shift = -1e-2 * wb * wb;
    Eigen::SimplicialLDLT<io::SparseReal> ldlt(io::SparseReal(K - shift * M));
    if (ldlt.info() != Eigen::Success)
        throw NumericalError("frf: harmonic " + std::to_string(h) + ": K - sigma M not factorisable");
    Eigen::MatrixXd loads(K.rows(), same_point ? 3 : 6);
    loads.leftCols(3) = Ef;
    if (!same_point) loads.rightCols(3) = Er;
    // Two Krylov steps of (K - sigma M)^{-1} M on the loads: the static responses and their
    // first correction for inertia, which the modes above the basis also contribute.
    const Eigen::MatrixXd S1 = ldlt.solve(loads);
    const Eigen::MatrixXd S2 = ldlt.solve(Eigen::MatrixXd(M * S1));
    Eigen::MatrixXd Q(K.rows(), sm.X.cols() + S1.cols() + S2.cols());
    Q << sm.X, S1, S2;
    const Psi psi = rayleigh_ritz(K, M, Q);
    s.w2 = psi.w2;
    s.Kt = psi.X.transpose() * (Kt * psi.X);
    s.G = psi.X.transpose() * (Gs * psi.X);
    s.Bf = psi.X.transpose() * Ef;
    s.Br = psi.X.transpose() * Er;
    s.eta = Eigen::VectorXd::Zero(s.w2.size());
    if (keep_vectors) s.X = ax.trivial ? psi.X : Eigen::MatrixXd(ax.T * psi.X);
    if (damping.kind == DampingKind::Modal || keep_vectors) {
        const analysis::AxiModeLabeller label(m.mesh, m.M, m.material);
        for (Eigen::Index j = 0; j < s.w2.size(); ++j) {
            const double f = units::rad_to_hz(std::sqrt(std::max(0.0, s.w2(j))));
            const Eigen::VectorXd x = ax.trivial ? Eigen::VectorXd(psi.X.col(j)) : Eigen::VectorXd(ax.T * psi.X.col(j));
            const analysis::ModeLabel lab = label(x, f, analysis::kRigidHz, h);
            if (damping.kind == DampingKind::Modal)
                s.eta(j) = lab.family == analysis::Family::Rigid ? 0.0 : damping.modal_eta(h, lab.family);
            if (keep_vectors) s.labels.push_back(lab);
        }
    }
    if (keep_sparse) {
        s.K = K, s.Ktot = Kt, s.M = M, s.Gs = Gs;
        s.Ef = Ef, s.Er = Er;
    }
    return s;
}

Eigen::VectorXd axi_damping_factors(const Harmonic& s, int sigma, double w, double Omega, const Damping& d) {
    const double w_mat = w + sigma * s.h * Omega;
    Eigen::VectorXd g(s.w2.size());
    for (Eigen::Index j = 0; j < g.size(); ++j) g(j) = d.factor(w_mat, s.eta(j));
    return g;
}

Eigen::MatrixXcd reduced_coordinates(const Harmonic& s, int sigma, double w, double Omega, const Damping& d) {
    const Eigen::VectorXd g = axi_damping_factors(s, sigma, w, Omega, d);
    Eigen::MatrixXcd D = (s.Kt - 2.0 * sigma * w * Omega * s.G).cast<Cplx>();
    for (Eigen::Index j = 0; j < D.rows(); ++j) D(j, j) += Cplx(-w * w, g(j) * s.w2(j));
    return D.partialPivLu().solve(s.Bf.cast<Cplx>());
}

namespace {

// The 3 x 3 response of one signed harmonic at w, before the phase factors.
Eigen::Matrix3cd reduced_response(const Harmonic& s, int sigma, double w, double Omega, const Damping& d) {
    return s.Br.transpose().cast<Cplx>() * reduced_coordinates(s, sigma, w, Omega, d);
}

Eigen::Matrix3cd direct_response(const Harmonic& s, int sigma, double w, double Omega, const Damping& d) {
    const double g = d.kind == DampingKind::Modal ? 0.0 : d.factor(w + sigma * s.h * Omega);
    using SparseC = Eigen::SparseMatrix<Cplx, Eigen::ColMajor, int>;
    SparseC D = (s.Ktot - w * w * s.M - 2.0 * sigma * w * Omega * s.Gs).cast<Cplx>();
    if (g != 0) D += Cplx(0, g) * s.K.cast<Cplx>();
    Eigen::SparseLU<SparseC, Eigen::COLAMDOrdering<int>> lu(D);
    if (lu.info() != Eigen::Success)
        throw NumericalError("frf: the dynamic stiffness of harmonic " + std::to_string(sigma * s.h) + " is singular at " +
                             std::to_string(units::rad_to_hz(w)) + " Hz (an undamped resonance: add damping)");
    const Eigen::MatrixXcd X = lu.solve(s.Ef.cast<Cplx>());
    return s.Er.transpose().cast<Cplx>() * X;
}

}  // namespace

FrfResult frf_axi(const models::AxiMatrices& m, const FrfSpec& spec) {
    FrfResult r = begin_result("axi", spec);
    r.response_point = spec.point ? mesh::locate_in_section(m.mesh, (*spec.point)(0), (*spec.point)(1), (*spec.point)(2))
                                  : mesh::section_contact_point(m.mesh);
    r.force_point = spec.force_point ? mesh::locate_in_section(m.mesh, (*spec.force_point)(0), (*spec.force_point)(1),
                                                               (*spec.force_point)(2))
                                     : r.response_point;
    const bool same_point = !spec.force_point || (r.force_point.nodes == r.response_point.nodes &&
                                                  r.force_point.weights == r.response_point.weights);
    if (spec.method == FrfMethod::Direct && spec.damping.kind == DampingKind::Modal)
        throw UsageError(
            "frf --method direct solves the full equations: modal loss factors need modes; "
            "use --damping hysteretic|viscous|none");
    std::vector<int> hs = spec.harmonics;
    if (hs.empty())
        for (const auto& [h, blocks] : m.harmonic) hs.push_back(h);
    for (int h : hs)
        if (!m.harmonic.count(h))
            throw UsageError("frf: harmonic " + std::to_string(h) + " is not in the axi-matrices file");
    r.harmonics = hs;

    const double f_hi = spec.frequencies_hz.empty() ? spec.grid.f_hi : spec.frequencies_hz.back();
    const double basis_fmax = spec.basis_fmax_hz > 0 ? spec.basis_fmax_hz : default_basis_fmax_hz(f_hi);
    const Eigen::Index n = 3 * static_cast<Eigen::Index>(m.mesh.num_nodes());
    const Eigen::MatrixXd Ef = section_point_vectors(r.force_point.nodes, r.force_point.weights, n),
                          Er = section_point_vectors(r.response_point.nodes, r.response_point.weights, n);

    std::vector<Harmonic> sys(hs.size());
    Progress setup("frf: harmonics (modes and static responses)", static_cast<long>(hs.size()));
    parallel_for(static_cast<int>(hs.size()), spec.threads, [&](int i, int) {
        sys[static_cast<size_t>(i)] = build_axi_harmonic(m, hs[static_cast<size_t>(i)], spec.Omega, basis_fmax, Ef, Er,
                                                         same_point, spec.damping, spec.method == FrfMethod::Direct);
        setup.step();
    });
    // The signed harmonics: (index into sys, sigma); h = 0 once.
    std::vector<std::pair<int, int>> signed_h;
    for (size_t i = 0; i < sys.size(); ++i) {
        signed_h.emplace_back(static_cast<int>(i), +1);
        if (sys[i].h > 0) signed_h.emplace_back(static_cast<int>(i), -1);
    }
    for (const auto& ih : signed_h) {
        // Not a structured binding: lambdas cannot capture those before clang 16 (the
        // sanitized and fuzz builds use Debian's clang 14).
        const int i = ih.first, sigma = ih.second;
        const Harmonic& s = sys[static_cast<size_t>(i)];
        r.basis_size = std::max(r.basis_size, static_cast<int>(s.w2.size()));
        for (Resonance p : gyroscopic_resonances(s.Kt, s.G, s.w2, sigma, s.h, spec.Omega, [&](double w) {
                 return axi_damping_factors(s, sigma, w, spec.Omega, spec.damping);
             })) {
            if (p.freq_hz < 0.5 * spec.grid.f_lo || p.freq_hz > 2 * f_hi) continue;
            r.resonances.push_back(p);
        }
    }
    sort_resonances(r.resonances);

    const std::vector<double> freqs =
        spec.frequencies_hz.empty() ? frequency_grid(spec.grid, r.resonances) : spec.frequencies_hz;
    require_frequency_memory(freqs.size(), signed_h.size());
    const auto N = static_cast<Eigen::Index>(freqs.size());
    r.freq_hz = Eigen::Map<const Eigen::VectorXd>(freqs.data(), N);
    // Each signed harmonic's share, computed in parallel and summed in a fixed order.
    std::vector<Eigen::MatrixXcd> part(signed_h.size(), Eigen::MatrixXcd::Zero(N, 9));
    const Eigen::Vector3cd t_plus(1.0, Cplx(0, 1), 1.0);
    const int chunks = 8;
    parallel_for(static_cast<int>(signed_h.size()) * chunks, spec.threads, [&](int task, int) {
        const auto [i, sigma] = signed_h[static_cast<size_t>(task / chunks)];
        const Harmonic& s = sys[static_cast<size_t>(i)];
        // Real form: the load on V is conj(t) F (sigma = +1) or t F (the mirror, sigma = -1),
        // the response W = t V or conj(t) V; the harmonic's phase between the two points.
        const Eigen::Vector3cd alpha = sigma > 0 ? Eigen::Vector3cd(t_plus.conjugate()) : t_plus;
        const Eigen::Vector3cd gamma = sigma > 0 ? t_plus : Eigen::Vector3cd(t_plus.conjugate());
        const Cplx phase = std::polar(1.0, sigma * s.h * (r.response_point.theta - r.force_point.theta));
        Eigen::MatrixXcd& P = part[static_cast<size_t>(task / chunks)];
        const int c = task % chunks;
        for (Eigen::Index k = c; k < N; k += chunks) {
            const double w = units::hz_to_rad(freqs[static_cast<size_t>(k)]);
            const Eigen::Matrix3cd Hs = spec.method == FrfMethod::Direct
                                            ? direct_response(s, sigma, w, spec.Omega, spec.damping)
                                            : reduced_response(s, sigma, w, spec.Omega, spec.damping);
            for (int a = 0; a < 3; ++a)
                for (int b = 0; b < 3; ++b) P(k, 3 * a + b) = gamma(a) * alpha(b) * phase * Hs(a, b);
        }
    });
    r.H = Eigen::MatrixXcd::Zero(N, 9);
    for (const Eigen::MatrixXcd& P : part) r.H += P;
    check_finite(r);

    int hmax = 0;
    for (int h : hs) hmax = std::max(hmax, h);
    char line[400];
    if (spec.method == FrfMethod::Direct)
        std::snprintf(line, sizeof line, "Model 3, direct sparse solve per harmonic and frequency; signed harmonics -%d..%d",
                      hmax, hmax);
    else
        std::snprintf(
            line, sizeof line,
            "Model 3, per signed harmonic -%d..%d: non-rotating modes below %.0f Hz + static responses at the points "
            "(Rayleigh-Ritz, at most %d coordinates), solved at every frequency",
            hmax, hmax, basis_fmax, r.basis_size);
    r.method = line;
    return r;
}

}  // namespace ew::response
