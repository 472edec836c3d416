#include "models/model.hpp"

#include "io/container.hpp"

namespace ew::models {

Model model_of(const io::MatFile& file, const std::vector<Model>& accepted, const std::string& source) {
    std::vector<std::string> kinds;
    for (Model m : accepted) kinds.push_back(matrices_kind(m));
    const std::string kind = io::expect_kind_of(file, kinds, source);
    for (Model m : accepted)
        if (kind == matrices_kind(m)) return m;
    return accepted.front();  // not reached: expect_kind_of refused any other kind
}

Matrices read_matrices(const io::MatFile& file, Model m) {
    // One object returned on every path (named: no copy), the 3-D matrices read into it in
    // place (models/matrices_fe3d.hpp: moving them would copy them).
    Matrices r;
    switch (m) {
        case Model::Axi: r = get_axi_matrices(file); break;
        case Model::Fe3d: read_fe3d_matrices(file, r.emplace<Fe3dMatrices>()); break;
        case Model::Modal: r = get_modal_matrices(file); break;
    }
    return r;
}

double rolling_radius(const Matrices& m) {
    return std::visit([](const auto& x) { return x.mesh.R0; }, m);
}

Stiffening stiffening(const Matrices& m) {
    return std::visit([](const auto& x) { return x.stiffening; }, m);
}

}  // namespace ew::models
