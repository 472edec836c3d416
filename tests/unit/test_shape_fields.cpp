// Mode shapes as fields on the 3-D mesh: Model 1's fields are its X columns node for node;
// Model 3's revolved modes and rotating roots lie in the span of Model 1's modes of the same
// frequency on the same mesh (which checks the revolve kinematics W_theta = i V_theta, and a
// wrong sign is shown to fail the same test); scaling to a peak; and the glTF morph targets
// read back with assimp's importer (count, names, each vertex's displacement).
#include "analysis/modes_axi.hpp"
#include "analysis/campbell_axi.hpp"
#include "analysis/shape_export.hpp"
#include "analysis/shape_fields.hpp"
#include "analysis/modes_fe3d.hpp"
#include "core/errors.hpp"
#include "export/surface.hpp"
#include "mesh/extrude.hpp"
#include "mesh/structured.hpp"
#include "models/assembly_axi.hpp"
#include "models/assembly_fe3d.hpp"

#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <tuple>
#include <unistd.h>

using namespace ew;

namespace {

constexpr int kSectors = 72;  // fine enough round the circumference for Model 1 to be within 3 % of Model 3

// A thick ring (100 mm x 100 mm), 3 x 3 elements: every family among its low modes.
const mesh::SectionMesh& section() {
    static mesh::SectionMesh s = mesh::structured_rectangle({0.0, 0.1, 0.3, 0.4}, 3, 3, mesh::ElementType::Q4);
    return s;
}

struct Models {
    models::Fe3dMatrices f3;
    io::MatFile fe3d_modes, axi_modes, axi_campbell;
    analysis::Fe3dModes sm;
};

const Models& fixture() {
    static Models m = [] {
        Models r;
        const mesh::SolidMesh solid = mesh::revolve(section(), kSectors);
        r.f3 = models::assemble_fe3d(solid, models::Material{}, models::Stiffening::None, 1);
        r.sm = analysis::fe3d_modes(r.f3, 0, 1, 40);
        analysis::put_fe3d_modes(r.fe3d_modes, r.sm, r.f3);
        const models::AxiMatrices am = models::assemble_axi(section(), models::Material{}, {0, 1, 2, 3},
                                                            models::Stiffening::None, models::Kinematics::Exact, 1);
        analysis::put_axi_modes(r.axi_modes, analysis::axi_modes(am, 0, 1, 3), am);
        analysis::CampbellSpec spec;
        spec.Omega = {0.0};
        spec.speed_kmh = {0.0};
        spec.fmax_hz = 1500;
        analysis::put_campbell(r.axi_campbell, analysis::campbell_axi(am, spec), am);
        return r;
    }();
    return m;
}

Eigen::VectorXd flat(const Eigen::MatrixX3d& u) {
    const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> r = u;
    return Eigen::Map<const Eigen::VectorXd>(r.data(), r.size());
}

// Share of u (mass-weighted) in the span of Model 1's M-orthonormal modes of harmonic h
// within 3 % of f (the discretisation difference of the two models).
double share_in_model1(const Eigen::VectorXd& u, double f_hz, int h) {
    const Models& m = fixture();
    const Eigen::VectorXd Mu = m.f3.M * u;
    double in = 0;
    int used = 0;
    for (const auto& md : m.sm.modes)
        if (md.label.h == std::abs(h) && std::abs(md.freq_hz - f_hz) < 0.03 * f_hz) {
            in += std::pow(m.sm.X.col(md.column).dot(Mu), 2);
            ++used;
        }
    EXPECT_GE(used, 1) << "no Model 1 mode near " << f_hz << " Hz";
    return in / u.dot(Mu);
}

}  // namespace

