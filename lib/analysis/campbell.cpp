#include "analysis/campbell.hpp"

#include "analysis/axi_modes.hpp"
#include "core/errors.hpp"
#include "core/parallel.hpp"
#include "core/progress.hpp"
#include "core/units.hpp"
#include "models/axis_regularity.hpp"
#include "solve/sym_modes.hpp"
#include "solve/gyro_qep.hpp"

#include <algorithm>
#include <memory>

namespace ew::analysis {

const char* direction_name(int d) { return d > 0 ? "forward" : d < 0 ? "backward" : "standing"; }

double CampbellRoot::freq_hz() const { return units::rad_to_hz(std::abs(omega.real())); }

namespace {

// The matrices of one harmonic in the requested frame. The rotating frame is built from
// its own pieces (Coriolis -SC, prestress Kg - Mj), not by shifting the fixed-frame
// result, so that comparing the two frames tests the Eulerian matrices.
struct FrameMatrices {
    io::SparseReal Ks, Gs;
};

FrameMatrices frame_matrices(const models::AxiMatrices& m, int h, Frame frame) {
    const models::HarmonicBlocks& b = m.harmonic.at(h);
    if (frame == Frame::Fixed) return {b.Ks, b.Gs};
    if (m.kinematics != models::Kinematics::Exact || m.stiffening == models::Stiffening::Paper)
        throw UsageError("--frame rotating needs matrices assembled with --kinematics exact and --stiffening prestress|none "
                         "(the paper's literal forms have no rotating-frame counterpart)");
    FrameMatrices f;
    f.Gs = -m.SC;
    f.Ks = (m.stiffening == models::Stiffening::Prestress) ? io::SparseReal(b.Kg - m.Mj) : io::SparseReal(-m.Mj);
    return f;
}

}  // namespace

CampbellResult empty_campbell(const CampbellSpec& spec) {
    CampbellResult out;
    out.frame = spec.frame;
    out.fmax_hz = spec.fmax_hz;
    out.Omega = spec.Omega;
    out.speed_kmh = spec.speed_kmh;
    return out;
}

CampbellResult campbell_axi(const models::AxiMatrices& m, const CampbellSpec& spec) {
    std::vector<int> hs;
    for (const auto& [h, blocks] : m.harmonic) hs.push_back(h);
    const int nh = static_cast<int>(hs.size()), ns = static_cast<int>(spec.Omega.size());
    solve::GyroOptions opt;
    opt.omega_max = units::hz_to_rad(spec.fmax_hz);
    opt.basis_factor = spec.basis_factor;
    opt.rel_tol = spec.rel_tol;

    std::vector<FrameMatrices> fm(nh);
    std::vector<solve::GyroMatrices> gm(nh);
    std::vector<std::unique_ptr<solve::GyroscopicSolver>> solvers(nh);
    // Nodes on the axis: every harmonic is solved in its admissible subspace (T^T A T).
    std::vector<models::AxisReduction> ax(nh);
    std::vector<io::SparseReal> Kr(nh), Mr(nh);
    for (int i = 0; i < nh; ++i) {
        fm[i] = frame_matrices(m, hs[i], spec.frame);
        ax[i] = models::axis_reduction(m.mesh, hs[i]);
        if (ax[i].trivial) {
            gm[i] = {&m.harmonic.at(hs[i]).K, &fm[i].Ks, &fm[i].Gs, &m.M};
            continue;
        }
        Kr[i] = models::reduce(ax[i], m.harmonic.at(hs[i]).K);
        Mr[i] = models::reduce(ax[i], m.M);
        fm[i].Ks = models::reduce(ax[i], fm[i].Ks);
        fm[i].Gs = models::reduce(ax[i], fm[i].Gs);
        gm[i] = {&Kr[i], &fm[i].Ks, &fm[i].Gs, &Mr[i]};
    }
    if (!spec.full_solver) {
        Progress bases("campbell: harmonic bases", nh);
        parallel_for(nh, spec.threads, [&](int i, int) {
            solvers[i] = std::make_unique<solve::GyroscopicSolver>(gm[i], opt);
            bases.step();
        });
    }

    const int workers = std::max(1, std::min(spec.threads, ns * nh));
    // Workspaces are not copyable (they hold factorisations): one per worker and harmonic.
    std::vector<std::unique_ptr<solve::GyroWorkspace[]>> ws(workers);
    for (auto& w : ws) w = std::make_unique<solve::GyroWorkspace[]>(nh);
    std::vector<solve::GyroSolution> sol(static_cast<size_t>(ns) * nh);
    Progress sweep("campbell: speeds x harmonics", static_cast<long>(ns) * nh);
    parallel_for(ns * nh, workers, [&](int task, int worker) {
        int s = task / nh, i = task % nh;
        sol[task] = spec.full_solver ? solve::solve_full(gm[i], spec.Omega[s], opt)
                                     : solvers[i]->solve(spec.Omega[s], ws[worker][i]);
        sweep.step();
    });
    sweep.finish();

    CampbellResult out = empty_campbell(spec);
    for (int s = 0; s < ns; ++s)
        for (int i = 0; i < nh; ++i) {
            const int h = hs[i];
            solve::GyroSolution& g = sol[static_cast<size_t>(s) * nh + i];
            ++out.points;
            out.certified_points += g.certified ? 1 : 0;
            out.full_solver_points += g.used_full_solver ? 1 : 0;
            out.refined_roots += g.refined;
            std::vector<solve::GyroRoot>& roots = g.roots;
            // Harmonic 0 is its own conjugate: its roots come in +-omega pairs that are the
            // same standing mode; keep the upper half.
            size_t first = (h == 0) ? roots.size() / 2 : 0;
            for (size_t k = first; k < roots.size(); ++k) {
                CampbellRoot r;
                r.speed = s;
                r.h = h;
                r.omega = roots[k].omega;
                r.error_hz = units::rad_to_hz(roots[k].error_estimate);
                double f = r.freq_hz();
                if (!ax[i].trivial) {
                    roots[k].x = ax[i].T * roots[k].x;
                    solve::normalise_sign(roots[k].x);
                }
                r.direction = (h == 0 || f < kRigidHz) ? kStanding : (r.omega.real() > 0 ? kForward : kBackward);
                r.label = label_axi_mode(m.mesh, m.M, roots[k].x, f, kRigidHz, h);
                if (spec.keep_vectors) r.x = std::move(roots[k].x);
                out.roots.push_back(std::move(r));
            }
        }
    return out;
}

}  // namespace ew::analysis
