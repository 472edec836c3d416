// Rolling noise (lib/noise) against independent answers:
//  - the A weighting against IEC 61672-1's table (Table 3, to its 0.1 dB rounding);
//  - the 2-D rigid cylinder's efficiency against the surface pressure's Hankel-function form,
//    and its limits (pi (ka)^3 / 2 below, 1 above);
//  - the baffled rectangular piston's limits (k^2 S / (2 pi) below, 1 above);
//  - the wheel's efficiency laws: sigma -> 1 above f_c, the low-frequency slope mu of each
//    mode type, the rigid disc's (8 / 27 pi^2) (ka)^4 and the pulsating ring's k^2 a b / 2;
//  - the rail's and sleepers' power: twice the decay rate, exactly half the power (-3.01 dB),
//    the wheel's unchanged; the decay integral against a quadrature along the rail;
//  - the line source's limits: a point source for a fast decay, a line for a slow one;
//  - the wheel's fixed-frame field at the contact equals frf's receptance, at rest and at speed.
#include "mesh/structured.hpp"
#include "models/assembly_axi.hpp"
#include "noise/a_weighting.hpp"
#include "noise/radiation_efficiency.hpp"
#include "noise/rolling_noise.hpp"
#include "noise/sound_pressure.hpp"
#include "noise/track_radiation.hpp"
#include "noise/wheel_radiation.hpp"
#include "response/frf.hpp"
#include "response/frf_axi_harmonic.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

using namespace ew;

namespace {
constexpr double kPi = 3.14159265358979323846;
}

TEST(AWeighting, MatchesTheTableOfIec61672) {
    // IEC 61672-1:2013 Table 3, A weighting at the base-10 frequencies 1000 * 10^(n/10).
    const std::vector<std::pair<int, double>> table = {
        {-10, -19.1}, {-9, -16.1}, {-8, -13.4}, {-7, -10.9}, {-6, -8.6}, {-5, -6.6}, {-4, -4.8},
        {-3, -3.2},   {-2, -1.9},  {-1, -0.8},  {0, 0.0},    {1, 0.6},   {2, 1.0},   {3, 1.2},
        {4, 1.3},     {5, 1.2},    {6, 1.0},    {7, 0.5},    {8, -0.1},  {9, -1.1},  {10, -2.5}};
    for (const auto& [n, a] : table)
        EXPECT_NEAR(noise::a_weighting_db(1000 * std::pow(10.0, n / 10.0)), a, 0.051)
            << n;  // -13.35 at 158.5 Hz is listed -13.4
    EXPECT_NEAR(noise::a_weighting_db(1000), 0.0, 1e-3);
}

TEST(RadiationEfficiency, CylinderIsTheSurfacePressureOfTheOutgoingWave) {
    // p = i rho c v H1(kr) / H1'(ka) cos(phi) (e^{-i w t}); sigma = Re(i H1(ka) / H1'(ka)).
    for (double x : {0.05, 0.3, 1.0, 2.5, 7.0, 30.0}) {
        const std::complex<double> H(std::cyl_bessel_j(1.0, x), std::cyl_neumann(1.0, x));
        const std::complex<double> H0(std::cyl_bessel_j(0.0, x), std::cyl_neumann(0.0, x));
        const std::complex<double> dH = H0 - H / x;
        const double sigma = std::real(std::complex<double>(0, 1) * H / dH);
        EXPECT_NEAR(noise::cylinder_dipole(x), sigma, 1e-10 * std::max(1.0, sigma)) << x;
    }
    EXPECT_NEAR(noise::cylinder_dipole(0.01) / (kPi * 1e-6 / 2), 1.0, 1e-3);
    EXPECT_NEAR(noise::cylinder_dipole(300.0), 1.0, 1e-2);
}

