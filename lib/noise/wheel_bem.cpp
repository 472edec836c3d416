#include "noise/wheel_bem.hpp"

#include "core/errors.hpp"
#include "core/progress.hpp"
#include "radiation/bem_axi.hpp"
#include "radiation/generator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace ew::noise {

namespace {

double element_length(const WheelBemSpec& s, const Air& air, double f) { return std::min(s.element_max, air.c / f / 8); }

// n . psi_j at the element midpoints (elements x m), linear between the edge's mesh nodes as
// radiation::sample_nodal; X holds (r, t, z) per node.
Eigen::MatrixXd ritz_normal(const radiation::Generator& g, const std::vector<radiation::Element>& el,
                            const Eigen::MatrixXd& X) {
    Eigen::MatrixXd out = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(el.size()), X.cols());
    for (std::size_t e = 0; e < el.size(); ++e) {
        if (el[e].rigid) continue;
        const int a = g.node[el[e].edge], b = g.node[el[e].edge + 1];
        const double t = el[e].t_mid;
        for (Eigen::Index j = 0; j < X.cols(); ++j) {
            const double ur = (1 - t) * X(3 * a, j) + t * X(3 * b, j);
            const double uz = (1 - t) * X(3 * a + 2, j) + t * X(3 * b + 2, j);
            out(static_cast<Eigen::Index>(e), j) = el[e].nz * uz + el[e].nr * ur;
        }
    }
    return out;
}

int max_harmonic(const WheelRadiator& w) {
    int n = 0;
    for (int h : w.harmonics()) n = std::max(n, h);
    return n;
}

}  // namespace

Eigen::VectorXd wheel_bem_grid(double f0, double f1, int per_band) {
    if (!(f0 > 0) || !(f1 >= f0)) throw UsageError("wheel BEM: bad frequency range");
    if (per_band < 1) throw UsageError("wheel BEM: at least 1 frequency per band");
    const int steps = std::max(1, static_cast<int>(std::ceil(std::log2(f1 / f0) * 3 * per_band - 1e-9)));
    Eigen::VectorXd g(steps + 1);
    for (int i = 0; i <= steps; ++i) g(i) = f0 * std::pow(f1 / f0, static_cast<double>(i) / steps);
    g(steps) = f1;
    return g;
}

double wheel_bem_memory(const mesh::SectionMesh& m, const WheelRadiator& w, double f0, double f1, const WheelBemSpec& spec) {
    const radiation::Generator gen = radiation::generator_from_section(m);
    const Air air;
    const auto el = radiation::discretise(gen, element_length(spec, air, f1));
    double q = 0;
    for (const auto& s : w.systems()) q += 4.0 * 16.0 * static_cast<double>(s.X.cols() * s.X.cols());
    const double grid = static_cast<double>(wheel_bem_grid(f0, f1, spec.per_band).size());
    return radiation::bem_memory(static_cast<int>(el.size()), spec.chief_count, max_harmonic(w)) + grid * q;
}