TEST(ShapeFields, Model1ModesAreTheColumnsOfX) {
    const Models& m = fixture();
    analysis::ShapeSelection sel;
    sel.numbers = {9, 7};
    const analysis::ShapeSet s = analysis::shape_fields(m.fe3d_modes, sel);
    ASSERT_EQ(s.shapes.size(), 2u);
    EXPECT_EQ(s.model, "fe3d");
    EXPECT_EQ(s.mesh.num_nodes(), m.f3.mesh.num_nodes());
    const Eigen::MatrixXd& X = m.fe3d_modes.dense("X");
    for (size_t j = 0; j < 2; ++j) {
        const auto& f = s.shapes[j];
        const int col = sel.numbers[j] - 1;
        EXPECT_EQ(f.number, sel.numbers[j]);
        EXPECT_FALSE(f.complex);
        for (int i = 0; i < s.mesh.num_nodes(); ++i)
            for (int c = 0; c < 3; ++c) ASSERT_EQ(f.re(i, c), X(3 * i + c, col)) << "node " << i;
        char want[64];
        std::snprintf(want, sizeof want, "mode_%02d_%.1fHz_h%d_", col + 1, m.sm.modes[col].freq_hz, m.sm.modes[col].label.h);
        EXPECT_EQ(f.name.rfind(want, 0), 0u) << f.name << " vs " << want;
    }
}

TEST(ShapeFields, NormalisedToThePeak) {
    analysis::ShapeSet s = analysis::shape_fields(fixture().axi_campbell, {{3, 10}, 0, kSectors});
    const analysis::ShapeSet raw = s;
    analysis::normalise_shapes(s, 0.02);
    for (size_t j = 0; j < s.shapes.size(); ++j) {
        EXPECT_NEAR(analysis::peak_displacement(s.shapes[j]), 0.02, 1e-15);
        // The same shape: one positive factor on re and im.
        const double k = s.shapes[j].re.norm() / raw.shapes[j].re.norm();
        EXPECT_GT(k, 0);
        EXPECT_LT((s.shapes[j].re - k * raw.shapes[j].re).norm(), 1e-12 * s.shapes[j].re.norm());
        EXPECT_LT((s.shapes[j].im - k * raw.shapes[j].im).norm(), 1e-12 * s.shapes[j].re.norm());
        // A travelling wave (h >= 1) moves every node of a ring over a circle-like orbit: the
        // peak is reached all round, not only at theta = 0.
    }
    EXPECT_NEAR(analysis::outer_radius(s.mesh), 0.4, 1e-12);
}

TEST(ShapeFields, Model3ModesRevolvedAreModel1Modes) {
    const Models& m = fixture();
    const io::MatFile& f = m.axi_modes;
    const Eigen::MatrixXd& X = f.dense("X");
    const Eigen::MatrixXd& freq = f.dense("freq_hz");
    const io::IntArray h = f.ints("h");
    analysis::ShapeSelection sel;
    sel.sectors = kSectors;
    const analysis::ShapeSet s = analysis::shape_fields(f, sel);
    ASSERT_EQ(static_cast<Eigen::Index>(s.shapes.size()), X.cols());
    // Same section, same sectors: the revolved mesh is Model 1's, node for node.
    ASSERT_EQ(s.mesh.nodes, m.f3.mesh.nodes);
    int checked = 0, discriminating = 0;
    for (size_t j = 0; j < s.shapes.size(); ++j) {
        const double fj = freq(static_cast<Eigen::Index>(j));
        if (fj < 1.0) continue;  // rigid
        const auto& sf = s.shapes[j];
        EXPECT_FALSE(sf.complex);
        const double share = share_in_model1(flat(sf.re), fj, sf.h);
        EXPECT_GT(share, 0.99) << sf.name;
        ++checked;
        // The same field with the tangential sign flipped (W_theta = -i V_theta): must fail
        // wherever the mode has tangential and in-plane/axial content together.
        const int hj = static_cast<int>(h.data[j]);
        if (hj == 0) continue;
        Eigen::MatrixX3d wrong(s.mesh.num_nodes(), 3);
        double t_energy = 0, all = 0;
        for (int i = 0; i < s.mesh.num_nodes(); ++i) {
            const double th = s.mesh.node_theta[i], c = std::cos(th), sn = std::sin(th);
            const int a = s.mesh.node_section[i];
            const double ur = X(3 * a, j) * std::cos(hj * th), ut = X(3 * a + 1, j) * std::sin(hj * th),
                         uz = X(3 * a + 2, j) * std::cos(hj * th);
            wrong.row(i) << c * ur - sn * ut, sn * ur + c * ut, uz;
            t_energy += ut * ut, all += ur * ur + ut * ut + uz * uz;
        }
        if (t_energy > 0.01 * all) {
            EXPECT_LT(share_in_model1(flat(wrong), fj, hj), 0.97) << sf.name << ": the wrong tangential sign passes too";
            ++discriminating;
        }
    }
    EXPECT_GE(checked, 6);
    EXPECT_GE(discriminating, 3);
}