TEST(RadiationEfficiency, BaffledRectangleLimits) {
    const double lx = 1.25, ly = 0.25, S = lx * ly;
    const double k = 1e-3;
    EXPECT_NEAR(noise::baffled_rectangle(k, lx, ly) / (k * k * S / (2 * kPi)), 1.0, 1e-4);
    // Above, 1 less an edge correction that falls as 1 / (k l).
    const double s1 = noise::baffled_rectangle(200.0, lx, ly), s2 = noise::baffled_rectangle(400.0, lx, ly);
    EXPECT_NEAR(s1, 1.0, 0.02);
    EXPECT_LT(std::abs(s2 - 1.0), std::abs(s1 - 1.0) + 1e-3);
    // A square and the same area as a strip: at low frequency only the area counts.
    EXPECT_NEAR(noise::baffled_rectangle(k, 0.5, 0.5) / noise::baffled_rectangle(k, 1.0, 0.25), 1.0, 1e-4);
}

TEST(RadiationEfficiency, WheelLawsLimitsAndSlopes) {
    const noise::WheelShape w{0.43, 0.135};
    const noise::Air air;
    auto slope = [](const noise::EfficiencyLaw& s, double f) { return std::log(s(1.01 * f) / s(f)) / std::log(1.01); };
    for (int h = 0; h <= 8; ++h) {
        for (int nc = 0; nc <= 2; ++nc) {
            const noise::EfficiencyLaw a = noise::wheel_axial_law(h, nc, w, air);
            EXPECT_EQ(a.mu, 2 * h + 4);
            EXPECT_NEAR(slope(a, a.f_c / 100), a.mu, 1e-3 * a.mu);
            EXPECT_NEAR(a(a.f_c), 0.5, 1e-12);
            EXPECT_GT(a(100 * a.f_c), 0.999);
            if (nc > 0) EXPECT_GT(a.f_c, noise::wheel_axial_law(h, nc - 1, w, air).f_c);  // a nodal circle radiates less
        }
        const noise::EfficiencyLaw r = noise::wheel_radial_law(h, w, air);
        EXPECT_EQ(r.mu, 2 * h + 2);
        EXPECT_NEAR(slope(r, r.f_c / 100), r.mu, 1e-3 * r.mu);
        EXPECT_GT(r(100 * r.f_c), 0.999);
    }
    // The closed forms the h = 0 laws are matched to at low frequency.
    const double f = 0.1, k = 2 * kPi * f / air.c;
    EXPECT_NEAR(noise::wheel_axial_law(0, 0, w, air)(f) / (8 * std::pow(k * w.radius, 4) / (27 * kPi * kPi)), 1.0, 1e-6);
    EXPECT_NEAR(noise::wheel_radial_law(0, w, air)(f) / (k * k * w.radius * w.tread_width / 2), 1.0, 1e-6);
}

TEST(SoundPressure, LineSourceLimits) {
    const noise::Air air;
    const double W = 1e-3, dy = 6.75, dz = 1.2, d = std::hypot(dy, dz);
    // Fast decay: all the power near x = 0, a point source.
    EXPECT_NEAR(noise::line_source_p2(W, 200.0, dy, dz, noise::Directivity::Uniform, air) /
                    noise::point_source_p2(W, dy, dz, noise::Directivity::Uniform, air),
                1.0, 2e-3);
    EXPECT_NEAR(noise::line_source_p2(W, 200.0, dy, dz, noise::Directivity::DipoleVertical, air) /
                    noise::point_source_p2(W, dy, dz, noise::Directivity::DipoleVertical, air),
                1.0, 2e-3);
    // Any decay: against the integral along the rail, int rho c W beta e^{-2 beta |x|} D / (4 pi R^2) dx,
    // by the trapezoidal rule in x (the implementation integrates in t = atan(x / d)).
    for (double beta : {0.02, 0.3, 2.0})
        for (noise::Directivity dir :
             {noise::Directivity::Uniform, noise::Directivity::DipoleVertical, noise::Directivity::DipoleLateral}) {
            const double L = 60 / beta, hx = std::min(1e-2, 2e-3 / beta);
            const long n = static_cast<long>(2 * L / hx);
            double s = 0;
            for (long i = 0; i <= n; ++i) {
                const double x = -L + i * hx, R2 = x * x + d * d;
                const double D = dir == noise::Directivity::Uniform          ? 1.0
                                 : dir == noise::Directivity::DipoleVertical ? 3 * dz * dz / R2
                                                                             : 3 * dy * dy / R2;
                s += (i == 0 || i == n ? 0.5 : 1.0) * std::exp(-2 * beta * std::abs(x)) * D / (4 * kPi * R2);
            }
            const double p2 = air.rho * air.c * W * beta * s * hx;
            EXPECT_NEAR(noise::line_source_p2(W, beta, dy, dz, dir, air) / p2, 1.0, 1e-4) << beta;
        }
}

