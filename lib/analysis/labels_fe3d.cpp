#include "analysis/labels_fe3d.hpp"

#include "core/errors.hpp"
#include "fe/integrators_axi.hpp"

#include <unsupported/Eigen/FFT>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <utility>
#include <map>
#include <vector>

namespace ew::analysis {

namespace {

using cd = std::complex<double>;

// The angle of a station may differ from 2 pi k / N by round-off only: the mesh is
// exactly cyclic by construction (mesh/extrude.cpp computes every angle the same way).
constexpr double kCyclicTol = 1e-12;

// Below this relative difference of E(+h) and E(-h) the mode is standing. For a real
// field F_{-h} = conj(F_h) exactly, so E(+h) = E(-h) up to the FFT's round-off
// (~1e-15 relative); a travelling component of 1e-3 in amplitude already gives ~4e-3.
// 1e-6 separates the two with orders of magnitude to spare on both sides.
constexpr double kStandingTol = 1e-6;

}  // namespace

struct Fe3dModeLabeller::Impl {
    mesh::SectionMesh section;
    int N = 0;                             // sectors = stations
    int S = 0;                             // section nodes
    std::vector<int> node;                 // node[k * S + s]: 3-D node of section node s at station k
    std::vector<double> cos_t, sin_t;      // of theta_k
    Eigen::VectorXd weight;                // lumped section mass per section node
    io::SparseReal M;                      // axisymmetric consistent mass, real form
    int dofs = 0;                          // 3 * nodes of the solid mesh
    std::unique_ptr<AxiModeLabeller> axi;  // on section and M above (Impl does not move)
    std::vector<int> mirror;               // 3-D node -> its mirror image (wheelsets only)
};

namespace {

// Section scalar mass per element, assembled twice: the consistent M (x) I3 that
// label_axi_mode expects, and HRZ-lumped nodal weights (diagonal scaled to the element's
// mass). HRZ rather than row sums because the Q8 serendipity mass has negative row sums
// at the corners, which would make harmonic energies indefinite.
void section_masses(const mesh::SectionMesh& sec, io::SparseReal& M, Eigen::VectorXd& w) {
    const int n = sec.num_nodes();
    w = Eigen::VectorXd::Zero(n);
    std::vector<Eigen::Triplet<double, int>> trip;
    for (int e = 0; e < sec.num_elements(); ++e) {
        const fe::ElementGeometry g = mesh::element_geometry(sec, e);
        const fe::NodeMatrix m = fe::scalar_mass(g, 1.0, e);  // rho drops out of every ratio
        const double total = m.sum(), diag = m.diagonal().sum();
        for (int a = 0; a < g.n; ++a) {
            const int A = sec.elements(e, a);
            w[A] += m(a, a) * total / diag;
            for (int b = 0; b < g.n; ++b) {
                const int B = sec.elements(e, b);
                for (int c = 0; c < 3; ++c) trip.emplace_back(3 * A + c, 3 * B + c, m(a, b));
            }
        }
    }
    M.resize(3 * n, 3 * n);
    M.setFromTriplets(trip.begin(), trip.end());
}

// The mirror z -> 2 z_mid - z keeps a node's angle and maps its section node to the
// section's mirror node: the 3-D node with that section node at that angle (stations and
// H20 mid-angles both, in half-sector steps; an axis node is the only one of its section
// node).
std::vector<int> fe3d_mirror(const mesh::SolidMesh& mesh, const WheelsetParts& parts) {
    const int n = mesh.num_nodes();
    const double step = std::numbers::pi / mesh.sectors;  // half a sector
    auto key = [&](int a) { return std::pair<int, long>(mesh.node_section[a], std::lround(mesh.node_theta[a] / step)); };
    std::vector<std::pair<std::pair<int, long>, int>> index;
    index.reserve(static_cast<size_t>(n));
    for (int a = 0; a < n; ++a) index.emplace_back(key(a), a);
    std::sort(index.begin(), index.end());
    std::vector<int> mirror(static_cast<size_t>(n), -1);
    for (int a = 0; a < n; ++a) {
        auto k = key(a);
        k.first = parts.mirror[static_cast<size_t>(k.first)];
        const auto it = std::lower_bound(index.begin(), index.end(), std::make_pair(k, -1));
        if (it == index.end() || it->first != k)
            throw DataError("solid mesh: node " + std::to_string(a + 1) +
                            " has no mirror image about the mid-plane (section node " + std::to_string(k.first + 1) +
                            " at its angle)");
        mirror[static_cast<size_t>(a)] = it->second;
    }
    return mirror;
}

}  // namespace

Fe3dModeLabeller::Fe3dModeLabeller(const mesh::SolidMesh& mesh, const models::Material& material)
    : impl_(std::make_unique<Impl>()) {
    Impl& I = *impl_;
    I.section = mesh.section;
    I.N = mesh.sectors;
    I.S = mesh.section.num_nodes();
    I.dofs = 3 * mesh.num_nodes();
    if (I.N < 3) throw DataError("solid mesh: " + std::to_string(I.N) + " sectors (need at least 3)");
    if (I.S == 0 || mesh.section.num_elements() == 0) throw DataError("solid mesh: empty section mesh");
    if (static_cast<int>(mesh.node_section.size()) != mesh.num_nodes() ||
        static_cast<int>(mesh.node_theta.size()) != mesh.num_nodes())
        throw DataError("solid mesh: node_section/node_theta do not have one entry per node");

    // Every node is either at a station theta_k = 2 pi k / N or (H20) at a mid-angle
    // theta_k + pi / N; only the stations are used (they carry every section node). A node
    // on the axis (the last axis_nodes) stands at every station at once: its Cartesian
    // displacement, seen in each station's (r, theta, z) directions, is a constant u_z
    // (h = 0) and a lateral vector turning once around the ring (h = +-1), exactly the
    // content the axis can carry, and the DFT below finds it there.
    const double two_pi = 2 * std::numbers::pi;
    const int first_axis = mesh.num_nodes() - mesh.axis_nodes;
    if (mesh.axis_nodes < 0 || first_axis < 0) throw DataError("solid mesh: axis_nodes out of range");
    I.node.assign(static_cast<size_t>(I.N) * I.S, -1);
    for (int a = 0; a < mesh.num_nodes(); ++a) {
        const int s = mesh.node_section[a];
        const double t = mesh.node_theta[a];
        if (s < 0 || s >= I.S)
            throw DataError("solid mesh: node " + std::to_string(a + 1) + " comes from section node " +
                            std::to_string(s + 1) + " of " + std::to_string(I.S));
        if (a >= first_axis) {
            for (int k = 0; k < I.N; ++k) {
                int& slot = I.node[static_cast<size_t>(k) * I.S + s];
                if (slot >= 0)
                    throw DataError("solid mesh not exactly cyclic: nodes " + std::to_string(slot + 1) + " and " +
                                    std::to_string(a + 1) + " (on the axis) are both section node " + std::to_string(s + 1));
                slot = a;
            }
            continue;
        }
        const double x = t * I.N / two_pi;
        const double k = std::round(x);
        const bool station = std::abs(t - two_pi * k / I.N) <= kCyclicTol * two_pi;
        const double km = std::round(x - 0.5);
        const bool mid = mesh.type == mesh::SolidType::H20 && std::abs(t - two_pi * (km + 0.5) / I.N) <= kCyclicTol * two_pi;
        if (!station && !mid)
            throw DataError("solid mesh not exactly cyclic: node " + std::to_string(a + 1) + " at theta " +
                            std::to_string(t) + " rad is not at a station 2 pi k / " + std::to_string(I.N));
        if (mid) continue;
        if (k < 0 || k >= I.N)
            throw DataError("solid mesh: node " + std::to_string(a + 1) + " at theta " + std::to_string(t) +
                            " rad outside [0, 2 pi)");
        int& slot = I.node[static_cast<size_t>(k) * I.S + s];
        if (slot >= 0)
            throw DataError("solid mesh not exactly cyclic: nodes " + std::to_string(slot + 1) + " and " +
                            std::to_string(a + 1) + " are both section node " + std::to_string(s + 1) + " at station " +
                            std::to_string(static_cast<int>(k)));
        slot = a;
    }
    for (int k = 0; k < I.N; ++k)
        for (int s = 0; s < I.S; ++s)
            if (I.node[static_cast<size_t>(k) * I.S + s] < 0)
                throw DataError("solid mesh not exactly cyclic: no node of section node " + std::to_string(s + 1) +
                                " at station " + std::to_string(k));
    I.cos_t.resize(I.N);
    I.sin_t.resize(I.N);
    for (int k = 0; k < I.N; ++k) {
        const double t = two_pi * k / I.N;
        I.cos_t[k] = std::cos(t);
        I.sin_t[k] = std::sin(t);
    }
    section_masses(I.section, I.M, I.weight);
    // The section mass above is for rho = 1 (the ratios of the labels do not need it);
    // the elastic frequency x^T K x / x^T M x does, so the stiffness is scaled to match.
    models::Material per_density = material;
    per_density.E = material.E / material.rho;
    per_density.rho = 1.0;
    I.axi = std::make_unique<AxiModeLabeller>(I.section, I.M, per_density);
    if (const WheelsetParts* parts = I.axi->wheelset()) I.mirror = fe3d_mirror(mesh, *parts);
}

const WheelsetParts* Fe3dModeLabeller::wheelset() const { return impl_->axi->wheelset(); }
const std::vector<int>& Fe3dModeLabeller::mirror() const { return impl_->mirror; }

Fe3dModeLabeller::~Fe3dModeLabeller() = default;
Fe3dModeLabeller::Fe3dModeLabeller(Fe3dModeLabeller&&) noexcept = default;

// Kinetic energy per harmonic row (up to the common factor 1 / N^2 of Parseval).
Eigen::VectorXd Fe3dModeLabeller::row_energy(const Eigen::MatrixXcd& F) const {
    const Impl& I = *impl_;
    Eigen::VectorXd E = Eigen::VectorXd::Zero(I.N);
    for (int s = 0; s < I.S; ++s)
        for (int c = 0; c < 3; ++c) E += I.weight[s] * F.col(3 * s + c).cwiseAbs2();
    return E;
}

int Fe3dModeLabeller::sectors() const { return impl_->N; }

Eigen::VectorXd Fe3dModeLabeller::energy_by_harmonic(const Eigen::VectorXd& xr, const Eigen::VectorXd& xi) const {
    Eigen::VectorXd E = row_energy(ring_transform(xr, xi));
    const double total = E.sum();
    if (total > 0) E /= total;
    return E;
}

// Cylindrical components around every ring, then one FFT per ring: column 3 s + c of the
// result holds F_h(s, c) = sum_k u_c(s, theta_k) e^{-i h theta_k} at row h mod N.
Eigen::MatrixXcd Fe3dModeLabeller::ring_transform(const Eigen::VectorXd& xr, const Eigen::VectorXd& xi) const {
    const Impl& I = *impl_;
    if (xr.size() != I.dofs)
        throw DataError("mode: " + std::to_string(xr.size()) + " entries for " + std::to_string(I.dofs) +
                        " DOFs of the solid mesh");
    const bool cplx = xi.size() != 0;
    if (cplx && xi.size() != I.dofs)
        throw DataError("mode (imaginary part): " + std::to_string(xi.size()) + " entries for " + std::to_string(I.dofs) +
                        " DOFs of the solid mesh");
    const int N = I.N, S = I.S;
    Eigen::MatrixXcd F(N, 3 * S);
    {
        Eigen::FFT<double> fft;
        std::vector<cd> ring[3], spec(N);
        for (auto& r : ring) r.resize(N);
        for (int s = 0; s < S; ++s) {
            for (int k = 0; k < N; ++k) {
                const int a = I.node[static_cast<size_t>(k) * S + s];
                const cd ux(xr[3 * a], cplx ? xi[3 * a] : 0.0);
                const cd uy(xr[3 * a + 1], cplx ? xi[3 * a + 1] : 0.0);
                ring[0][k] = I.cos_t[k] * ux + I.sin_t[k] * uy;
                ring[1][k] = -I.sin_t[k] * ux + I.cos_t[k] * uy;
                ring[2][k] = cd(xr[3 * a + 2], cplx ? xi[3 * a + 2] : 0.0);
            }
            for (int c = 0; c < 3; ++c) {
                fft.fwd(spec, ring[c]);
                for (int k = 0; k < N; ++k) F(k, 3 * s + c) = spec[k];
            }
        }
    }

    return F;
}

Fe3dModeLabel Fe3dModeLabeller::label(const Eigen::VectorXd& xr, const Eigen::VectorXd& xi, double freq_hz,
                                      double rigid_hz) const {
    const Impl& I = *impl_;
    const int N = I.N, S = I.S;
    const Eigen::MatrixXcd F = ring_transform(xr, xi);
    const Eigen::VectorXd E = row_energy(F);
    const double total = E.sum();
    auto row = [N](int h) { return ((h % N) + N) % N; };

    // Dominant |h| over 0..floor(N/2); +-h counted once when they coincide (h = 0, N/2).
    int best = 0;
    double best_e = -1;
    for (int h = 0; 2 * h <= N; ++h) {
        const double e = (row(h) == row(-h)) ? E[row(h)] : E[row(h)] + E[row(-h)];
        if (e > best_e) best = h, best_e = e;
    }
    Fe3dModeLabel out;
    out.h_fraction = total > 0 ? best_e / total : 0.0;

    // Sign, and the section field W of harmonic +|h| in the axi convention
    // w_cyl = W exp(i |h| theta). For the -|h| wave that is the conjugate field's content,
    // conj(F_{-h}) / N: the same motion with omega -> -omega, which is how Model 3 (h >= 0,
    // signed frequencies) represents it.
    const bool single = row(best) == row(-best);
    const double ep = E[row(best)], em = single ? ep : E[row(-best)];
    const bool standing = single || std::abs(ep - em) < kStandingTol * (ep + em);
    Eigen::VectorXcd W(3 * S);
    if (single) {
        out.h = best;
        out.sign_fraction = 1.0;
        for (int j = 0; j < 3 * S; ++j) W[j] = F(row(best), j);
    } else if (standing) {
        // Both waves carry the same shape: add them, phase-aligned, so that a complex
        // standing mode (any phase of the pair) uses all of its content.
        out.h = best;
        out.sign_fraction = 0.5;
        Eigen::VectorXcd a(3 * S), b(3 * S);
        for (int j = 0; j < 3 * S; ++j) a[j] = F(row(best), j), b[j] = std::conj(F(row(-best), j));
        const cd ab = a.dot(b);  // a^H b
        W = a + (std::abs(ab) > 0 ? std::conj(ab) / std::abs(ab) : cd(1.0)) * b;
    } else {
        const bool plus = ep > em;
        out.h = plus ? best : -best;
        out.sign_fraction = (plus ? ep : em) / (ep + em);
        for (int j = 0; j < 3 * S; ++j) W[j] = plus ? F(row(best), j) : std::conj(F(row(-best), j));
    }

    // Real form V = T^-1 W (V_t = -i W_t), turned by the phase that makes it as real as
    // possible: |Re(e^{i p} V)|^2 = (|V|^2 + Re(e^{2 i p} sum w V^2)) / 2, largest when
    // e^{2 i p} sum w V^2 is real positive.
    Eigen::VectorXcd V = W;
    for (int s = 0; s < S; ++s) V[3 * s + 1] *= cd(0.0, -1.0);
    cd b2 = 0;
    for (int s = 0; s < S; ++s)
        for (int c = 0; c < 3; ++c) b2 += I.weight[s] * V[3 * s + c] * V[3 * s + c];
    const cd turn = std::abs(b2) > 0 ? std::polar(1.0, -0.5 * std::arg(b2)) : cd(1.0);
    const Eigen::VectorXd v = (turn * V).real() / N;
    out.label = (*I.axi)(v, freq_hz, rigid_hz, std::abs(out.h));
    return out;
}

void split_rigid_cluster(const mesh::SolidMesh& mesh, const io::SparseReal& M, Eigen::MatrixXd& X) {
    const Eigen::Index c = X.cols();
    const int N = mesh.sectors, n = mesh.num_nodes();
    if (c < 2 || N < 3 || static_cast<int>(mesh.node_theta.size()) != n) return;
    // Stations at half sectors (H20 mid-angle nodes) included: a node's key is its section
    // node and its angle in half sectors; the axis nodes turn onto themselves.
    const double half = M_PI / N;
    std::map<std::pair<int, long>, int> at;
    auto step_of = [&](int a) { return ((std::lround(mesh.node_theta[a] / half) % (2L * N)) + 2L * N) % (2L * N); };
    const int ring_nodes = n - mesh.axis_nodes;
    for (int a = 0; a < ring_nodes; ++a) at[{mesh.node_section[a], step_of(a)}] = a;
    const double ca = std::cos(2 * half), sa = std::sin(2 * half);
    Eigen::MatrixXd SX(X.rows(), c);
    for (int a = 0; a < n; ++a) {
        int b = a;
        if (a < ring_nodes) {
            const auto it = at.find({mesh.node_section[a], (step_of(a) + 2) % (2L * N)});
            if (it == at.end()) return;  // not a cyclic mesh: nothing to split by
            b = it->second;
        }
        // (S x)_a = Rot(-alpha) x_b: a field of harmonic h comes back times e^{i h alpha}.
        SX.row(3 * a) = ca * X.row(3 * b) + sa * X.row(3 * b + 1);
        SX.row(3 * a + 1) = -sa * X.row(3 * b) + ca * X.row(3 * b + 1);
        SX.row(3 * a + 2) = X.row(3 * b + 2);
    }
    Eigen::MatrixXd P = X.transpose() * (M * SX);
    P = (0.5 * (P + P.transpose())).eval();
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(P);
    X = (X * es.eigenvectors().rowwise().reverse()).eval();  // descending cos(h alpha): h = 0 first
}

}  // namespace ew::analysis
