#include "cli/campbell_checks.hpp"

#include "analysis/modes_axi.hpp"
#include "core/errors.hpp"
#include "core/units.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace ew::cli {
namespace {
// A root whose error bound exceeds this share of its frequency (of 1 Hz below 1 Hz, the
// scale the solvers use for zero roots) is not certified. Measured on the coarse wheel,
// 0-3000 km/h: elastic roots below 1e-7 (the solvers' aim), rigid ones 6e-4.
constexpr double kCertifiedRel = 1e-2, kCertifiedFloorHz = 1.0;
}  // namespace

void check_campbell_roots(const Context& ctx, const analysis::CampbellResult& r, bool keep_uncertified) {
    // A rigid root at zero (below kRigidHz: the spin, the translations) is zero by the
    // physics; its bound (the residual of a near-null vector: up to 1e2 Hz from the
    // unreduced solver on a wheelset) is not a frequency's. A rigid root at a frequency
    // (the tilt whirl) is checked as any other.
    size_t bad = 0, worst = 0;
    double worst_ratio = 0;
    for (size_t k = 0; k < r.roots.size(); ++k) {
        const analysis::CampbellRoot& c = r.roots[k];
        if (c.label.family == analysis::Family::Rigid && c.freq_hz() < analysis::kRigidHz) continue;
        const double ratio = c.error_hz / std::max(units::rad_to_hz(std::abs(c.omega)), kCertifiedFloorHz);
        if (ratio <= kCertifiedRel) continue;
        ++bad;
        if (!(ratio <= worst_ratio)) worst = k, worst_ratio = ratio;
    }
    if (bad == 0) return;
    const analysis::CampbellRoot& c = r.roots[worst];
    char msg[320];
    std::snprintf(msg, sizeof msg,
                  "%zu roots are not certified (error bound above %.0e of the frequency); the worst: h = %d, "
                  "%.6g Hz at %.6g km/h, error_hz %.2e",
                  bad, kCertifiedRel, c.h, c.freq_hz(), r.speed_kmh[c.speed], c.error_hz);
    if (!keep_uncertified) throw NumericalError(std::string(msg) + "; --keep-uncertified writes them anyway");
    ctx.warn(msg);
}

void check_campbell_sturm(const Context& ctx, const analysis::CampbellResult& r, models::Stiffening stiffening,
                          bool no_sturm, bool fatal) {
    if (r.certified_points >= r.points || stiffening == models::Stiffening::Paper || no_sturm) return;
    if (fatal)
        throw NumericalError(std::to_string(r.points - r.certified_points) +
                             " speeds failed the Sturm count (a root in the band is missing): raise --basis-factor");
    ctx.warn(std::to_string(r.points - r.certified_points) + " points could not be certified by the Sturm count");
}

}  // namespace ew::cli