namespace {

// A flat roughness (0 dB re 1 um per band) over wavelengths 7.9 mm .. 1.26 m at 50 m/s.
response::RoughnessExcitation flat_roughness() {
    response::RoughnessExcitation x;
    x.speed = 50.0;
    for (int n = -21; n <= 1; ++n) {
        contact::RoughnessBand b;
        b.wavelength = std::pow(10.0, n / 10.0);
        b.level_db = 0;
        b.lo = b.wavelength * std::pow(10.0, -0.05), b.hi = b.wavelength * std::pow(10.0, 0.05);
        x.spectrum.bands.push_back(b);
    }
    return x;
}

}  // namespace

TEST(TrackRadiation, TwiceTheDecayRateHalvesTheRailAndSleeperPower) {
    noise::ContactSpectra c;
    const int N = 600;
    c.freq_hz.resize(N);
    c.F.resize(N, 2), c.vR.resize(N, 2);
    c.wheel_axial = Eigen::MatrixXd::Constant(N, 1, 1e-3), c.wheel_radial = Eigen::MatrixXd::Constant(N, 1, 2e-3);
    for (int k = 0; k < N; ++k) {
        const double f = 60 * std::pow(100.0, k / (N - 1.0)), w = 2 * kPi * f;
        c.freq_hz(k) = f;
        c.F.row(k) << std::complex<double>(1e8, -2e7), 0.0;
        c.vR.row(k) << std::complex<double>(0, w) * 1e-1 / (1.0 + f / 1000), std::complex<double>(0, w) * 3e-2;
    }
    noise::TrackDecay d;
    d.band_hz.resize(18), d.v_db_per_m.resize(18), d.l_db_per_m.resize(18);
    for (int i = 0; i < 18; ++i)
        d.band_hz(i) = 100 * std::pow(10.0, i / 10.0), d.v_db_per_m(i) = 1 + 0.1 * i, d.l_db_per_m(i) = 3.0;
    noise::SleeperSupport s{350e6, 0.25, 100e6, 1.0, 140, 0.6};
    const response::RoughnessExcitation x = flat_roughness();
    const Eigen::VectorXd bands = noise::noise_bands(response::third_octave_centres(70, 5800), d);
    ASSERT_EQ(bands.size(), 18);
    noise::NoiseGeometry g;
    const noise::BandNoise b1 = noise::band_noise(c, x, bands, d, s, g);
    g.decay_scale = 2;
    const noise::BandNoise b2 = noise::band_noise(c, x, bands, d, s, g);
    for (Eigen::Index m = 0; m < bands.size(); ++m) {
        for (int comp : {2, 3, 4}) {
            ASSERT_GT(b1.W(m, comp), 0);
            EXPECT_NEAR(10 * std::log10(b2.W(m, comp) / b1.W(m, comp)), -10 * std::log10(2.0), 1e-10) << m << " " << comp;
        }
        EXPECT_EQ(b1.W(m, 0), b2.W(m, 0));
        EXPECT_EQ(b1.W(m, 1), b2.W(m, 1));
        EXPECT_GT(b1.W(m, 0), 0);
    }
}

