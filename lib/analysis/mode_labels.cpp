#include "analysis/mode_labels.hpp"

#include "core/errors.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

namespace ew::analysis {

const char* to_string(Family f) {
    switch (f) {
        case Family::Rigid: return "rigid";
        case Family::Axial: return "axial";
        case Family::Radial: return "radial";
        case Family::Circumferential: return "circumferential";
        case Family::AxleBending: return "axle-bending";
        case Family::AxleTorsion: return "axle-torsion";
    }
    return "?";
}

Family parse_family(const std::string& s) {
    for (int c = 0; c <= kFamilyCodeMax; ++c)
        if (s == to_string(static_cast<Family>(c))) return static_cast<Family>(c);
    throw DataError("unknown mode family '" + s + "'");
}

const char* family_names(bool wheelset) {
    return wheelset ? "rigid,axial,radial,circumferential,axle-bending,axle-torsion" : "rigid,axial,radial,circumferential";
}

AxiModeLabeller::AxiModeLabeller(const mesh::SectionMesh& mesh, const io::SparseReal& M) : mesh_(mesh), M_(M) {
    const int n = mesh.num_nodes();
    // Lumped nodal masses (row sums of one component block) weight the band means.
    Eigen::VectorXd ones = Eigen::VectorXd::Zero(3 * n);
    for (int a = 0; a < n; ++a) ones[3 * a] = 1.0;
    const Eigen::VectorXd lumped = M * ones;
    lumped_.resize(n);
    for (int a = 0; a < n; ++a) lumped_[a] = lumped[3 * a];
    // A wheelset's nodal circles are wheel 1's (counted over its nodes only).
    counted_.assign(static_cast<size_t>(n), 1);
    if (mesh.is_wheelset()) {
        parts_ = std::make_unique<WheelsetParts>(wheelset_parts(mesh));
        for (int a = 0; a < n; ++a) counted_[a] = parts_->part[a] == 1;
    }
    double rmin = 1e300, rmax = -1e300;
    for (int a = 0; a < n; ++a)
        if (counted_[a]) rmin = std::min(rmin, mesh.nodes(a, 1)), rmax = std::max(rmax, mesh.nodes(a, 1));
    band_.assign(static_cast<size_t>(n), 0);
    for (int a = 0; a < n; ++a) {
        double t = (rmax > rmin) ? (mesh.nodes(a, 1) - rmin) / (rmax - rmin) : 0.0;
        band_[a] = std::min(kBands - 1, static_cast<int>(t * kBands));
    }
}

AxiModeLabeller::~AxiModeLabeller() = default;

ModeLabel AxiModeLabeller::operator()(const Eigen::VectorXd& x, double freq_hz, double rigid_hz, int h) const {
    const int n = mesh_.num_nodes();
    ModeLabel lab;
    // M = m_ab (x) I3, so the kinetic energy splits exactly by component.
    Eigen::VectorXd Mx = M_ * x;
    double e[3] = {0, 0, 0};
    for (int a = 0; a < n; ++a)
        for (int c = 0; c < 3; ++c) e[c] += x[3 * a + c] * Mx[3 * a + c];
    double et = e[0] + e[1] + e[2];
    if (et > 0) {
        lab.frac_r = e[0] / et;
        lab.frac_t = e[1] / et;
        lab.frac_z = e[2] / et;
    }
    int dom = 0;
    if (e[1] > e[dom]) dom = 1;
    if (e[2] > e[dom]) dom = 2;
    lab.family = std::abs(freq_hz) < rigid_hz ? Family::Rigid
                 : dom == 0                   ? Family::Radial
                 : dom == 1                   ? Family::Circumferential
                                              : Family::Axial;
    if (parts_) {
        const WheelsetShares ws = wheelset_shares(*parts_, mesh_, lumped_, x, h);
        lab.wheels = ws.wheels;
        lab.axle_share = ws.axle;
        lab.rigid_wheels = ws.rigid_wheels;
        lab.wheel_correlation = ws.correlation;
        const bool axle_driven = ws.axle >= kAxleShare || ws.rigid_wheels >= kRigidWheelShare;
        if (lab.family != Family::Rigid && axle_driven) {
            if (h == 1) lab.family = Family::AxleBending;
            if (h == 0 && lab.family == Family::Circumferential) lab.family = Family::AxleTorsion;
        }
    }
    std::vector<double> num(kBands, 0.0), den(kBands, 0.0);
    for (int a = 0; a < n; ++a) {
        if (!counted_[a]) continue;
        const int b = band_[a];
        const double w = lumped_[a];
        num[b] += w * x[3 * a + dom];
        den[b] += w;
    }
    std::vector<double> mean;
    double amax = 0;
    for (int b = 0; b < kBands; ++b)
        if (den[b] > 0) {
            mean.push_back(num[b] / den[b]);
            amax = std::max(amax, std::abs(mean.back()));
        }
    int sign = 0;
    for (double v : mean) {
        if (std::abs(v) < 0.1 * amax) continue;
        int s = v > 0 ? 1 : -1;
        if (sign != 0 && s != sign) ++lab.nc;
        sign = s;
    }
    return lab;
}

ModeLabel label_axi_mode(const mesh::SectionMesh& mesh, const io::SparseReal& M, const Eigen::VectorXd& x,
                         double freq_hz, double rigid_hz, int h) {
    return AxiModeLabeller(mesh, M)(x, freq_hz, rigid_hz, h);
}

void put_mode_table(io::MatFile& f, const std::vector<ModeTableRow>& rows) {
    std::vector<std::int64_t> h, nc, fam, mult;
    Eigen::MatrixXd freq(static_cast<Eigen::Index>(rows.size()), 1);
    for (size_t i = 0; i < rows.size(); ++i) {
        h.push_back(rows[i].h);
        nc.push_back(rows[i].label.nc);
        fam.push_back(static_cast<int>(rows[i].label.family));
        mult.push_back(rows[i].multiplicity);
        freq(static_cast<Eigen::Index>(i), 0) = rows[i].freq_hz;
    }
    f.set("h", io::IntArray::column(h));
    f.set("freq_hz", freq);
    f.set("nc", io::IntArray::column(nc));
    f.set("family", io::IntArray::column(fam));
    const bool wheelset = std::any_of(rows.begin(), rows.end(), [](const ModeTableRow& r) {
        return r.label.wheels != Wheels::None || static_cast<int>(r.label.family) > static_cast<int>(Family::Circumferential);
    });
    f.set("family_names", std::string(family_names(wheelset)));
    f.set("multiplicity", io::IntArray::column(mult));
    if (wheelset) {
        std::vector<std::int64_t> wh;
        for (const auto& r : rows) wh.push_back(static_cast<int>(r.label.wheels));
        f.set("wheels", io::IntArray::column(wh));
        f.set("wheels_names", std::string(kWheelsNames));
    }
}

}  // namespace ew::analysis
