#include "analysis/campbell_fe3d.hpp"

#include "analysis/modes_axi.hpp"
#include "analysis/labels_fe3d.hpp"
#include "analysis/labels_wheelset.hpp"
#include "core/errors.hpp"
#include "core/memory_budget.hpp"
#include "core/parallel.hpp"
#include "core/progress.hpp"
#include "core/units.hpp"
#include "models/rotating_frame_fe3d.hpp"
#include "solve/gyro_qep_common.hpp"
#include "solve/gyro_fe3d.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace ew::analysis {

namespace {

// A wheelset's coincident roots (its two wheels' modes, split by about 1e-10: below what
// the solver resolves) are any mix of the mirror-symmetric and antisymmetric shapes. Each
// such cluster (kReducedClusterTol: these are the reduced model's roots) is
// M-orthonormalised and turned into parity shapes, symmetric first, as Model 3 does
// (campbell.cpp), so that the wheels' parity is a label and not chance. A cluster already
// of one parity each keeps its shapes, only ordered.
void mirror_parity(const std::vector<int>& mir, const io::SparseReal& M, std::vector<solve::Fe3dGyroRoot>& roots) {
    for (size_t i = 0; i < roots.size();) {
        size_t j = i + 1;
        while (j < roots.size() &&
               std::abs(roots[j].omega - roots[j - 1].omega) <= solve::detail::kReducedClusterTol * std::abs(roots[j].omega))
            ++j;
        const auto c = static_cast<Eigen::Index>(j - i);
        if (c >= 2) {
            Eigen::MatrixXcd X(roots[i].x.size(), c);
            for (Eigen::Index q = 0; q < c; ++q) X.col(q) = roots[i + static_cast<size_t>(q)].x;
            // M-orthonormal (Cholesky of the Gram matrix): any basis of a degenerate root's
            // space is one of its modes.
            Eigen::LLT<Eigen::MatrixXcd> llt(Eigen::MatrixXcd(X.adjoint() * (M * X)));
            if (llt.info() == Eigen::Success) {
                X = llt.matrixU().solve<Eigen::OnTheRight>(X);
                split_mirror_cluster(mir, M, X);
                for (Eigen::Index q = 0; q < c; ++q) {
                    Eigen::VectorXcd x = X.col(q);
                    solve::detail::normalise_mode(x, M);
                    roots[i + static_cast<size_t>(q)].x = std::move(x);
                }
            }
        }
        i = j;
    }
}

}  // namespace

CampbellRoot label_fe3d_root(int speed, std::complex<double> omega, const Eigen::VectorXd& xr, const Eigen::VectorXd& xi,
                             const Fe3dModeLabeller& labeller) {
    CampbellRoot r;
    r.speed = speed;
    const double f = units::rad_to_hz(std::abs(omega.real()));
    Fe3dModeLabel lab = labeller.label(xr, xi, f, kRigidHz);
    r.h = std::abs(lab.h);
    r.label = lab.label;
    // A wave along +theta travels with the rotation (Omega > 0 about +z).
    r.direction = (r.h == 0 || f < kRigidHz) ? kStanding : (lab.h > 0 ? kForward : kBackward);
    r.omega = r.direction == kBackward ? -std::conj(omega) : omega;
    return r;
}

void sort_campbell_point(std::vector<CampbellRoot>& roots) {
    std::stable_sort(roots.begin(), roots.end(), [](const CampbellRoot& a, const CampbellRoot& b) {
        if (a.h != b.h) return a.h < b.h;
        return a.omega.real() < b.omega.real();
    });
}

CampbellResult campbell_fe3d(const models::Fe3dMatrices& m, const CampbellSpec& spec, const Fe3dCampbellOptions& options) {
    models::require_frame(m.asymmetry, spec.frame == Frame::Fixed ? "fixed" : "rotating", "campbell");
    if (spec.full_solver) throw UsageError("--full: the unreduced solver is for the axi model (too large in 3-D)");
    solve::Fe3dGyroOptions opt;
    opt.omega_max = units::hz_to_rad(spec.fmax_hz);
    opt.basis_factor = spec.basis_factor;
    opt.rel_tol = spec.rel_tol;
    opt.sturm = options.sturm;
    opt.threads = spec.threads;
    // The rotating frame (docs/rotating-frame.md): the same eigenproblem with the Coriolis
    // C for G and Kg - Mj for Ks, built from their own pieces (not by shifting the fixed
    // frame's roots), so that comparing the two frames tests both.
    models::RotatingFrameFe3d rf;
    MemoryBudget::Hold rf_held;
    if (spec.frame == Frame::Rotating) {
        rf_held = process_memory_budget().hold(models::rotating_frame_bytes(m), "rotating-frame Coriolis and stiffening");
        process_memory_budget().require({}, "use a coarser mesh (--size, --sectors)");
        rf = models::rotating_frame(m);
    }
    const bool rot = spec.frame == Frame::Rotating;
    solve::Fe3dGyroMatrices gm{&m.K, rot ? &rf.Ks : &m.Ks, rot ? &rf.C : &m.G, &m.M};
    Progress basis("campbell: non-rotating basis (factorisation, Lanczos)");
    solve::Fe3dGyroscopicSolver solver(gm, opt);
    basis.finish();
    const int ns = static_cast<int>(spec.Omega.size());
    return campbell_fe3d_sweep(m, spec, solver.basis_size(), std::max(1, std::min(spec.threads, ns)),
                               [&](double Omega) { return solver.solve(Omega); });
}

