// The S1002 wheel tread and flange (EN 13715): height F(S) of the profile above the
// nominal rolling radius, as a function of the lateral coordinate S measured from the
// taping line (S < 0 towards the flange). Millimetres in and out: the standard is
// written in mm, and the callers convert at the boundary.
#pragma once
#include <array>

namespace ew::geometry::s1002 {

// The standard's range: the flange back at S = -70, the end of piece A at S = +60.
inline constexpr double kSMin = -70.0;
inline constexpr double kSMaxStandard = 60.0;

// Piece boundaries from the flange towards the field side: H|G, G|F, F|E, E|D, D|C, C|B, B|A.
extern const std::array<double, 7> kPieceBoundaries;

// F(S) [mm] for S in [-70, +inf): beyond S = +60 piece A (slope 1:15) is extended, which is
// how the wheel's field-side chamfer-free rim is completed. std::domain_error below -70.
double height(double S);
// dF/dS (analytic). +infinity at S = -70, where the flange back is vertical.
double slope(double S);
// The piece letter 'A'..'H' holding S (the boundaries belong to the piece on the field side).
char piece(double S);

}  // namespace ew::geometry::s1002