WheelBem::WheelBem(const mesh::SectionMesh& m, const WheelRadiator& w, double f0, double f1, const WheelBemSpec& spec,
                   const Air& air)
    : grid_(wheel_bem_grid(f0, f1, spec.per_band)), air_(air) {
    const radiation::Generator gen = radiation::generator_from_section(m);
    radiation::Fluid fluid;
    fluid.density = air.rho, fluid.sound_speed = air.c;
    radiation::BemOptions opt;
    opt.formulation = spec.formulation;
    opt.chief_count = spec.chief_count;
    opt.threads = spec.threads;
    opt.max_memory = spec.max_memory;
    const int n_max = max_harmonic(w);
    const auto& sys = w.systems();
    Q_.resize(static_cast<std::size_t>(grid_.size()));
    V_.resize(static_cast<std::size_t>(grid_.size()));
    Progress bar("rollnoise: the wheel's BEM (" + std::to_string(grid_.size()) + " frequencies, harmonics 0.." +
                     std::to_string(n_max) + ")",
                 grid_.size());
    for (Eigen::Index k = 0; k < grid_.size(); ++k) {
        const double f = grid_(k);
        const std::vector<radiation::Element> el = radiation::discretise(gen, element_length(spec, air, f));
        max_elements_ = std::max(max_elements_, static_cast<int>(el.size()));
        const radiation::AxiBem bem(el, f, n_max, fluid, opt);
        auto& Qk = Q_[static_cast<std::size_t>(k)];
        auto& Vk = V_[static_cast<std::size_t>(k)];
        Qk.resize(sys.size()), Vk.resize(sys.size());
        for (std::size_t u = 0; u < sys.size(); ++u) {
            const Eigen::MatrixXd vn = ritz_normal(gen, el, sys[u].X);
            const Eigen::Index mj = vn.cols(), E = vn.rows();
            Eigen::MatrixXcd P(E, mj);
            Eigen::VectorXd V(mj);
            for (Eigen::Index j = 0; j < mj; ++j) {
                const radiation::HarmonicResult r =
                    bem.solve(sys[u].h, vn.col(j).cast<std::complex<double>>(), radiation::Pattern::travelling);
                P.col(j) = r.pressure;
                V(j) = r.velocity_integral;
            }
            for (auto& q : Qk[u]) q = Eigen::MatrixXcd::Zero(mj, mj);
            for (Eigen::Index e = 0; e < E; ++e) {
                const auto& x = el[static_cast<std::size_t>(e)];
                if (x.rigid) continue;
                const int block = (x.mid.z < 0 ? 2 : 0) + (std::abs(x.nz) >= std::abs(x.nr) ? 0 : 1);
                const double ds = 0.5 * 2 * std::numbers::pi * x.mid.r * x.length;
                Qk[u][static_cast<std::size_t>(block)] += ds * vn.row(e).transpose() * P.row(e);
            }
            for (auto& q : Qk[u]) q = (0.5 * (q + q.adjoint())).eval();
            Vk[u] = V;
        }
        bar.step();
    }
}

std::array<Eigen::MatrixXcd, 4> WheelBem::matrices(std::size_t u, double f) const {
    const Eigen::Index G = grid_.size();
    if (!(f >= grid_(0) * (1 - 1e-12) && f <= grid_(G - 1) * (1 + 1e-12)))
        throw DataError("wheel BEM: " + std::to_string(f) + " Hz outside its grid");
    if (G == 1) return Q_[0][u];
    Eigen::Index i = 0;
    while (i + 2 < G && grid_(i + 1) < f) ++i;
    const double t = std::clamp(std::log(f / grid_(i)) / std::log(grid_(i + 1) / grid_(i)), 0.0, 1.0);
    const auto& A = Q_[static_cast<std::size_t>(i)][u];
    const auto& B = Q_[static_cast<std::size_t>(i + 1)][u];
    auto scale = [](const std::array<Eigen::MatrixXcd, 4>& q) {
        double s = 0;
        for (const auto& b : q) s += b.diagonal().cwiseAbs().sum();
        return s;
    };
    const double ga = scale(A), gb = scale(B);
    std::array<Eigen::MatrixXcd, 4> out;
    if (!(ga > 0) || !(gb > 0)) {  // a harmonic that does not radiate at one end: linear
        for (int b = 0; b < 4; ++b) out[b] = (1 - t) * A[b] + t * B[b];
        return out;
    }
    const double g = std::exp((1 - t) * std::log(ga) + t * std::log(gb));
    for (int b = 0; b < 4; ++b) out[b] = g * ((1 - t) / ga * A[b] + t / gb * B[b]);
    return out;
}

double WheelBem::mode_sigma(std::size_t u, int j, double f) const {
    const auto Q = matrices(u, f);
    double p = 0;
    for (const auto& b : Q) p += b(j, j).real();
    // V interpolated log-log like the diagonal (both ~ the mode's own velocity integral).
    Eigen::Index i = 0;
    const Eigen::Index G = grid_.size();
    while (i + 2 < G && grid_(i + 1) < f) ++i;
    double V = V_[static_cast<std::size_t>(i)][u](j);
    if (G > 1) {
        const double t = std::clamp(std::log(f / grid_(i)) / std::log(grid_(i + 1) / grid_(i)), 0.0, 1.0);
        V = std::exp((1 - t) * std::log(V) + t * std::log(V_[static_cast<std::size_t>(i + 1)][u](j)));
    }
    return V > 0 ? p / (0.5 * air_.rho * air_.c * V) : NAN;
}

}  // namespace ew::noise