TEST(TrackRadiation, DecayLengthIsTheIntegralAlongTheRail) {
    // int_{-inf}^{inf} |e^{-beta |x|}|^2 dx by the trapezoidal rule on a fine grid.
    for (double db : {0.5, 2.0, 10.0}) {
        const double beta = noise::decay_np(db);
        const int n = 400000;
        const double L = 40 / beta, h = 2 * L / n;
        double s = 0;
        for (int i = 0; i <= n; ++i) s += (i == 0 || i == n ? 0.5 : 1.0) * std::exp(-2 * beta * std::abs(-L + i * h));
        EXPECT_NEAR(noise::decay_length(beta) / (s * h), 1.0, 1e-6) << db;
    }
    EXPECT_NEAR(noise::decay_np(noise::kDbPerNeper), 1.0, 1e-15);
    // The sleeper follows the rail at low frequency through the pad-ballast divider.
    const noise::SleeperSupport s{350e6, 0.0, 100e6, 0.0, 140, 0.6};
    EXPECT_NEAR(std::abs(noise::sleeper_transmissibility(s, 1e-3)), 350.0 / 450.0, 1e-9);
}

namespace {
const models::AxiMatrices& wheel() {
    static const models::AxiMatrices m =
        models::assemble_axi(mesh::structured_rectangle({0.0, 0.03, 0.15, 0.4}, 2, 5, mesh::ElementType::Q8),
                             models::Material{2.1e11, 0.3, 7850.0}, {0, 1, 2, 3, 4, 5}, models::Stiffening::Prestress,
                             models::Kinematics::Exact, 2);
    return m;
}
}  // namespace

TEST(WheelRadiation, FixedFrameFieldAtTheContactIsFrfsReceptance) {
    std::vector<double> f;
    for (int k = 0; k < 60; ++k) f.push_back(80 * std::pow(60.0, k / 59.0));
    for (double Omega : {0.0, 300 / 3.6 / 0.4}) {
        response::FrfSpec fs;
        fs.Omega = Omega;
        fs.frequencies_hz = f;
        fs.damping = response::make_damping("hysteretic", "0.002", "", "");
        const response::FrfResult H = response::frf_axi(wheel(), fs);
        noise::WheelRadiationSpec ws;
        ws.Omega = Omega;
        ws.damping = fs.damping;
        ws.basis_fmax_hz = response::default_basis_fmax_hz(f.back());  // frf's basis (fs.basis_fmax_hz 0)
        ws.harmonics = {0, 1, 2, 3, 4, 5};
        const noise::WheelRadiator w(wheel(), ws);
        const Eigen::VectorXd fv = Eigen::Map<const Eigen::VectorXd>(f.data(), static_cast<Eigen::Index>(f.size()));
        Eigen::MatrixX2cd F = Eigen::MatrixX2cd::Zero(fv.size(), 2);
        F.col(0).setOnes();  // a unit vertical force on the rail: the wheel gets -1 along r
        const noise::WheelRadiator::Result r = w.radiate(fv, F);
        for (Eigen::Index k = 0; k < fv.size(); ++k) {
            EXPECT_NEAR(std::abs(r.u_contact(k, 0) + H.H(k, 0)), 0.0, 1e-9 * std::abs(H.H(k, 0)))
                << f[static_cast<size_t>(k)];
            EXPECT_NEAR(std::abs(r.u_contact(k, 1) + H.H(k, 6)), 0.0, 1e-9 * std::abs(H.H(k, 0)));  // l = z: -H_zr
            EXPECT_GE(r.axial.row(k).minCoeff(), 0.0);
            EXPECT_GE(r.radial.row(k).minCoeff(), 0.0);
        }
        // The radiating surface of the annulus: two faces and the rim (the bore is the axle's).
        const double area = 2 * kPi * (0.4 * 0.4 - 0.15 * 0.15) + 2 * kPi * 0.4 * 0.03;
        EXPECT_NEAR(w.surface().area / area, 1.0, 1e-10);
        EXPECT_NEAR(w.surface().radial_area / (2 * kPi * 0.4 * 0.03), 1.0, 1e-10);
    }
}

