// The verbs of every model, dispatched once on models::Matrices (models/model.hpp): a tool
// reads the matrices, calls the verb and writes what it returns, whatever the model. Each
// verb refuses, with a UsageError naming the model, what a model does not do.
#pragma once
#include "analysis/campbell_axi.hpp"
#include "analysis/campbell_fe3d.hpp"
#include "analysis/contact_spring.hpp"
#include "analysis/modes_axi.hpp"
#include "analysis/modes_fe3d.hpp"
#include "models/model.hpp"

#include <string>
#include <variant>

namespace ew::analysis {

// ---- modes: the natural frequencies and shapes at rest (Model 3, Model 1) ----------------
using ModesResult = std::variant<AxiModes, Fe3dModes>;
ModesResult modes(const models::Matrices& m, double fmax_hz, int threads, int count = 0);
// The modes container's units line, before the work (the container is made from the input's).
const char* modes_units(models::Model m);
void put_modes(io::MatFile& f, const ModesResult& r, const models::Matrices& m);
std::string modes_tsv(const ModesResult& r);
// "N modes below F Hz" (Model 1: and its Sturm count), for -v.
std::string modes_summary(const ModesResult& r);

// ---- campbell: the roots over speed (every model) ------------------------------------------
// `fe3d`: Model 1's options (ignored by the others).
CampbellResult campbell(const models::Matrices& m, const CampbellSpec& spec, const Fe3dCampbellOptions& fe3d = {});
const char* campbell_units(models::Model m);
// What the solve did, for -v: points, roots, seconds, certification (and Model 2's blocks).
std::string campbell_summary(const CampbellResult& r, const models::Matrices& m, const CampbellSpec& spec, double seconds);
// The campbell container of the model (put_campbell, put_fe3d_campbell, put_modal_campbell).
void put_campbell_of(io::MatFile& f, const CampbellResult& r, const models::Matrices& m, double coupling_tol);

// ---- the wheel on the track: the contact spring at the point fixed in space ----------------
// The section behind any model's matrices (Hertz's radii come from it) and the material.
const mesh::SectionMesh& section_of(const models::Matrices& m);
const models::Material& material_of(const models::Matrices& m);
// Model 3: every harmonic coupled by the spring (campbell_axi_on_track); Models 1 and 2: the
// spring added to K (m is changed: its container then holds the wheel on the track) and the
// model's own sweep; Model 2 as one block (the spring couples every h: spec.coupling_tol 0).
CampbellResult campbell_on_track(models::Matrices& m, const CampbellSpec& spec, const ContactSpring& s,
                                 const Fe3dCampbellOptions& fe3d = {});

}  // namespace ew::analysis
