#include "analysis/modal_campbell.hpp"
#include "analysis/solid_campbell.hpp"

#include "analysis/axi_modes.hpp"
#include "analysis/solid_mode_labels.hpp"
#include "core/errors.hpp"
#include "core/parallel.hpp"
#include "core/units.hpp"
#include "solve/dense_gyro.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

namespace ew::analysis {
namespace {

using Cplx = std::complex<double>;
constexpr double kZeroBand = 6.283185307179586;  // 1 Hz [rad/s], as the 3-D solver

struct Root {
    Cplx omega;
    Eigen::VectorXcd z;
    double error = 0;
};

struct Point {
    std::vector<Root> roots;  // Re omega >= 0 in the band
    bool certified = false;
};

// First-order error estimate from the reduced residual, ||r|| ||z|| / |z^H P'(omega) z|.
double estimate(const Eigen::MatrixXd& K0, const Eigen::MatrixXd& G, double Omega, Cplx omega, const Eigen::VectorXcd& z) {
    const Cplx i(0, 1);
    const Eigen::VectorXcd Gz = G.cast<Cplx>() * z;
    const Eigen::VectorXcd r = K0.cast<Cplx>() * z - (omega * omega) * z - (2.0 * i * Omega * omega) * Gz;
    const Cplx slope = std::abs(omega) < kZeroBand ? Cplx(2 * kZeroBand) : z.dot(-2.0 * omega * z - (2.0 * i * Omega) * Gz);
    if (std::abs(slope) == 0) return std::numeric_limits<double>::infinity();
    return r.norm() * z.norm() / std::abs(slope);
}

Point solve_point(const models::ModalMatrices& m, double Omega, double wmax, double rel_tol, bool ks_symmetric) {
    const Eigen::MatrixXd K0 = m.K + (Omega * Omega) * m.Ks;
    solve::DenseGyroRoots d = solve::dense_gyroscopic_roots(K0, m.G, Omega);
    const Eigen::VectorXcd& omega = d.omega;
    const Eigen::Index nr = omega.size();
    std::vector<Eigen::Index> in_band, zeros, positive;
    for (Eigen::Index k = 0; k < nr; ++k)
        if (std::abs(omega[k].real()) < wmax) in_band.push_back(k);
    for (Eigen::Index k : in_band) {
        if (std::abs(omega[k]) < kZeroBand) zeros.push_back(k);
        else if (omega[k].real() > 0) positive.push_back(k);
    }
    // A rigid motion is a double zero root of the linearisation: half of them, as exact
    // zeros, their shapes the null space of K0 (the defective eigenvectors are ill-determined).
    std::sort(zeros.begin(), zeros.end(), [&](auto a, auto b) { return omega[a].real() > omega[b].real(); });
    zeros.resize((zeros.size() + 1) / 2);
    Point p;
    if (!zeros.empty()) {
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (K0 + K0.transpose()));
        for (size_t j = 0; j < zeros.size(); ++j) {
            Root r;
            r.omega = 0.0;
            r.z = es.eigenvectors().col(static_cast<Eigen::Index>(j)).cast<Cplx>();
            r.error = estimate(K0, m.G, Omega, 0.0, r.z);
            p.roots.push_back(std::move(r));
        }
    }
    const Cplx i(0, 1);
    for (Eigen::Index k : positive) {
        Root r;
        r.omega = omega[k];
        r.z = d.Z.col(k);  // its scale does not matter to the estimate nor to the Rayleigh root
        double gap = std::numeric_limits<double>::infinity();
        for (Eigen::Index j = 0; j < nr; ++j)
            if (j != k) gap = std::min(gap, std::abs(omega[j] - omega[k]));
        const double e1 = estimate(K0, m.G, Omega, r.omega, r.z);
        r.error = std::min(e1, e1 * e1 / gap);
        // Symmetric Ks: P is Hermitian; a root whose imaginary part is the dense solver's
        // noise is replaced by the (real) Rayleigh-functional root, as in the 3-D solver.
        if (ks_symmetric) {
            const Eigen::VectorXcd Gz = m.G.cast<Cplx>() * r.z;
            const double a = r.z.squaredNorm(), b = r.z.dot(-2.0 * i * Omega * Gz).real(),
                         c = r.z.dot(K0.cast<Cplx>() * r.z).real();
            const double disc = b * b + 4 * a * c;
            if (a > 0 && disc >= 0 &&
                std::abs(r.omega.imag()) <= std::max(rel_tol * std::abs(r.omega), 10 * r.error)) {
                const double w1 = (b + std::sqrt(disc)) / (2 * a), w2 = (b - std::sqrt(disc)) / (2 * a);
                r.omega = std::abs(w1 - r.omega.real()) <= std::abs(w2 - r.omega.real()) ? w1 : w2;
            }
        }
        p.roots.push_back(std::move(r));
    }
    std::stable_sort(p.roots.begin(), p.roots.end(), [](const Root& a, const Root& b) { return a.omega.real() < b.omega.real(); });
    if (ks_symmetric) {
        // Inertia of the Hermitian P(wmax) = K0 - wmax^2 I - 2 i Omega wmax G: its negative
        // eigenvalues count the roots in (-wmax, wmax), both signs (formulation of the 3-D
        // solver's certificate); each negative eigenvalue is one root per sign.
        Eigen::MatrixXcd H = (K0 - (wmax * wmax) * Eigen::MatrixXd::Identity(K0.rows(), K0.cols())).cast<Cplx>() -
                             (2.0 * i * Omega * wmax) * m.G.cast<Cplx>();
        H = 0.5 * (H + H.adjoint()).eval();
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> es(H, Eigen::EigenvaluesOnly);
        int neg = 0;
        for (Eigen::Index j = 0; j < es.eigenvalues().size(); ++j) neg += es.eigenvalues()[j] < 0 ? 1 : 0;
        p.certified = 2 * neg == static_cast<int>(in_band.size());
    }
    return p;
}

}  // namespace

