#include "analysis/verbs.hpp"

#include "analysis/campbell_axi_track.hpp"
#include "analysis/campbell_modal.hpp"
#include "analysis/speed_solver_modal.hpp"
#include "core/errors.hpp"
#include "io/text.hpp"

#include <algorithm>
#include <cstdio>

namespace ew::analysis {

ModesResult modes(const models::Matrices& m, double fmax_hz, int threads, int count) {
    if (const auto* axi = std::get_if<models::AxiMatrices>(&m)) return axi_modes(*axi, fmax_hz, threads, count);
    if (const auto* fe3d = std::get_if<models::Fe3dMatrices>(&m)) return fe3d_modes(*fe3d, fmax_hz, threads, count);
    throw UsageError("modes does not apply to " + models::title(models::model_of(m)) +
                     ": its modes are the basis it was reduced on");
}

const char* modes_units(models::Model m) {
    return m == models::Model::Fe3d ? "SI: Hz, m; X Cartesian (see fe3d-matrices)"
                                    : "SI: Hz, m; X real form (see axi-matrices)";
}

void put_modes(io::MatFile& f, const ModesResult& r, const models::Matrices& m) {
    if (const auto* axi = std::get_if<AxiModes>(&r)) return put_axi_modes(f, *axi, std::get<models::AxiMatrices>(m));
    put_fe3d_modes(f, std::get<Fe3dModes>(r), std::get<models::Fe3dMatrices>(m));
}

std::string modes_tsv(const ModesResult& r) {
    if (const auto* axi = std::get_if<AxiModes>(&r)) return axi_modes_tsv(*axi);
    return fe3d_modes_tsv(std::get<Fe3dModes>(r));
}

std::string modes_summary(const ModesResult& r) {
    return std::visit(
        [](const auto& x) {
            std::string s = std::to_string(x.modes.size()) + " modes below " + io::text::fmt("%.6g Hz", x.fmax_hz);
            if constexpr (std::is_same_v<std::decay_t<decltype(x)>, Fe3dModes>) {
                s += " (Sturm count " + std::to_string(x.sturm_count) + ")";
                const solve::SymModesTimes& t = x.times;
                if (t.solves > 0) {
                    char b[256];
                    std::snprintf(b, sizeof b,
                                  "; times: Sturm count %.2f s%s, factorisation %.2f s, waited %.2f s, Lanczos %.2f s "
                                  "(%ld vectors solved%s), labels %.2f s",
                                  t.count, t.beside ? " (beside)" : "", t.factorise, t.wait, t.lanczos, t.solves,
                                  t.block_fallback ? "; block Lanczos not converged, Spectra's after it" : "",
                                  x.labelling_s);
                    s += b;
                }
            }
            return s;
        },
        r);
}

CampbellResult campbell(const models::Matrices& m, const CampbellSpec& spec, const Fe3dCampbellOptions& fe3d) {
    switch (models::model_of(m)) {
        case models::Model::Axi: return campbell_axi(std::get<models::AxiMatrices>(m), spec);
        case models::Model::Fe3d: return campbell_fe3d(std::get<models::Fe3dMatrices>(m), spec, fe3d);
        case models::Model::Modal: return campbell_modal(std::get<models::ModalMatrices>(m), spec);
    }
    return {};
}

const char* campbell_units(models::Model m) {
    switch (m) {
        case models::Model::Axi: return "SI: rad/s, Hz, km/h; X real form";
        case models::Model::Fe3d: return "SI: rad/s, Hz, km/h; X + i Xi Cartesian";
        case models::Model::Modal: return "SI: rad/s, Hz, km/h; X + i Xi modal coordinates (x = Phi z)";
    }
    return "";
}

std::string campbell_summary(const CampbellResult& r, const models::Matrices& m, const CampbellSpec& spec, double seconds) {
    char msg[200];
    if (const auto* reduced = std::get_if<models::ModalMatrices>(&m)) {
        const ModalSpeedSolver blocks(*reduced, spec.fmax_hz, spec.coupling_tol);
        size_t largest = 0;
        for (const auto& b : blocks.blocks()) largest = std::max(largest, b.size());
        std::snprintf(msg, sizeof msg,
                      "%d speeds, %zu roots, %.3f s on a basis of %lld modes in %zu coupled blocks (largest %zu); "
                      "%d certified by Sturm count",
                      r.points, r.roots.size(), seconds, static_cast<long long>(reduced->size()), blocks.blocks().size(),
                      largest, r.certified_points);
    } else if (std::holds_alternative<models::Fe3dMatrices>(m)) {
        std::snprintf(msg, sizeof msg,
                      "%d speeds, %zu roots, %.3f s; %d certified by Sturm count; %d basis vectors added by residual "
                      "correction",
                      r.points, r.roots.size(), seconds, r.certified_points, r.refined_roots);
    } else {
        std::snprintf(msg, sizeof msg,
                      "%d points (speed x harmonic), %zu roots, %.3f s; %d certified by Sturm count, %d by the full "
                      "solver; %d roots refined by Newton iteration",
                      r.points, r.roots.size(), seconds, r.certified_points, r.full_solver_points, r.refined_roots);
    }
    return msg;
}

void put_campbell_of(io::MatFile& f, const CampbellResult& r, const models::Matrices& m, double coupling_tol) {
    switch (models::model_of(m)) {
        case models::Model::Axi: return put_campbell(f, r, std::get<models::AxiMatrices>(m));
        case models::Model::Fe3d: return put_fe3d_campbell(f, r, std::get<models::Fe3dMatrices>(m));
        case models::Model::Modal: return put_modal_campbell(f, r, std::get<models::ModalMatrices>(m), coupling_tol);
    }
}

const mesh::SectionMesh& section_of(const models::Matrices& m) {
    if (const auto* axi = std::get_if<models::AxiMatrices>(&m)) return axi->mesh;
    if (const auto* fe3d = std::get_if<models::Fe3dMatrices>(&m)) return fe3d->mesh.section;
    return std::get<models::ModalMatrices>(m).mesh.section;
}

const models::Material& material_of(const models::Matrices& m) {
    return std::visit([](const auto& x) -> const models::Material& { return x.material; }, m);
}

CampbellResult campbell_on_track(models::Matrices& m, const CampbellSpec& spec, const ContactSpring& s,
                                 const Fe3dCampbellOptions& fe3d) {
    CampbellResult r;
    if (auto* axi = std::get_if<models::AxiMatrices>(&m)) {
        if (spec.full_solver)
            throw UsageError("--full does not apply to the wheel on the track (Model 3 is solved coupled)");
        r = campbell_axi_on_track(*axi, spec, section_contact_directions(axi->mesh, s));
    } else if (auto* solid = std::get_if<models::Fe3dMatrices>(&m)) {
        add_contact(*solid, fe3d_contact_directions(solid->mesh, s));
        r = campbell_fe3d(*solid, spec, fe3d);
    } else {
        auto& modal = std::get<models::ModalMatrices>(m);
        add_contact(modal, fe3d_contact_directions(modal.mesh, s));
        CampbellSpec one = spec;
        one.coupling_tol = 0;
        r = campbell_modal(modal, one);
    }
    r.contact = describe(s);
    return r;
}

}  // namespace ew::analysis
