#include "analysis/modes_fe3d.hpp"

#include "analysis/labels_wheelset.hpp"
#include "analysis/modes_axi.hpp"
#include "core/parallel.hpp"
#include "core/progress.hpp"
#include "core/units.hpp"
#include "mesh/solid_mesh.hpp"
#include "solve/sym_modes.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace ew::analysis {

Fe3dModes fe3d_modes(const models::Fe3dMatrices& m, double fmax_hz, int threads, int count) {
    const double wmax = units::hz_to_rad(fmax_hz);
    // The solver is one opaque call (Sturm count, factorisation, Lanczos): a stage whose
    // clock keeps running, so a person sees it is alive.
    Progress solving("modes: Sturm count, factorisation, Lanczos (" + std::to_string(m.K.rows()) + " DOF)");
    // With a second core the Sturm count runs beside the factorisation of the shift, in a
    // child process (this stage is single-threaded, as solve::CountRun::Beside asks).
    const solve::CountRun run = threads >= 2 ? solve::CountRun::Beside : solve::CountRun::Inline;
    solve::SymModes sm = count > 0 ? solve::first_modes(m.K, m.M, count)
                                   : solve::lowest_modes(m.K, m.M, wmax * wmax, solve::Factorization::Auto, run);
    solving.finish();
    const solve::SymModesTimes times = sm.times;
    const auto t0 = std::chrono::steady_clock::now();
    Fe3dModes out = label_fe3d_modes(m, std::move(sm), fmax_hz, count, threads);
    out.times = times;
    out.labelling_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
}

Fe3dModes label_fe3d_modes(const models::Fe3dMatrices& m, solve::SymModes sm, double fmax_hz, int count, int threads) {
    Fe3dModes out;
    out.fmax_hz = count > 0 && sm.lambda.size() ? units::rad_to_hz(std::sqrt(std::max(0.0, sm.lambda.maxCoeff()))) : fmax_hz;
    out.sturm_count = sm.sturm_count;
    out.X = std::move(sm.X);
    const int k = static_cast<int>(sm.lambda.size());
    out.modes.resize(k);
    Fe3dModeLabeller labeller(m.mesh, m.material);
    // A wheelset's coincident modes (its two wheels' h >= 2 modes: the split is below
    // round-off) as mirror-parity vectors, as Model 3's are.
    if (labeller.wheelset()) split_mirror_clusters(labeller.mirror(), m.M, sm.lambda, out.X);
    // The free body's rigid motions (the lowest modes, below kRigidHz) as harmonic-pure
    // motions, as elastic pairs are: two of h = 0 and four of h = 1.
    int rigid = 0;
    while (rigid < k && units::rad_to_hz(std::sqrt(std::max(0.0, sm.lambda[rigid]))) < kRigidHz) ++rigid;
    if (rigid >= 2) {
        Eigen::MatrixXd cluster = out.X.leftCols(rigid);
        split_rigid_cluster(m.mesh, m.M, cluster);
        // On a wheelset each harmonic's rigid motions (h = 1: two translations, two tilts)
        // are any mix of the two parities, chosen by round-off: made parity vectors, so
        // that their 'wheels' label is the physics' whatever solver found them.
        if (labeller.wheelset()) {
            const Eigen::VectorXd none;
            for (int q0 = 0; q0 < rigid;) {
                const int h0 = std::abs(labeller.label(cluster.col(q0), none, 0.0, kRigidHz).h);
                int q1 = q0 + 1;
                while (q1 < rigid && std::abs(labeller.label(cluster.col(q1), none, 0.0, kRigidHz).h) == h0) ++q1;
                if (q1 - q0 >= 2) {
                    Eigen::MatrixXd group = cluster.middleCols(q0, q1 - q0);
                    split_mirror_cluster(labeller.mirror(), m.M, group);
                    cluster.middleCols(q0, q1 - q0) = group;
                }
                q0 = q1;
            }
        }
        out.X.leftCols(rigid) = cluster;
        for (int q = 0; q < rigid; ++q) solve::normalise_sign(out.X.col(q));
    }
    const Eigen::VectorXd none;
    Progress labelling("modes: labelling", k);
    parallel_for(k, threads, [&](int i, int) {
        Fe3dMode& md = out.modes[i];
        md.column = i;
        md.freq_hz = units::rad_to_hz(std::sqrt(std::max(0.0, sm.lambda[i])));
        md.label = labeller.label(out.X.col(i), none, md.freq_hz, kRigidHz);
        labelling.step();
    });
    // Pairs: neighbours in frequency with the same |h| >= 1 (rigid modes excluded: their
    // frequencies are round-off).
    for (int i = 0; i + 1 < k; ++i) {
        Fe3dMode &a = out.modes[i], &b = out.modes[i + 1];
        if (a.pair >= 0 || a.label.label.family == Family::Rigid || a.label.h == 0) continue;
        if (std::abs(a.label.h) != std::abs(b.label.h)) continue;
        if (std::abs(a.freq_hz - b.freq_hz) > kPairRelTol * std::max(a.freq_hz, b.freq_hz)) continue;
        a.pair = i + 1;
        b.pair = i;
    }
    return out;
}

void put_fe3d_modes(io::MatFile& f, const Fe3dModes& modes, const models::Fe3dMatrices& m) {
    const Eigen::Index k = static_cast<Eigen::Index>(modes.modes.size());
    std::vector<ModeTableRow> rows;
    std::vector<std::int64_t> pair;
    Eigen::MatrixXd purity(k, 1);
    for (Eigen::Index i = 0; i < k; ++i) {
        const Fe3dMode& md = modes.modes[i];
        rows.push_back({md.label.h, md.freq_hz, md.label.label, md.pair >= 0 ? 2 : 1});
        pair.push_back(md.pair + 1);
        purity(i, 0) = md.label.h_fraction;
    }
    f.set("model", std::string("fe3d"));
    f.set("fmax_hz", io::scalar_value(modes.fmax_hz));
    f.set("sturm_count", io::IntArray::column({modes.sturm_count}));
    put_mode_table(f, rows);
    f.set("pair", io::IntArray::column(pair));
    f.set("h_fraction", purity);
    f.set("X", modes.X);
    f.set("M", m.M);
    mesh::put_solid_mesh(f, m.mesh, "mesh_");
}

std::string fe3d_modes_tsv(const Fe3dModes& modes) {
    std::ostringstream s;
    // A wheelset's table adds the wheels' parity, as Model 3's does (a single wheel's stays).
    const bool wheelset = std::any_of(modes.modes.begin(), modes.modes.end(),
                                      [](const Fe3dMode& md) { return md.label.label.wheels != Wheels::None; });
    s << "mode\tfreq_hz\th\tnc\tfamily\tmultiplicity\tpair\th_fraction" << (wheelset ? "\twheels\n" : "\n");
    char f[64], p[64];
    int i = 1;
    for (const auto& md : modes.modes) {
        std::snprintf(f, sizeof f, "%.6f", md.freq_hz);
        std::snprintf(p, sizeof p, "%.4f", md.label.h_fraction);
        s << i++ << '\t' << f << '\t' << md.label.h << '\t' << md.label.label.nc << '\t' << to_string(md.label.label.family)
          << '\t' << (md.pair >= 0 ? 2 : 1) << '\t' << md.pair + 1 << '\t' << p;
        if (wheelset) s << '\t' << to_string(md.label.label.wheels);
        s << '\n';
    }
    return s.str();
}

}  // namespace ew::analysis
