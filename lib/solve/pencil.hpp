// P(Omega, omega) = K + Omega^2 Ks + 2 Omega omega Gs - omega^2 M on one fixed union
// pattern: a linear combination of aligned value arrays (cheap, and the symbolic
// factorisation of every P can be shared).
#pragma once
#include "io/matfile.hpp"

#include <vector>

namespace ew::solve {

struct GyroMatrices;

class QuadraticPencil {
public:
    explicit QuadraticPencil(const GyroMatrices& m);
    io::SparseReal at(double Omega, double omega) const;
    // Same, into `P` (which keeps its storage once it has the pattern: no allocation).
    void fill(double Omega, double omega, io::SparseReal& P) const;

private:
    io::SparseReal pattern_;
    std::vector<double> k_, ks_, gs_, m_;
};

}  // namespace ew::solve