CampbellResult campbell_fe3d_sweep(const models::Fe3dMatrices& m, const CampbellSpec& spec, Eigen::Index basis_size,
                                   int workers, const SolidPointSolver& solve) {
    const int ns = static_cast<int>(spec.Omega.size());
    const double n = static_cast<double>(m.M.rows());
    // Each speed enriches its own copy of the reduced basis V (n x q).
    const MemoryBudget::Hold bases_held = process_memory_budget().hold(
        8.0 * n * static_cast<double>(basis_size) * (1 + workers), "reduced basis and a copy per worker");
    // Each speed's roots are labelled by the worker that found them, and their complex
    // shapes dropped there: the sweep keeps one copy of every shape, the result's.
    const Fe3dModeLabeller labeller(m.mesh, m.material);
    std::vector<solve::Fe3dGyroSolution> sol(ns);
    std::vector<std::vector<CampbellRoot>> found(ns);
    Progress sweep("campbell: speeds", ns);
    auto point = [&](int s, int) {
        sol[s] = solve(spec.Omega[s]);
        if (labeller.wheelset()) mirror_parity(labeller.mirror(), m.M, sol[s].roots);
        for (auto& gr : sol[s].roots) {
            Eigen::VectorXd xr = gr.x.real(), xi = gr.x.imag();
            gr.x.resize(0);
            CampbellRoot r = label_fe3d_root(s, gr.omega, xr, xi, labeller);
            r.error_hz = units::rad_to_hz(gr.error_estimate);
            if (spec.keep_vectors) {
                r.x = std::move(xr);
                r.xi = std::move(xi);
            }
            found[s].push_back(std::move(r));
        }
        sort_campbell_point(found[s]);
        sweep.step();
    };
    // The first speed's root count, times the speeds, sizes the result before the sweep
    // allocates it (as for Model 3, campbell.cpp): the result's shapes and the container's
    // copy, real and imaginary parts; a quarter more for the count's change with speed.
    point(0, 0);
    const double shapes = spec.keep_vectors ? 2.0 * 16.0 * n : 0.0;
    const MemoryBudget::Hold result =
        process_memory_budget().hold(1.25 * static_cast<double>(found[0].size()) * ns * (sizeof(CampbellRoot) + shapes),
                                     spec.keep_vectors ? "roots and their mode shapes" : "roots");
    process_memory_budget().require({}, "ask for fewer speeds or a lower --fmax, or write --tsv (no mode shapes)");
    parallel_for(ns - 1, workers, [&](int t, int worker) { point(t + 1, worker); });
    sweep.finish();

    CampbellResult out = empty_campbell(spec);
    for (int s = 0; s < ns; ++s) {
        const solve::Fe3dGyroSolution& g = sol[s];
        ++out.points;
        out.certified_points += g.certified ? 1 : 0;
        out.refined_roots += g.enriched;
        for (auto& r : found[s]) out.roots.push_back(std::move(r));
    }
    return out;
}

}  // namespace ew::analysis

namespace ew::analysis {

void put_fe3d_campbell(io::MatFile& f, const CampbellResult& r, const models::Fe3dMatrices& m) {
    f.set("model", std::string("fe3d"));
    put_campbell_roots(f, r);
    f.set("stiffening", std::string(models::to_string(m.stiffening)));
    f.set("R0", io::scalar_value(m.mesh.R0));
    const Eigen::Index n = m.M.rows();
    Eigen::MatrixXd X = campbell_vectors(r, n, false);
    if (X.cols() == static_cast<Eigen::Index>(r.roots.size()) && X.cols() > 0) {
        f.set("X", std::move(X));
        f.set("Xi", campbell_vectors(r, n, true));
    }
    f.set("M", m.M);
    mesh::put_solid_mesh(f, m.mesh, "mesh_");
}

}  // namespace ew::analysis
