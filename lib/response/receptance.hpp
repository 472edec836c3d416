// Receptances of the rotating wheel at points fixed in space: the result every model's
// solver fills, its table and its container.
//
// Time convention of the receptances: force F e^{i w t}, response u e^{i w t}, H = u / F,
// w > 0 (the usual one of FRF measurements; the Campbell roots use e^{-i w t}). Directions
// are cylindrical at each point: r radial (outwards), t tangential (+theta, the sense of
// rotation), z axial. The 3 x 3 terms are stored as columns in the order
//     rr rt rz tr tt tz zr zt zz      (response direction, then force direction),
// H_ij = u_i(response point) / F_j(force point).
#pragma once
#include "io/matfile.hpp"
#include "mesh/fixed_point.hpp"
#include "response/frequency_grid.hpp"

#include <Eigen/Dense>
#include <iosfwd>
#include <string>
#include <vector>

namespace ew::response {

enum class Quantity { Receptance, Mobility, Accelerance };
const char* to_string(Quantity q);
const char* unit_of(Quantity q);
Quantity parse_quantity(const std::string& s);  // UsageError otherwise

// "rr rt rz tr tt tz zr zt zz"
extern const char* const kTermNames[9];

struct FrfResult {
    std::string model;    // 'axi' | 'modal' | 'fe3d'
    std::string method;   // how it was computed (one line)
    std::string damping;  // Damping::describe()
    double speed_kmh = 0, Omega = 0;
    Quantity quantity = Quantity::Receptance;
    mesh::FixedPoint response_point, force_point;
    Eigen::VectorXd freq_hz;            // N
    Eigen::MatrixXcd H;                 // N x 9, receptance [m/N] (converted on output)
    std::vector<Resonance> resonances;  // in the band, ascending
    int basis_size = 0;                 // largest reduced system (0: direct)
    std::vector<int> harmonics;         // Model 3: the harmonics summed (signed ones are +-h)
};

// The stored receptance converted to the quantity: mobility i w H, accelerance -w^2 H.
Eigen::MatrixXcd quantity_values(const FrfResult& r);

// Header line then one row per frequency: freq_hz and, per term, <term>_mag <term>_phase_deg
// <term>_re <term>_im (phase in (-180, 180]).
std::string frf_tsv(const FrfResult& r);
// The table's term columns, and the cells of row k of the N x 9 values Q, each after a tab:
// frf_tsv's, and those of the tables that add columns before them (frf --frame rotating).
void put_term_header(std::ostream& o);
void put_term_cells(std::ostream& o, const Eigen::MatrixXcd& Q, Eigen::Index k);

// Container kind "frf": freq_hz (N x 1), H_re, H_im (N x 9, the quantity), terms, quantity,
// units, model, method, damping, speed_kmh, Omega, point_zrt / force_point_zrt (asked for),
// point_nodes/weights (1-based) of both, resonances: poles_hz, poles_bandwidth_hz, poles_h,
// poles_direction.
void put_frf(io::MatFile& f, const FrfResult& r);

}  // namespace ew::response