CampbellResult campbell_modal(const models::ModalMatrices& m, const CampbellSpec& spec) {
    if (spec.frame != Frame::Fixed)
        throw UsageError("--frame rotating: the modal model is solved in the fixed (Eulerian) frame only");
    if (spec.full_solver) throw UsageError("--full: the unreduced solver is for the axi model");
    const double wmax = units::hz_to_rad(spec.fmax_hz);
    const bool ks_symmetric = (m.Ks - m.Ks.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * m.Ks.cwiseAbs().maxCoeff();
    const int ns = static_cast<int>(spec.Omega.size());
    const SolidModeLabeller labeller(m.mesh);
    std::vector<Point> pts(ns);
    std::vector<std::vector<CampbellRoot>> labelled(ns);
    // Each speed is one task: its roots, then their 3-D shapes Phi Z in one product (a
    // pass over Phi for all roots rather than one per root), phase, scale and labels.
    parallel_for(ns, spec.threads, [&](int s, int) {
        pts[s] = solve_point(m, spec.Omega[s], wmax, spec.rel_tol, ks_symmetric);
        std::vector<Root>& roots = pts[s].roots;
        const Eigen::Index nr = static_cast<Eigen::Index>(roots.size()), k = m.size();
        Eigen::MatrixXd Zr(k, nr), Zi(k, nr);
        for (Eigen::Index j = 0; j < nr; ++j) {
            Zr.col(j) = roots[j].z.real();
            Zi.col(j) = roots[j].z.imag();
        }
        Eigen::MatrixXd Xr = m.Phi * Zr, Xi = m.Phi * Zi;
        for (Eigen::Index j = 0; j < nr; ++j) {
            Root& gr = roots[j];
            // Phase and scale as the 3-D solver's roots: the largest entry of x real
            // positive, z^H z = x^H M x = 1.
            Eigen::Index imax = 0;
            double amax = -1;
            for (Eigen::Index i = 0; i < Xr.rows(); ++i) {
                const double a = std::hypot(Xr(i, j), Xi(i, j));
                if (a > amax * (1.0 + 1e-9)) {
                    amax = a;
                    imax = i;
                }
            }
            Cplx c = amax > 0 ? std::conj(Cplx(Xr(imax, j), Xi(imax, j))) / amax : Cplx(1.0);
            const double nz = (gr.z * c).norm();
            if (nz > 0) c /= nz;
            gr.z *= c;
            const Eigen::VectorXd xr = c.real() * Xr.col(j) - c.imag() * Xi.col(j);
            const Eigen::VectorXd xi = c.imag() * Xr.col(j) + c.real() * Xi.col(j);
            CampbellRoot r = label_solid_root(s, gr.omega, xr, xi, labeller);
            r.error_hz = units::rad_to_hz(gr.error);
            if (spec.keep_vectors) {
                r.x = gr.z.real();
                r.xi = gr.z.imag();
            }
            labelled[s].push_back(std::move(r));
        }
        roots.clear();
    });

    CampbellResult out = empty_campbell(spec);
    for (int s = 0; s < ns; ++s) {
        ++out.points;
        out.certified_points += pts[s].certified ? 1 : 0;
        std::vector<CampbellRoot>& roots = labelled[s];
        sort_campbell_point(roots);
        for (auto& r : roots) out.roots.push_back(std::move(r));
    }
    return out;
}

void put_modal_campbell(io::MatFile& f, const CampbellResult& r, const models::ModalMatrices& m) {
    f.set("model", std::string("modal"));
    put_campbell_roots(f, r);
    f.set("stiffening", std::string(models::to_string(m.stiffening)));
    f.set("R0", io::scalar_value(m.mesh.R0));
    const Eigen::Index k = m.size();
    Eigen::MatrixXd X = campbell_vectors(r, k, false);
    if (X.cols() == static_cast<Eigen::Index>(r.roots.size()) && X.cols() > 0) {
        f.set("X", X);
        f.set("Xi", campbell_vectors(r, k, true));
    }
    Eigen::MatrixXd freq(k, 1);
    for (Eigen::Index i = 0; i < k; ++i) freq(i, 0) = m.modes[i].freq_hz;
    f.set("basis_freq_hz", freq);
    f.set("Phi", m.Phi);
    mesh::put_solid_mesh(f, m.mesh, "mesh_");
}

}  // namespace ew::analysis
