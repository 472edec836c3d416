#include "analysis/solid_campbell.hpp"

#include "analysis/axi_modes.hpp"
#include "analysis/solid_mode_labels.hpp"
#include "core/errors.hpp"
#include "core/parallel.hpp"
#include "core/progress.hpp"
#include "core/units.hpp"
#include "solve/gyro_solid.hpp"

#include <algorithm>
#include <cmath>

namespace ew::analysis {

CampbellRoot label_solid_root(int speed, std::complex<double> omega, const Eigen::VectorXd& xr,
                              const Eigen::VectorXd& xi, const SolidModeLabeller& labeller) {
    CampbellRoot r;
    r.speed = speed;
    const double f = units::rad_to_hz(std::abs(omega.real()));
    SolidModeLabel lab = labeller.label(xr, xi, f, kRigidHz);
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

CampbellResult campbell_solid(const models::Fe3dMatrices& m, const CampbellSpec& spec,
                              const SolidCampbellOptions& options) {
    if (spec.frame != Frame::Fixed)
        throw UsageError("--frame rotating: the 3-D model is solved in the fixed (Eulerian) frame only");
    if (spec.full_solver) throw UsageError("--full: the unreduced solver is for the axi model (too large in 3-D)");
    solve::SolidGyroOptions opt;
    opt.omega_max = units::hz_to_rad(spec.fmax_hz);
    opt.basis_factor = spec.basis_factor;
    opt.rel_tol = spec.rel_tol;
    opt.sturm = options.sturm;
    opt.threads = spec.threads;
    solve::SolidGyroMatrices gm{&m.K, &m.Ks, &m.G, &m.M};
    Progress basis("campbell: non-rotating basis (factorisation, Lanczos)");
    solve::SolidGyroscopicSolver solver(gm, opt);
    basis.finish();

    const int ns = static_cast<int>(spec.Omega.size());
    std::vector<solve::SolidGyroSolution> sol(ns);
    Progress sweep("campbell: speeds", ns);
    parallel_for(ns, spec.threads, [&](int s, int) {
        sol[s] = solver.solve(spec.Omega[s]);
        sweep.step();
    });
    sweep.finish();

    SolidModeLabeller labeller(m.mesh);
    CampbellResult out = empty_campbell(spec);
    for (int s = 0; s < ns; ++s) {
        solve::SolidGyroSolution& g = sol[s];
        ++out.points;
        out.certified_points += g.certified ? 1 : 0;
        out.refined_roots += g.enriched;
        std::vector<CampbellRoot> roots;
        for (auto& gr : g.roots) {
            Eigen::VectorXd xr = gr.x.real(), xi = gr.x.imag();
            CampbellRoot r = label_solid_root(s, gr.omega, xr, xi, labeller);
            r.error_hz = units::rad_to_hz(gr.error_estimate);
            if (spec.keep_vectors) {
                r.x = std::move(xr);
                r.xi = std::move(xi);
            }
            roots.push_back(std::move(r));
        }
        sort_campbell_point(roots);
        for (auto& r : roots) out.roots.push_back(std::move(r));
    }
    return out;
}

}  // namespace ew::analysis

namespace ew::analysis {

void put_solid_campbell(io::MatFile& f, const CampbellResult& r, const models::Fe3dMatrices& m) {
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
