#include "response/receptance.hpp"

#include "core/errors.hpp"
#include "core/units.hpp"
#include "io/text.hpp"

#include <cmath>
#include <sstream>

namespace ew::response {

const char* const kTermNames[9] = {"rr", "rt", "rz", "tr", "tt", "tz", "zr", "zt", "zz"};

const char* to_string(Quantity q) {
    switch (q) {
        case Quantity::Receptance: return "receptance";
        case Quantity::Mobility: return "mobility";
        case Quantity::Accelerance: return "accelerance";
    }
    return "";
}

const char* unit_of(Quantity q) {
    switch (q) {
        case Quantity::Receptance: return "m/N";
        case Quantity::Mobility: return "m/s/N";
        case Quantity::Accelerance: return "m/s^2/N";
    }
    return "";
}

Quantity parse_quantity(const std::string& s) {
    for (Quantity q : {Quantity::Receptance, Quantity::Mobility, Quantity::Accelerance})
        if (s == to_string(q)) return q;
    throw UsageError("--quantity '" + s + "': expected receptance, mobility or accelerance");
}

Eigen::MatrixXcd quantity_values(const FrfResult& r) {
    Eigen::MatrixXcd Q = r.H;
    for (Eigen::Index k = 0; k < Q.rows(); ++k) {
        const double w = units::hz_to_rad(r.freq_hz(k));
        if (r.quantity == Quantity::Mobility) Q.row(k) *= std::complex<double>(0, w);
        if (r.quantity == Quantity::Accelerance) Q.row(k) *= -w * w;
    }
    return Q;
}

void put_term_header(std::ostream& o) {
    for (const char* t : kTermNames) o << '\t' << t << "_mag\t" << t << "_phase_deg\t" << t << "_re\t" << t << "_im";
}

void put_term_cells(std::ostream& o, const Eigen::MatrixXcd& Q, Eigen::Index k) {
    for (int j = 0; j < 9; ++j) {
        const std::complex<double> v = Q(k, j);
        double ph = std::arg(v) * 180.0 / M_PI;
        if (ph <= -180.0) ph += 360.0;
        o << '\t' << io::text::fmt("%.9e", std::abs(v)) << '\t' << io::text::fmt("%.6f", ph) << '\t'
          << io::text::fmt("%.9e", v.real()) << '\t' << io::text::fmt("%.9e", v.imag());
    }
}

std::string frf_tsv(const FrfResult& r) {
    const Eigen::MatrixXcd Q = quantity_values(r);
    std::ostringstream o;
    o << "freq_hz";
    put_term_header(o);
    o << '\n';
    for (Eigen::Index k = 0; k < Q.rows(); ++k) {
        o << io::text::fmt("%.10g", r.freq_hz(k));
        put_term_cells(o, Q, k);
        o << '\n';
    }
    return o.str();
}

namespace {

void put_point(io::MatFile& f, const std::string& prefix, const mesh::FixedPoint& p) {
    Eigen::MatrixXd zrt(1, 3);
    zrt << p.z, p.r, p.theta;
    f.set(prefix + "_zrt", zrt);
    std::vector<std::int64_t> nodes;
    Eigen::VectorXd w(static_cast<Eigen::Index>(p.weights.size()));
    for (size_t k = 0; k < p.nodes.size(); ++k) {
        nodes.push_back(p.nodes[k] + 1);
        w(static_cast<Eigen::Index>(k)) = p.weights[k];
    }
    f.set(prefix + "_nodes", io::IntArray::column(nodes));
    f.set(prefix + "_weights", Eigen::MatrixXd(w));
}

}  // namespace

void put_frf(io::MatFile& f, const FrfResult& r) {
    const Eigen::MatrixXcd Q = quantity_values(r);
    f.set("model", r.model);
    f.set("method", r.method);
    f.set("damping", r.damping);
    f.set("quantity", std::string(to_string(r.quantity)));
    f.set("quantity_units", std::string(unit_of(r.quantity)));
    f.set("convention", std::string("force F exp(+i w t), H = u/F; directions cylindrical at each point: "
                                    "r radial, t tangential (+theta), z axial; columns = response then force direction"));
    std::string terms;
    for (const char* t : kTermNames) terms += (terms.empty() ? "" : " ") + std::string(t);
    f.set("terms", terms);
    f.set("speed_kmh", io::scalar_value(r.speed_kmh));
    f.set("Omega", io::scalar_value(r.Omega));
    f.set("freq_hz", Eigen::MatrixXd(r.freq_hz));
    f.set("H_re", Eigen::MatrixXd(Q.real()));
    f.set("H_im", Eigen::MatrixXd(Q.imag()));
    put_point(f, "point", r.response_point);
    put_point(f, "force_point", r.force_point);
    const auto R = static_cast<Eigen::Index>(r.resonances.size());
    Eigen::MatrixXd hz(R, 1), bw(R, 1);
    std::vector<std::int64_t> h, dir;
    for (Eigen::Index k = 0; k < R; ++k) {
        const Resonance& p = r.resonances[static_cast<size_t>(k)];
        hz(k) = p.freq_hz;
        bw(k) = p.bandwidth_hz;
        h.push_back(p.h);
        dir.push_back(p.direction);
    }
    f.set("poles_hz", hz);
    f.set("poles_bandwidth_hz", bw);
    f.set("poles_h", io::IntArray::column(h));
    f.set("poles_direction", io::IntArray::column(dir));
    f.set("basis_size", io::scalar_value(r.basis_size));
    if (!r.harmonics.empty())
        f.set("harmonics", io::IntArray::column(std::vector<std::int64_t>(r.harmonics.begin(), r.harmonics.end())));
}

}  // namespace ew::response