TEST(ShapeFields, Model3RootsRevolvedAreModel1Waves) {
    const Models& m = fixture();
    const analysis::ShapeSet s = analysis::shape_fields(m.axi_campbell, {{}, 0, kSectors});
    int checked = 0;
    for (const auto& sf : s.shapes) {
        if (sf.freq_hz < 1.0) continue;
        ASSERT_TRUE(sf.complex);
        EXPECT_EQ(sf.name.rfind("root_", 0), 0u);
        EXPECT_NE(sf.name.find("_0kmh_"), std::string::npos) << sf.name;
        // Real and imaginary parts: two standing members of the pair (or, h = 0, one shape).
        EXPECT_GT(share_in_model1(flat(sf.re), sf.freq_hz, sf.h), 0.99) << sf.name;
        if (sf.im.norm() > 1e-6 * sf.re.norm()) {
            EXPECT_GT(share_in_model1(flat(sf.im), sf.freq_hz, sf.h), 0.99) << sf.name;
        }
        if (sf.h >= 1) {
            // A travelling wave: re and im equally strong and M-orthogonal.
            const Eigen::VectorXd a = flat(sf.re), b = flat(sf.im);
            const double aa = a.dot(m.f3.M * a), bb = b.dot(m.f3.M * b), ab = a.dot(m.f3.M * b);
            EXPECT_NEAR(bb / aa, 1.0, 1e-6) << sf.name;
            EXPECT_LT(std::abs(ab) / aa, 1e-6) << sf.name;
        }
        ++checked;
    }
    EXPECT_GE(checked, 8);  // h = 2 and 3, axial and radial, backward and forward
}

TEST(ShapeFields, BadSelections) {
    const Models& m = fixture();
    EXPECT_THROW(analysis::shape_fields(m.fe3d_modes, {{41}, 0, 72}), UsageError);
    EXPECT_THROW(analysis::shape_fields(m.fe3d_modes, {{0}, 0, 72}), UsageError);
    EXPECT_THROW(analysis::shape_fields(m.fe3d_modes, {{}, 2, 72}), DataError);  // no root_track
    // More than kMaxShapes shapes in one file: refused, naming --modes.
    io::MatFile many;
    for (const auto& v : m.fe3d_modes.variables())
        if (v.name != "X" && v.name != "freq_hz" && v.name != "h" && v.name != "family") many.set(v.name, v.value);
    const int n = analysis::kMaxShapes + 1;
    const Eigen::MatrixXd& X = m.fe3d_modes.dense("X");
    many.set("X", Eigen::MatrixXd(X.col(6).replicate(1, n)));
    many.set("freq_hz", Eigen::MatrixXd(Eigen::MatrixXd::Constant(n, 1, 100.0)));
    many.set("h", io::IntArray::column(std::vector<std::int64_t>(n, 2)));
    many.set("family", io::IntArray::column(std::vector<std::int64_t>(n, 1)));
    try {
        analysis::shape_fields(many, {});
        FAIL() << n << " shapes were accepted";
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("--modes"), std::string::npos) << e.what();
    }
    EXPECT_EQ(analysis::shape_fields(many, {{1, 201}, 0, 72}).shapes.size(), 2u);
    io::MatFile no_x = m.fe3d_modes;
    io::MatFile stripped;
    for (const auto& v : no_x.variables())
        if (v.name != "X") stripped.set(v.name, v.value);
    try {
        analysis::shape_fields(stripped, {});
        FAIL() << "a modes file without X was accepted";
    } catch (const DataError& e) {
        EXPECT_NE(std::string(e.what()).find("no mode shapes"), std::string::npos) << e.what();
    }
}