TEST(WheelRadiation, RigidAxialTranslationMovesBothFacesAlike) {
    // h = 0 under an axial force far below the first elastic mode: the free wheel translates as a
    // rigid body, so the normal velocity is the contact's over both faces (n_z = +-1) and 0 on
    // the rim: int |v_n|^2 dS = w^2 |u_z|^2 2 pi (R^2 - r^2) (spectral, per unit force).
    noise::WheelRadiationSpec ws;
    ws.damping = response::make_damping("hysteretic", "0.002", "", "");
    ws.basis_fmax_hz = 4000;
    ws.harmonics = {0};
    const noise::WheelRadiator w(wheel(), ws);
    // (The web's static bending under the rim's load adds (f / f_1)^2: 3e-3 at 10 Hz here.)
    const Eigen::VectorXd f = (Eigen::VectorXd(2) << 2.0, 4.0).finished();
    Eigen::MatrixX2cd F = Eigen::MatrixX2cd::Zero(2, 2);
    F.col(1).setOnes();
    const noise::WheelRadiator::Result r = w.radiate(f, F);
    for (Eigen::Index k = 0; k < f.size(); ++k) {
        const double om = 2 * kPi * f(k);
        const double expected = om * om * std::norm(r.u_contact(k, 1)) * 2 * kPi * (0.4 * 0.4 - 0.15 * 0.15);
        EXPECT_NEAR(r.surface_ms(k) / expected, 1.0, 1e-3) << f(k);
        // The power: the faces' axial efficiency for h = 0, nc of the rigid mode.
        EXPECT_GT(r.axial(k, 0), 0.0);
    }
}

TEST(BandLevels, TotalsAreTheComponentsPowersAddedAndAWeightingIsEnergetic) {
    // Levels of powers, their sum per band, and A-weighted totals: the total's A-weighted level
    // is the energetic sum of the components' (the powers add, band by band and over bands).
    const Eigen::VectorXd bands = (Eigen::VectorXd(3) << 250.0, 1000.0, 4000.0).finished();
    noise::BandNoise b;
    b.W.resize(3, noise::kComponents);
    b.p2.resize(3, noise::kComponents);
    for (Eigen::Index k = 0; k < 3; ++k)
        for (int c = 0; c < noise::kComponents; ++c)
            b.W(k, c) = 1e-6 * (1 + c) * (1 + 2 * k), b.p2(k, c) = 4e-8 * (5 - c) * (1 + k);
    b.W(1, 3) = 0;  // no power: -inf, left out of the sums
    const noise::BandLevels L = noise::band_levels(b);
    EXPECT_NEAR(L.LW(0, 0), 60.0, 1e-12);  // 1e-6 W re 1e-12 W
    EXPECT_TRUE(std::isinf(L.LW(1, 3)) && L.LW(1, 3) < 0);
    for (Eigen::Index k = 0; k < 3; ++k) {
        EXPECT_NEAR(L.LW_total(k), 10 * std::log10(b.W.row(k).sum() / 1e-12), 1e-12);
        EXPECT_NEAR(L.Lp_total(k), 10 * std::log10(b.p2.row(k).sum() / 4e-10), 1e-12);
    }
    const Eigen::MatrixXd A = noise::a_weighted_totals(bands, L.LW, L.LW_total);
    ASSERT_EQ(A.cols(), noise::kComponents + 1);
    double sum = 0;
    for (int c = 0; c < noise::kComponents; ++c) sum += std::pow(10.0, A(0, c) / 10);
    EXPECT_NEAR(A(0, noise::kComponents), 10 * std::log10(sum), 1e-10);
    // One component alone: its bands' levels A-weighted and added.
    double s0 = 0;
    for (Eigen::Index k = 0; k < 3; ++k) s0 += std::pow(10.0, (L.LW(k, 0) + noise::a_weighting_db(bands(k))) / 10);
    EXPECT_NEAR(A(0, 0), 10 * std::log10(s0), 1e-10);
}
