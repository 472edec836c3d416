#include "models/fe3d_matrices.hpp"

#include "core/errors.hpp"

#include <cmath>

namespace ew::models {
namespace {

const io::SparseReal& square(const io::MatFile& f, const std::string& name, Eigen::Index n) {
    const io::SparseReal& A = f.sparse(name);
    if (A.rows() != n || A.cols() != n)
        throw DataError(name + ": expected " + std::to_string(n) + "x" + std::to_string(n) + " (3 DOFs x " +
                        std::to_string(n / 3) + " mesh nodes), got " + std::to_string(A.rows()) + "x" +
                        std::to_string(A.cols()));
    for (Eigen::Index k = 0; k < A.nonZeros(); ++k)
        if (!std::isfinite(A.valuePtr()[k])) throw DataError(name + ": non-finite entry");
    return A;
}

Eigen::VectorXd column(const io::MatFile& f, const std::string& name, Eigen::Index n) {
    const Eigen::MatrixXd& v = f.dense(name);
    if (v.rows() != n || v.cols() != 1)
        throw DataError(name + ": expected " + std::to_string(n) + "x1, got " + std::to_string(v.rows()) + "x" +
                        std::to_string(v.cols()));
    if (!v.allFinite()) throw DataError(name + ": non-finite entry");
    return v.col(0);
}

}  // namespace

namespace {

template <class Src>
void put(io::MatFile& file, Src&& m, bool release) {
    file.set("stiffening", std::string(to_string(m.stiffening)));
    file.set("E", io::scalar_value(m.material.E));
    file.set("nu", io::scalar_value(m.material.nu));
    file.set("rho", io::scalar_value(m.material.rho));
    auto sparse = [&](const char* name, const io::SparseReal& A) {
        file.set(name, A);
        if (release) {
            io::SparseReal empty;
            const_cast<io::SparseReal&>(A).swap(empty);
        }
    };
    sparse("M", m.M);
    sparse("K", m.K);
    sparse("G", m.G);
    sparse("B1", m.B1);
    sparse("B2", m.B2);
    sparse("Kg", m.Kg);
    sparse("Ks", m.Ks);
    file.set("c", Eigen::MatrixXd(m.c));
    file.set("u1", Eigen::MatrixXd(m.u1));
    mesh::put_solid_mesh(file, m.mesh, "mesh_");
}

}  // namespace

void put_fe3d_matrices(io::MatFile& file, const Fe3dMatrices& m) { put(file, m, false); }
void put_fe3d_matrices(io::MatFile& file, Fe3dMatrices&& m) { put(file, m, true); }

Fe3dMatrices get_fe3d_matrices(const io::MatFile& file) {
    Fe3dMatrices m;
    m.mesh = mesh::get_solid_mesh(file, "mesh_");
    try {
        m.stiffening = parse_stiffening(file.text("stiffening"));
    } catch (const UsageError& e) {
        throw DataError(std::string(e.what()) + " (in the fe3d-matrices file)");
    }
    m.material = {file.scalar("E"), file.scalar("nu"), file.scalar("rho")};
    if (!(std::isfinite(m.material.E) && m.material.E > 0 && std::isfinite(m.material.rho) && m.material.rho > 0 &&
          m.material.nu > -1 && m.material.nu < 0.5))
        throw DataError("E, nu, rho: not a valid isotropic material in the fe3d-matrices file");
    const Eigen::Index n = 3 * static_cast<Eigen::Index>(m.mesh.num_nodes());
    m.M = square(file, "M", n);
    m.K = square(file, "K", n);
    m.G = square(file, "G", n);
    m.B1 = square(file, "B1", n);
    m.B2 = square(file, "B2", n);
    m.Kg = square(file, "Kg", n);
    m.Ks = square(file, "Ks", n);
    m.c = column(file, "c", n);
    m.u1 = column(file, "u1", n);
    return m;
}

}  // namespace ew::models