// ---- glTF morph targets, read back by assimp -----------------------------------------

namespace {

// Vertex position (as stored, single precision) -> mesh node.
std::map<std::tuple<float, float, float>, int> node_by_position(const mesh::SolidMesh& m) {
    std::map<std::tuple<float, float, float>, int> at;
    for (int i = 0; i < m.num_nodes(); ++i)
        at[{static_cast<float>(m.nodes(i, 0)), static_cast<float>(m.nodes(i, 1)), static_cast<float>(m.nodes(i, 2))}] = i;
    return at;
}

void check_targets(const aiScene* sc, const analysis::ShapeSet& s) {
    ASSERT_NE(sc, nullptr);
    ASSERT_EQ(sc->mNumMeshes, 1u);
    const aiMesh* mesh = sc->mMeshes[0];
    ASSERT_EQ(mesh->mNumAnimMeshes, s.shapes.size());
    const auto at = node_by_position(s.mesh);
    const double tol = 1e-6 * 0.4;  // single precision of coordinates ~0.4 m
    for (unsigned t = 0; t < mesh->mNumAnimMeshes; ++t) {
        const aiAnimMesh* am = mesh->mAnimMeshes[t];
        const auto& sf = s.shapes[t];
        EXPECT_EQ(std::string(am->mName.C_Str()), sf.name);
        ASSERT_EQ(am->mNumVertices, mesh->mNumVertices);
        ASSERT_NE(am->mVertices, nullptr);
        int matched = 0;
        for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
            const aiVector3D& p = mesh->mVertices[v];
            auto it = at.find({p.x, p.y, p.z});
            ASSERT_NE(it, at.end()) << "vertex " << v << " is no mesh node";
            const aiVector3D& q = am->mVertices[v];
            const Eigen::Vector3d d(q.x - p.x, q.y - p.y, q.z - p.z);
            ASSERT_LT((d - sf.re.row(it->second).transpose()).norm(), tol) << sf.name << " vertex " << v;
            ++matched;
        }
        EXPECT_EQ(matched, static_cast<int>(io::boundary_triangles(s.mesh).nodes.size()));
    }
}

}  // namespace

TEST(GltfMorph, TargetsReadBackByAssimp) {
    analysis::ShapeSet s = analysis::shape_fields(fixture().fe3d_modes, {{7, 8, 12}, 0, 72});
    analysis::normalise_shapes(s, 0.02);
    const auto targets = analysis::morph_targets(s, 0.0);
    // .glb: one blob.
    const auto glb = io::surface_files("w.glb", s.mesh, targets);
    ASSERT_EQ(glb.size(), 1u);
    Assimp::Importer imp;
    const aiScene* sc = imp.ReadFileFromMemory(glb[0].second.data(), glb[0].second.size(), 0, "glb");
    ASSERT_NE(sc, nullptr) << imp.GetErrorString();
    check_targets(sc, s);

    // .gltf + .bin, from disk: the .gltf must find its buffer by the name it was given.
    const auto dir = std::filesystem::temp_directory_path() / ("ew-gltf-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string path = (dir / "wheel.gltf").string();
    const auto files = io::surface_files(path, s.mesh, targets);
    ASSERT_EQ(files.size(), 2u);
    // The buffer next to it, named in the .gltf (assimp picks the name: wheel_0.bin).
    const std::string bin = std::filesystem::path(files[1].first).filename().string();
    EXPECT_EQ(std::filesystem::path(files[1].first).parent_path(), dir);
    EXPECT_NE(files[0].second.find("\"uri\": \"" + bin + "\""), std::string::npos) << bin;
    for (const auto& [p, bytes] : files) std::ofstream(p, std::ios::binary) << bytes;
    Assimp::Importer imp2;
    check_targets(imp2.ReadFile(path, 0), s);
    std::filesystem::remove_all(dir);

    // Targets only where the format has them.
    EXPECT_THROW(io::surface_files("w.stl", s.mesh, targets), UsageError);
}
