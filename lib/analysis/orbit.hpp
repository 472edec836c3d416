// Modal orbits at a point fixed in space (the paper's Fig. 8).
//
// A root of the rotating wheel in the fixed frame is q(t) = Re(x e^{-i w t}), w = |omega|
// > 0 (its frequency). At a point P the displacement u_P(t) = Re(x_P e^{-i w t}), x_P in
// C^3, runs over an ellipse once per cycle: u_P = a cos(w t) + b sin(w t) with a = Re x_P,
// b = Im x_P. Its semi-axes are the singular values of [a b] (invariant to the phase of
// x), its plane is spanned by a and b, and it is run counter-clockwise about a x b
// (u x du/dt = w a x b).
//
// Components are cylindrical at P: (radial, tangential = +theta, axial = +z), in that order.
// The roots are scaled to x^H M x = 1 (Models 1 and 3 with their M; z^H z = 1 in Model 2,
// whose basis is M-orthonormal) so that orbits at different speeds compare.
#pragma once
#include "io/matfile.hpp"
#include "mesh/fixed_point.hpp"

#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

namespace ew::analysis {

struct Orbit {
    double semi_major = 0, semi_minor = 0;  // [m] (for the root's scale)
    // Unit major axis, sign fixed so that its largest component (in magnitude; the first
    // of equals) is positive. For a circle any diameter is a major axis: the one at the
    // phase where u = a (w t = 0) is given.
    Eigen::Vector3d major = Eigen::Vector3d::Zero();
    // Unit normal of the orbit plane, sign fixed as the major axis; zero for a line.
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    // +1 if the point runs counter-clockwise about `normal` (right-hand rule: about the
    // + direction of the normal's dominant axis), -1 clockwise, 0 for a line (semi_minor
    // <= 1e-9 semi_major) or a point at rest.
    int sense = 0;
};

// The orbit of u(t) = Re(x e^{-i w t}), w > 0.
Orbit orbit_of(const Eigen::Vector3cd& x);

// The major axis's angle in the radial-axial plane, as the paper plots a tread point
// (axial abscissa, radial ordinate): atan2(major_r, major_z) in degrees, folded to
// (-90, 90] (an axis has no sign); NaN if the axis is tangential: its radial-axial part
// below kTangentialTol (the TSV writes "-", the container 0 with angle_rz_defined 0).
inline constexpr double kTangentialTol = 1e-8;
double radial_axial_angle_deg(const Eigen::Vector3d& axis);

// n points of the orbit at w t = 2 pi k / (n - 1), k = 0 .. n-1 (closed: last = first).
Eigen::Matrix3Xd sample_orbit(const Eigen::Vector3cd& x, int n);

// ---- orbits of the roots of a Campbell (or tracks) container --------------------------

struct OrbitSelection {
    std::vector<int> roots;  // 1-based campbell root numbers; or
    int track = 0;           // > 0: the roots with root_track == track (a tracks container)
    // The point (z, r, theta) [m, m, rad]; none: the nominal contact point.
    std::optional<Eigen::Vector3d> point;
};

struct OrbitRoot {
    int root = 0;   // 1-based campbell root number
    int track = 0;  // root_track (0 when the container has none or the root is on no track)
    double speed_kmh = 0, Omega = 0, freq_hz = 0, growth = 0;
    int h = 0, direction = 0;
    Eigen::Vector3cd x;  // normalised amplitude at P, cylindrical (r, theta, z) [m]
    Orbit orbit;
    // A rotating-frame root of Models 1 and 2 (OrbitSet::harmonics): one OrbitRoot per signed
    // harmonic of the root's field on P's ring, x its part at P at the fixed-frame
    // frequency fixed_hz = |omega + harmonic Omega| / 2 pi (conjugated when negative),
    // weight its share of sum_h |x_h|^2 (P's mean square displacement).
    int harmonic = 0, fixed_direction = 0;
    double fixed_hz = 0, weight = 0;
};

// Harmonics of a rotating-frame root whose share of P's mean square is below this are not
// listed (a perfect wheel's others are round-off).
inline constexpr double kOrbitHarmonicFloor = 1e-6;

struct OrbitSet {
    std::string model, frame;
    // fe3d and modal roots in the rotating frame: seen from P fixed in space, each root is a sum of
    // ellipses, one row per harmonic (docs/rotating-frame.md §5).
    bool harmonics = false;
    mesh::FixedPoint point;
    std::vector<OrbitRoot> roots;  // in the order asked for (by root number for a track)
};

// Reads a campbell or tracks container of model 'fe3d', 'modal' or 'axi' (Model 3: the
// section field times exp(i h theta)). Models 1, 2 rotating frame: P must be a node
// (its ring of nodes carries the harmonics: UsageError otherwise). DataError on a container without mode shapes, a
// --track on a container without root_track, a track with no roots; UsageError on a root
// number out of range or a point off the mesh.
OrbitSet campbell_orbits(const io::MatFile& f, const OrbitSelection& sel);

// root track speed_kmh freq_hz h direction semi_major_m semi_minor_m major_r major_t major_z
// angle_rz_deg normal_r normal_t normal_z sense ("-" for the angle of a tangential axis);
// with harmonics, after direction: harmonic weight fixed_freq_hz fixed_direction
std::string orbits_tsv(const OrbitSet& s);
// The sampled orbits for plotting, one block per root separated by a blank line:
// root speed_kmh freq_hz k phase_deg u_r u_t u_z
std::string orbit_curves_tsv(const OrbitSet& s, int samples);

// Container kind "orbits": the TSV columns (major, normal as R x 3), x_re/x_im (R x 3),
// the point (point_zrt, point_nodes, point_weights, point_element) and the sampled
// orbits orbit_r/orbit_t/orbit_z (R x samples).
void put_orbits(io::MatFile& out, const OrbitSet& s, int samples);

}  // namespace ew::analysis
