#include "models/matrices_fe3d.hpp"

#include "core/errors.hpp"
#include "io/checked_read.hpp"

#include <cmath>

namespace ew::models {
namespace {}  // namespace

namespace {

template <class Src>
void put(io::MatFile& file, Src&& m, bool release) {
    file.set("stiffening", std::string(to_string(m.stiffening)));
    file.set("asymmetry", m.asymmetry);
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
    read_fe3d_matrices(file, m);
    return m;
}

void read_fe3d_matrices(const io::MatFile& file, Fe3dMatrices& m) {
    m.mesh = mesh::get_solid_mesh(file, "mesh_");
    try {
        m.stiffening = parse_stiffening(file.text("stiffening"));
    } catch (const UsageError& e) {
        throw DataError(std::string(e.what()) + " (in the fe3d-matrices file)");
    }
    m.asymmetry = file.has("asymmetry") ? file.text("asymmetry") : std::string();
    check_asymmetry(m.asymmetry, m.mesh, "fe3d-matrices");
    m.material = fe::read_material(file, "fe3d-matrices");
    const Eigen::Index n = 3 * static_cast<Eigen::Index>(m.mesh.num_nodes());
    m.M = io::square_matrix(file, "M", n);
    m.K = io::square_matrix(file, "K", n);
    m.G = io::square_matrix(file, "G", n);
    m.B1 = io::square_matrix(file, "B1", n);
    m.B2 = io::square_matrix(file, "B2", n);
    m.Kg = io::square_matrix(file, "Kg", n);
    m.Ks = io::square_matrix(file, "Ks", n);
    m.c = io::column_vector(file, "c", n);
    m.u1 = io::column_vector(file, "u1", n);
}

void check_asymmetry(const std::string& asymmetry, const mesh::SolidMesh& mesh, const std::string& where) {
    if (asymmetry != "" && asymmetry != "rotating" && asymmetry != "stationary")
        throw DataError("asymmetry: '" + asymmetry + "' is none of '', 'rotating', 'stationary' (in the " + where +
                        " file)");
    if (mesh.perturbation.empty() != asymmetry.empty())
        throw DataError(
            asymmetry.empty()
                ? "the " + where +
                      " of a perturbed mesh do not say whether its asymmetry turns with the wheel "
                      "(no 'asymmetry'): assemble them again (assemble --model fe3d --asymmetry rotating|stationary)"
                : "asymmetry '" + asymmetry + "' on a perfect (unperturbed) mesh in the " + where + " file");
}

void require_frame(const std::string& asymmetry, const std::string& frame, const std::string& what) {
    if (asymmetry == "rotating" && frame == "fixed")
        throw UsageError(what +
                         ": the wheel's asymmetry turns with it (assembled with --asymmetry rotating), so its "
                         "fixed-frame coefficients are periodic in time; use the rotating frame (--frame rotating)");
    if (asymmetry == "stationary" && frame == "rotating")
        throw UsageError(what +
                         ": the matrices model an asymmetry that stands still in space (--asymmetry stationary), "
                         "which the rotating frame sees moving; assemble with --asymmetry rotating for a lobed wheel");
}

}  // namespace ew::models
