// Model 1 receptances: the sparse 3-D system at every frequency (see frf.hpp).
#include "response/frf.hpp"

#include "core/errors.hpp"
#include "core/progress.hpp"
#include "core/units.hpp"
#include "response/frf_common.hpp"
#include "response/point_loads.hpp"

#include "solve/blas_guard.hpp"

#include <Eigen/UmfPackSupport>
#include <cstdio>

namespace ew::response {

namespace {
using Cplx = std::complex<double>;
using SparseC = Eigen::SparseMatrix<Cplx, Eigen::ColMajor, int>;
// The direct solve is a reference for small meshes: one complex LU (UMFPACK) per frequency.
// Above this the reduced Model 2 of the same mesh is the way.
constexpr Eigen::Index kMaxDirectDofs = 60000;
}  // namespace

FrfResult frf_fe3d(const models::Fe3dMatrices& m, const FrfSpec& spec) {
    FrfResult r = begin_result("fe3d", spec);
    models::require_frame(m.asymmetry, "fixed", "frf on fe3d matrices");
    const Eigen::Index n = m.K.rows();
    if (n > kMaxDirectDofs)
        throw UsageError("frf on fe3d matrices solves the " + std::to_string(n) +
                         "-DOF 3-D system at every frequency, above the " + std::to_string(kMaxDirectDofs) +
                         " it is meant for: use Model 2 of this mesh "
                         "(modes -o B.mat; assemble --model modal --basis B.mat; frf -i the modal matrices)");
    if (spec.method != FrfMethod::Direct) throw UsageError("frf on fe3d matrices is a direct solve: give --method direct");
    if (spec.damping.kind == DampingKind::Modal)
        throw UsageError(
            "frf on fe3d matrices: modal loss factors need modes (use Model 2), or --damping hysteretic|viscous|none");
    if (spec.Omega != 0 && spec.damping.kind != DampingKind::None)
        throw UsageError(
            "frf on fe3d matrices at speed: material damping acts at w + h Omega harmonic by harmonic, which the "
            "3-D matrices do not separate; use --damping none here, or Model 2 / Model 3 for damped receptances at speed");
    locate_fe3d_points(r, m.mesh, spec);
    const Eigen::MatrixXd Ef = fe3d_point_vectors(r.force_point, n), Er = fe3d_point_vectors(r.response_point, n);
    const std::vector<double> freqs = spec.frequencies_hz.empty() ? frequency_grid(spec.grid, {}) : spec.frequencies_hz;
    require_frequency_memory(freqs.size(), 0);
    const auto N = static_cast<Eigen::Index>(freqs.size());
    r.freq_hz = Eigen::Map<const Eigen::VectorXd>(freqs.data(), N);
    r.H = Eigen::MatrixXcd::Zero(N, 9);
    const io::SparseReal Kt = m.K + spec.Omega * spec.Omega * m.Ks;
    const Eigen::MatrixXcd EfC = Ef.cast<Cplx>();
    // UMFPACK calls the (serial, not thread-safe) BLAS: one frequency at a time.
    Progress progress("frf: frequencies (3-D direct solves)", static_cast<long>(N));
    for (Eigen::Index k = 0; k < N; ++k) {
        const double w = units::hz_to_rad(freqs[static_cast<size_t>(k)]);
        const double g = spec.damping.factor(w);  // at rest the material frequency is w
        SparseC D = (Kt - w * w * m.M).cast<Cplx>() + Cplx(0, 2.0 * w * spec.Omega) * m.G.cast<Cplx>();
        if (g != 0) D += Cplx(0, g) * m.K.cast<Cplx>();
        std::lock_guard<std::mutex> lock(solve::blas_mutex());
        Eigen::UmfPackLU<SparseC> lu(D);
        if (lu.info() != Eigen::Success)
            throw NumericalError("frf: the 3-D dynamic stiffness is singular at " +
                                 std::to_string(freqs[static_cast<size_t>(k)]) + " Hz (an undamped resonance: add damping)");
        const Eigen::MatrixXcd X = lu.solve(EfC);
        const Eigen::Matrix3cd H = Er.transpose().cast<Cplx>() * X;
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) r.H(k, 3 * a + b) = H(a, b);
        progress.step();
    }
    check_finite(r);
    char line[200];
    std::snprintf(line, sizeof line,
                  "Model 1, direct sparse LU (UMFPACK) of the %ld-DOF 3-D system at every frequency (grid not refined)",
                  static_cast<long>(n));
    r.method = line;
    return r;
}

}  // namespace ew::response
