// Hill's method on Model 1 in the rotating frame (see frf_rotating.hpp).
#include "response/frf_rotating.hpp"

#include "core/errors.hpp"
#include "core/memory_budget.hpp"
#include "core/parallel.hpp"
#include "core/progress.hpp"
#include "core/units.hpp"
#include "io/text.hpp"
#include "models/rotating_frame_fe3d.hpp"
#include "response/frf_common.hpp"
#include "solve/blas_guard.hpp"
#include "solve/sparse_cholesky.hpp"
#include "solve/sym_modes.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/UmfPackSupport>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <sstream>

namespace ew::response {

namespace {

using Cplx = std::complex<double>;
using SparseC = Eigen::SparseMatrix<Cplx, Eigen::ColMajor, int>;
constexpr Eigen::Index kHillMaxDirectDofs = 60000;  // as frf_fe3d: the direct solve is a check

// The ring of nodes a point of the mesh lies on: the 3-D nodes of its section node, by
// angle, equally spaced (beta_a = beta_0 + 2 pi a / Nr).
struct HillRing {
    mesh::FixedPoint point;
    std::vector<int> nodes;
    std::vector<double> beta;
    double theta = 0;  // the point's angle [rad]
    int smax() const { return static_cast<int>(nodes.size()) / 2; }
    // Weight mu_s of harmonic s (|s| <= smax): 1/2 on the Nyquist pair of an even ring.
    double mu(int s) const { return nodes.size() % 2 == 0 && std::abs(s) == smax() ? 0.5 : 1.0; }
};

HillRing hill_ring(const mesh::SolidMesh& mesh, const std::optional<Eigen::Vector3d>& zrt, const char* option) {
    HillRing ring;
    int a0 = -1;
    if (!zrt) {
        ring.point = mesh::solid_contact_point(mesh);
        a0 = ring.point.nodes.front();
    } else {
        ring.point = mesh::locate_in_solid(mesh, (*zrt)(0), (*zrt)(1), (*zrt)(2));
        for (size_t k = 0; k < ring.point.nodes.size(); ++k)
            if (ring.point.weights[k] > 1 - 1e-9) a0 = ring.point.nodes[k];
        if (a0 < 0)
            throw UsageError(std::string("frf --frame rotating: --") + option +
                             " is not a node of the mesh; the load that moves round the wheel is carried "
                             "between the nodes of a ring: give the z, r of a section node");
        ring.point.nodes = {a0};
        ring.point.weights = {1.0};
        ring.point.element = -1;
    }
    mesh::NodeRing r = mesh::node_ring(mesh, a0, std::string("frf --frame rotating: --") + option);
    ring.nodes = std::move(r.nodes);
    ring.beta = std::move(r.beta);
    ring.theta = mesh.node_theta[static_cast<size_t>(a0)];
    ring.point.theta = ring.theta;
    return ring;
}

// Cylindrical directions (columns r, t, z) at angle b in Cartesian components.
Eigen::Matrix3d hill_dirs(double b) {
    const double c = std::cos(b), s = std::sin(b);
    Eigen::Matrix3d d;
    d << c, -s, 0, s, c, 0, 0, 0, 1;
    return d;
}

// g_s = (mu_s / Nr) sum_a e^{i s beta_a} E_a in the coordinates `rows` (3 x m per node: the
// node's rows of the basis in cylindrical components at beta_a), m x 3.
Eigen::MatrixXcd hill_load(const HillRing& ring, const std::vector<Eigen::MatrixXd>& rows, int s) {
    Eigen::MatrixXcd g = Eigen::MatrixXcd::Zero(rows.front().cols(), 3);
    for (size_t a = 0; a < ring.nodes.size(); ++a) g += std::polar(1.0, s * ring.beta[a]) * rows[a].transpose();
    return g * (ring.mu(s) / static_cast<double>(ring.nodes.size()));
}

// The node's three Cartesian rows of X in cylindrical components at its angle (3 x m).
std::vector<Eigen::MatrixXd> hill_rows(const HillRing& ring, const Eigen::MatrixXd& X) {
    std::vector<Eigen::MatrixXd> out;
    for (size_t a = 0; a < ring.nodes.size(); ++a)
        out.push_back(hill_dirs(ring.beta[a]).transpose() * X.middleRows(3 * static_cast<Eigen::Index>(ring.nodes[a]), 3));
    return out;
}

// Unit loads of every ring node (n x 3 Nr, cylindrical directions).
Eigen::MatrixXd hill_ring_loads(const HillRing& ring, Eigen::Index n) {
    Eigen::MatrixXd E = Eigen::MatrixXd::Zero(n, 3 * static_cast<Eigen::Index>(ring.nodes.size()));
    for (size_t a = 0; a < ring.nodes.size(); ++a)
        E.block(3 * static_cast<Eigen::Index>(ring.nodes[a]), 3 * static_cast<Eigen::Index>(a), 3, 3) =
            hill_dirs(ring.beta[a]);
    return E;
}

using RowMajorC = Eigen::Matrix<Cplx, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// D(nu) = A0 + nu A1 - nu^2 I of the reduced model through the Hessenberg form of its
// linearisation, scaled by nu0 so that both blocks are of one size:
//     (L - nu I) [x; nu x / nu0] = [0; b / nu0],   L = [[0, nu0 I], [A0 / nu0, A1]] = Q H Q^H,
// so that D(nu)^{-1} b = Q_top (H - nu I)^{-1} Q_bot^H b / nu0 costs O(m^2) a frequency
// (a Hessenberg system) instead of a dense LU's O(m^3); a unitary reduction, stable also
// where L is defective (the rigid translations' double root at +-Omega).
struct HillPencil {
    RowMajorC H;
    std::vector<Eigen::MatrixXcd> load, read;  // Q_bot^H g_s / nu0 and Q_top^H r_s, 2m x 3
};

HillPencil hill_pencil(const Eigen::MatrixXcd& A0, const Eigen::MatrixXcd& A1, double nu0,
                       const std::vector<Eigen::MatrixXcd>& gf, const std::vector<Eigen::MatrixXcd>& gr) {
    const Eigen::Index m = A0.rows();
    Eigen::MatrixXcd L = Eigen::MatrixXcd::Zero(2 * m, 2 * m);
    L.topRightCorner(m, m).diagonal().setConstant(nu0);
    L.bottomLeftCorner(m, m) = A0 / nu0;
    L.bottomRightCorner(m, m) = A1;
    const Eigen::HessenbergDecomposition<Eigen::MatrixXcd> hd(L);
    HillPencil p;
    p.H = hd.matrixH();
    const Eigen::MatrixXcd Q = hd.matrixQ();
    for (const Eigen::MatrixXcd& g : gf) p.load.push_back(Q.bottomRows(m).adjoint() * g / nu0);
    for (const Eigen::MatrixXcd& r : gr) p.read.push_back(Q.topRows(m).adjoint() * r);
    return p;
}

// (H - nu I)^{-1} B for upper Hessenberg H: elimination with partial pivoting between
// adjacent rows, then back-substitution. A singular system gives non-finite entries
// (check_finite names the frequency).
Eigen::MatrixXcd hill_hessenberg_solve(const RowMajorC& H, double nu, Eigen::MatrixXcd B) {
    const Eigen::Index n = H.rows();
    RowMajorC A = H;
    A.diagonal().array() -= nu;
    for (Eigen::Index k = 0; k + 1 < n; ++k) {
        if (std::abs(A(k + 1, k)) > std::abs(A(k, k))) {
            A.row(k).tail(n - k).swap(A.row(k + 1).tail(n - k));
            B.row(k).swap(B.row(k + 1));
        }
        if (A(k + 1, k) == Cplx(0)) continue;
        const Cplx l = A(k + 1, k) / A(k, k);
        A.row(k + 1).tail(n - k - 1) -= l * A.row(k).tail(n - k - 1);
        B.row(k + 1) -= l * B.row(k);
    }
    for (Eigen::Index k = n - 1; k >= 0; --k) {
        if (k + 1 < n) B.row(k) -= A.row(k).tail(n - k - 1) * B.bottomRows(n - k - 1);
        B.row(k) /= A(k, k);
    }
    return B;
}

}  // namespace

HillFrf frf_rotating(const models::Fe3dMatrices& m, const FrfSpec& spec, int sidebands) {
    models::require_frame(m.asymmetry, "rotating", "frf --frame rotating");
    if (spec.damping.kind == DampingKind::Modal)
        throw UsageError(
            "frf --frame rotating: modal loss factors need labelled modes, which an imperfect wheel's 3-D model has not "
            "(a mode holds several harmonics); use --damping hysteretic|viscous|none (material damping, exact in the "
            "rotating frame)");
    if (!spec.harmonics.empty()) throw UsageError("frf --harmonics is for Model 3; --frame rotating sums every harmonic");
    if (sidebands < 0) throw UsageError("frf --sidebands must be >= 0");
    HillFrf out;
    FrfResult& r = out.direct;
    r = begin_result("fe3d", spec);
    const HillRing fr =
        hill_ring(m.mesh, spec.force_point ? spec.force_point : spec.point, spec.force_point ? "force-point" : "point");
    const HillRing rr = spec.force_point ? hill_ring(m.mesh, spec.point, "point") : fr;
    r.force_point = fr.point;
    r.response_point = rr.point;
    out.force_ring = static_cast<int>(fr.nodes.size());
    out.response_ring = static_cast<int>(rr.nodes.size());
    out.load_harmonics = 2 * fr.smax() + 1;
    for (int p = -sidebands; p <= sidebands; ++p)
        if (p != 0) out.sidebands.push_back(p);
    const int P2 = 2 * sidebands + 1;  // index p + sidebands; p = 0 is the direct term

    const std::vector<double> freqs = spec.frequencies_hz.empty() ? frequency_grid(spec.grid, {}) : spec.frequencies_hz;
    require_frequency_memory(freqs.size(), static_cast<size_t>(P2));
    const auto N = static_cast<Eigen::Index>(freqs.size());
    r.freq_hz = Eigen::Map<const Eigen::VectorXd>(freqs.data(), N);
    std::vector<Eigen::MatrixXcd> H(static_cast<size_t>(P2), Eigen::MatrixXcd::Zero(N, 9));
    const double Omega = spec.Omega;
    const Eigen::Index n = m.K.rows();

    const MemoryBudget::Hold rf_held =
        process_memory_budget().hold(models::rotating_frame_bytes(m), "rotating-frame Coriolis and stiffening");
    const models::RotatingFrameFe3d rf = models::rotating_frame(m);

    // Adds to H(k) the contribution of load harmonic s, given X = D(w + s Omega)^{-1} g_s in
    // the coordinates of `rrows` (the response ring's rows).
    auto accumulate = [&](Eigen::Index k, int s, const Eigen::MatrixXcd& X, const std::vector<Eigen::MatrixXcd>& rload) {
        for (int p = -sidebands; p <= sidebands; ++p) {
            const int sr = s - p;
            if (std::abs(sr) > rr.smax()) continue;
            const Cplx phase = std::polar(1.0, -s * fr.theta + sr * rr.theta);
            const Eigen::Matrix3cd h = phase * (rload[static_cast<size_t>(sr + rr.smax())].adjoint() * X);
            Eigen::MatrixXcd& Hp = H[static_cast<size_t>(p + sidebands)];
            for (int a = 0; a < 3; ++a)
                for (int b = 0; b < 3; ++b) Hp(k, 3 * a + b) += h(a, b);
        }
    };

    char line[400];
    if (spec.method == FrfMethod::Direct) {
        if (n > kHillMaxDirectDofs)
            throw UsageError("frf --frame rotating --method direct solves the " + std::to_string(n) +
                             "-DOF 3-D system for every harmonic of the load at every frequency, above the " +
                             std::to_string(kHillMaxDirectDofs) + " it is meant for: omit --method (reduced)");
        // The loads as full vectors: hill_load on the Cartesian rows of the ring nodes.
        auto full_loads = [&](const HillRing& ring) {
            std::vector<Eigen::MatrixXcd> g;
            for (int s = -ring.smax(); s <= ring.smax(); ++s) {
                Eigen::MatrixXcd v = Eigen::MatrixXcd::Zero(n, 3);
                for (size_t a = 0; a < ring.nodes.size(); ++a)
                    v.middleRows(3 * static_cast<Eigen::Index>(ring.nodes[a]), 3) +=
                        std::polar(1.0, s * ring.beta[a]) * hill_dirs(ring.beta[a]).cast<Cplx>();
                g.push_back(v * (ring.mu(s) / static_cast<double>(ring.nodes.size())));
            }
            return g;
        };
        const std::vector<Eigen::MatrixXcd> gf = full_loads(fr), gr = spec.force_point ? full_loads(rr) : gf;
        const io::SparseReal K0 = m.K + Omega * Omega * rf.Ks;
        const SparseC Kc = m.K.cast<Cplx>(), Mc = m.M.cast<Cplx>(), Cc = rf.C.cast<Cplx>(), K0c = K0.cast<Cplx>();
        Progress progress("frf: frequencies (3-D direct solves, every load harmonic)", static_cast<long>(N));
        for (Eigen::Index k = 0; k < N; ++k) {
            const double w = units::hz_to_rad(freqs[static_cast<size_t>(k)]);
            std::unique_ptr<Eigen::UmfPackLU<SparseC>> lu;
            SparseC D;  // UMFPACK's solve reads the matrix factorised: kept with lu
            double nu_lu = std::numeric_limits<double>::quiet_NaN();
            for (int s = -fr.smax(); s <= fr.smax(); ++s) {
                const double nu = w + s * Omega;
                if (!lu || nu != nu_lu) {  // at rest every harmonic is at w: one factorisation
                    lu.reset();
                    D = K0c - (nu * nu) * Mc + Cplx(0, 2.0 * nu * Omega) * Cc;
                    const double g = spec.damping.factor(nu);
                    if (g != 0) D += Cplx(0, g) * Kc;
                    std::lock_guard<std::mutex> lock(solve::blas_mutex());
                    lu = std::make_unique<Eigen::UmfPackLU<SparseC>>(D);
                    if (lu->info() != Eigen::Success)
                        throw NumericalError("frf --frame rotating: the dynamic stiffness is singular at " +
                                             io::text::fmt("%.6g", units::rad_to_hz(nu)) + " Hz of the rotating frame (" +
                                             io::text::fmt("%.6g", freqs[static_cast<size_t>(k)]) + " Hz, load harmonic " +
                                             std::to_string(s) + "): add damping");
                    nu_lu = nu;
                }
                Eigen::MatrixXcd X;
                {
                    std::lock_guard<std::mutex> lock(solve::blas_mutex());
                    X = lu->solve(gf[static_cast<size_t>(s + fr.smax())]);
                }
                accumulate(k, s, X, gr);
            }
            progress.step();
        }
        std::snprintf(line, sizeof line,
                      "Model 1 in the rotating frame, Hill's method: %d load harmonics, each a direct sparse LU (UMFPACK) "
                      "of the %ld-DOF 3-D system at every frequency (grid not refined)",
                      out.load_harmonics, static_cast<long>(n));
    } else {
        const int smax = std::max(fr.smax(), rr.smax());
        const double f_hi = spec.frequencies_hz.empty() ? spec.grid.f_hi : spec.frequencies_hz.back();
        const double nu_max = units::hz_to_rad(f_hi) + smax * Omega;
        const double wb = spec.basis_fmax_hz > 0 ? units::hz_to_rad(spec.basis_fmax_hz)
                                                 : std::max(2 * nu_max, nu_max + units::hz_to_rad(2000.0));
        Progress basis("frf: rotating-frame basis (non-rotating modes, truncation vectors, ring statics)");
        const solve::SymModes sm = solve::lowest_modes(m.K, m.M, wb * wb);
        std::vector<Eigen::Index> band;
        for (Eigen::Index j = 0; j < sm.lambda.size(); ++j)
            if (sm.lambda(j) < nu_max * nu_max) band.push_back(j);
        const Eigen::MatrixXd Ef = hill_ring_loads(fr, n);
        const Eigen::MatrixXd Er = spec.force_point ? hill_ring_loads(rr, n) : Eigen::MatrixXd(n, 0);
        const Eigen::Index cols = sm.X.cols() + 2 * static_cast<Eigen::Index>(band.size()) + Ef.cols() + Er.cols();
        process_memory_budget().require(
            {{"rotating-frame basis (" + std::to_string(cols) + " vectors)", 3.0 * 8.0 * static_cast<double>(n * cols)}},
            "ask for a lower --f top or --basis-fmax, or use a coarser mesh");
        Eigen::MatrixXd F(n, 2 * static_cast<Eigen::Index>(band.size()) + Ef.cols() + Er.cols());
        for (size_t j = 0; j < band.size(); ++j) {
            F.col(2 * static_cast<Eigen::Index>(j)) = rf.C * sm.X.col(band[j]);
            F.col(2 * static_cast<Eigen::Index>(j) + 1) = rf.Ks * sm.X.col(band[j]);
        }
        F.rightCols(Ef.cols() + Er.cols()) << Ef, Er;
        {
            solve::SparseCholesky chol;
            const double sigma = -1e-2 * nu_max * nu_max;
            chol.factorize(io::SparseReal(m.K - sigma * m.M));
            chol.solve_in_place(F);
        }
        Eigen::MatrixXd Q(n, cols);
        Q << sm.X, F;
        F = Eigen::MatrixXd();
        const Psi psi = rayleigh_ritz(m.K, m.M, Q);
        Q = Eigen::MatrixXd();
        const Eigen::MatrixXd& X = psi.X;
        const Eigen::Index mb = X.cols();
        Eigen::MatrixXd Cr = X.transpose() * (rf.C * X), Ksr = X.transpose() * (rf.Ks * X);
        Cr = (0.5 * (Cr - Cr.transpose())).eval();
        Ksr = (0.5 * (Ksr + Ksr.transpose())).eval();
        const Eigen::MatrixXd K0r = Eigen::MatrixXd(psi.w2.asDiagonal()) + Omega * Omega * Ksr;
        r.basis_size = static_cast<int>(mb);
        auto loads = [&](const HillRing& ring) {
            const std::vector<Eigen::MatrixXd> rows = hill_rows(ring, X);
            std::vector<Eigen::MatrixXcd> g;
            for (int s = -ring.smax(); s <= ring.smax(); ++s) g.push_back(hill_load(ring, rows, s));
            return g;
        };
        const std::vector<Eigen::MatrixXcd> gf = loads(fr), gr = spec.force_point ? loads(rr) : gf;
        // One pencil per damping sign (hysteretic: K (1 + i eta sgn nu)); viscous and none
        // are polynomial in nu, one pencil for all.
        const Eigen::MatrixXcd A1 = Cplx(0, 2.0 * Omega) * Cr.cast<Cplx>() +
                                    (spec.damping.kind == DampingKind::Viscous
                                         ? Eigen::MatrixXcd(Cplx(0, spec.damping.beta) * psi.w2.cast<Cplx>().asDiagonal())
                                         : Eigen::MatrixXcd::Zero(mb, mb));
        const bool signed_damping = spec.damping.kind == DampingKind::Hysteretic;
        const double nu0 = std::max(nu_max, 1.0);
        std::vector<HillPencil> pencil;
        for (int sign : signed_damping ? std::vector<int>{1, -1} : std::vector<int>{0}) {
            Eigen::MatrixXcd A0 = K0r.cast<Cplx>();
            if (sign != 0) A0.diagonal() += Cplx(0, sign * spec.damping.eta) * psi.w2.cast<Cplx>();
            pencil.push_back(hill_pencil(A0, A1, nu0, gf, gr));
        }
        basis.step();
        Progress progress("frf: frequencies (reduced rotating-frame system, every load harmonic)", static_cast<long>(N));
        parallel_for(static_cast<int>(N), spec.threads, [&](int kk, int) {
            const Eigen::Index k = kk;
            const double w = units::hz_to_rad(freqs[static_cast<size_t>(k)]);
            const int S = fr.smax();
            if (Omega == 0) {  // every harmonic at w: one system, all loads at once
                const HillPencil& pc = pencil.front();
                Eigen::MatrixXcd B(2 * mb, 3 * (2 * S + 1));
                for (int s = -S; s <= S; ++s) B.middleCols(3 * (s + S), 3) = pc.load[static_cast<size_t>(s + S)];
                const Eigen::MatrixXcd Y = hill_hessenberg_solve(pc.H, w, std::move(B));
                for (int s = -S; s <= S; ++s) accumulate(k, s, Y.middleCols(3 * (s + S), 3), pc.read);
            } else {
                for (int s = -S; s <= S; ++s) {
                    const double nu = w + s * Omega;
                    if (signed_damping && nu == 0) {  // sgn 0: undamped, neither pencil; a dense solve
                        Eigen::MatrixXcd D = K0r.cast<Cplx>();
                        accumulate(k, s, D.partialPivLu().solve(gf[static_cast<size_t>(s + S)]), gr);
                        continue;
                    }
                    const HillPencil& pc = pencil[signed_damping && nu < 0 ? 1 : 0];
                    accumulate(k, s, hill_hessenberg_solve(pc.H, nu, pc.load[static_cast<size_t>(s + S)]), pc.read);
                }
            }
            progress.step();
        });
        std::snprintf(
            line, sizeof line,
            "Model 1 in the rotating frame, Hill's method: %d load harmonics, each solved on a %ld-vector Ritz "
            "basis (non-rotating modes below %.0f Hz, truncation vectors through C and Ks, static responses "
            "at the %d + %d ring nodes; its linearisation in Hessenberg form) at every frequency (grid not refined)",
            out.load_harmonics, static_cast<long>(mb), units::rad_to_hz(wb), out.force_ring,
            spec.force_point ? out.response_ring : 0);
    }
    r.H = H[static_cast<size_t>(sidebands)];
    check_finite(r);
    for (int p : out.sidebands) out.H.push_back(H[static_cast<size_t>(p + sidebands)]);
    r.method = line;
    return out;
}

Eigen::MatrixXcd sideband_values(const HillFrf& h, size_t j) {
    Eigen::MatrixXcd Q = h.H[j];
    const FrfResult& r = h.direct;
    for (Eigen::Index k = 0; k < Q.rows(); ++k) {
        const double w = units::hz_to_rad(r.freq_hz(k)) + h.sidebands[j] * r.Omega;
        if (r.quantity == Quantity::Mobility) Q.row(k) *= Cplx(0, w);
        if (r.quantity == Quantity::Accelerance) Q.row(k) *= -w * w;
    }
    return Q;
}

void put_frf_rotating(io::MatFile& f, const HillFrf& h) {
    put_frf(f, h.direct);
    f.set("frame", std::string("rotating"));
    const auto P2 = static_cast<Eigen::Index>(h.sidebands.size());
    const Eigen::Index N = h.direct.freq_hz.size();
    Eigen::MatrixXd re(N, 9 * P2), im(N, 9 * P2), off(P2, 1);
    for (Eigen::Index j = 0; j < P2; ++j) {
        const Eigen::MatrixXcd Q = sideband_values(h, static_cast<size_t>(j));
        re.middleCols(9 * j, 9) = Q.real();
        im.middleCols(9 * j, 9) = Q.imag();
        off(j) = units::rad_to_hz(h.sidebands[static_cast<size_t>(j)] * h.direct.Omega);
    }
    f.set("sidebands", io::IntArray::column(std::vector<std::int64_t>(h.sidebands.begin(), h.sidebands.end())));
    f.set("sideband_freq_offset_hz", off);
    f.set("sideband_H_re", re);
    f.set("sideband_H_im", im);
    f.set("load_harmonics", io::scalar_value(h.load_harmonics));
    Eigen::MatrixXd ring(1, 2);
    ring << h.force_ring, h.response_ring;
    f.set("ring_nodes", ring);
}

std::string frf_rotating_tsv(const HillFrf& h) {
    const FrfResult& r = h.direct;
    std::vector<Eigen::MatrixXcd> Q{quantity_values(r)};
    std::vector<int> p{0};
    for (size_t j = 0; j < h.sidebands.size(); ++j) {
        Q.push_back(sideband_values(h, j));
        p.push_back(h.sidebands[j]);
    }
    std::ostringstream o;
    o << "freq_hz\tsideband\tresponse_hz";
    put_term_header(o);
    o << '\n';
    for (Eigen::Index k = 0; k < r.freq_hz.size(); ++k)
        for (size_t j = 0; j < Q.size(); ++j) {
            o << io::text::fmt("%.10g", r.freq_hz(k)) << '\t' << p[j] << '\t'
              << io::text::fmt("%.10g", r.freq_hz(k) + units::rad_to_hz(p[j] * r.Omega));
            put_term_cells(o, Q[j], k);
            o << '\n';
        }
    return o.str();
}

}  // namespace ew::response
