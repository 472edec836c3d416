// The names of the three models (docs/model-interface.md), one per model as the CLI says
// them: Model 3 "axi" (axisymmetric harmonics), Model 1 "fe3d" (the 3-D mesh), Model 2
// "modal" (the 3-D model reduced on its modes). Header-only, so that the option parser
// (cli/) names the models without linking them.
#pragma once
#include <optional>
#include <string>

namespace ew::models {

// In the order of the alternatives of models::Matrices (models/model.hpp).
enum class Model { Axi = 0, Fe3d = 1, Modal = 2 };
inline constexpr Model kModels[] = {Model::Axi, Model::Fe3d, Model::Modal};

// The CLI's name: axi, fe3d, modal.
inline const char* to_string(Model m) { return m == Model::Axi ? "axi" : m == Model::Fe3d ? "fe3d" : "modal"; }
// The model of a CLI name (a container's `model`); nullopt for another string.
inline std::optional<Model> from_string(const std::string& s) {
    for (Model m : kModels)
        if (s == to_string(m)) return m;
    return std::nullopt;
}
// The container kind of its matrices.
inline const char* matrices_kind(Model m) {
    return m == Model::Axi ? "axi-matrices" : m == Model::Fe3d ? "fe3d-matrices" : "modal-matrices";
}
// For messages: "Model 3 (axi-matrices)".
inline std::string title(Model m) {
    return std::string("Model ") + (m == Model::Axi ? "3" : m == Model::Fe3d ? "1" : "2") + " (" + matrices_kind(m) + ")";
}
// A bit per model, for the sets of models an option applies to (cli::Option::models).
constexpr unsigned bit(Model m) { return 1u << static_cast<unsigned>(m); }

}  // namespace ew::models
