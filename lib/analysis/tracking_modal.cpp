#include "analysis/tracking_modal.hpp"
#include "analysis/tracks.hpp"
#include "io/text.hpp"

#include "analysis/assignment.hpp"
#include "analysis/campbell_modal.hpp"
#include "analysis/mac.hpp"
#include "core/errors.hpp"
#include "core/parallel.hpp"
#include "core/progress.hpp"
#include "core/units.hpp"
#include "models/matrices_fe3d.hpp"

#include <boost/math/tools/minima.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>

namespace ew::analysis {
namespace {

using Cplx = std::complex<double>;
constexpr double kCluster = 1e-6;  // relative frequency gap of roots taken as one eigenspace

// Whether two roots of these families make no event: the rigid motions among themselves. The
// rigid motions of the free wheel are one eigenspace: at 0 in the fixed frame; in the rotating
// frame the lateral translations and the fixed frame's zero tilt sit at Omega, a defective root
// that the dense solver splits by round-off (~1e-5 relative). Which shapes of it come out, and
// in which order, is round-off: between two of them there is no order change or approach to
// locate, and a rigid root's pairing need not be sure (it can only be mistaken for another).
bool no_event_between(Family a, Family b) { return a == Family::Rigid && b == Family::Rigid; }

struct Root {
    double Omega = 0, kmh = 0;
    CampbellRoot c;  // labels and signed omega (vectors moved into z)
    Eigen::VectorXcd z;
    int block = -1;
    int campbell = -1;
    double f() const { return c.freq_hz(); }
    Family family() const { return c.label.family; }
};

struct Step {
    std::vector<Root> roots;
    std::vector<int> track;  // per root
};

using io::text::fmt;

class Tracker {
public:
    Tracker(const models::ModalMatrices& m, const CampbellResult& samples, const ModalTrackingOptions& o)
        : m_(m), samples_(samples), o_(o), solver_(m, o.fmax_hz, o.coupling_tol) {
        kmh_per_Omega_ = 0;
        for (size_t s = 0; s < samples.Omega.size(); ++s)
            if (samples.Omega[s] > 0) kmh_per_Omega_ = samples.speed_kmh[s] / samples.Omega[s];
    }

    ModalTracking run() {
        const int ns = static_cast<int>(samples_.Omega.size());
        if (ns == 0) return std::move(out_);
        // The campbell rows of each speed (roots are stored by speed).
        first_.assign(ns + 1, static_cast<int>(samples_.roots.size()));
        for (int k = static_cast<int>(samples_.roots.size()) - 1; k >= 0; --k) first_[samples_.roots[k].speed] = k;
        for (int s = ns - 1; s >= 0; --s) first_[s] = std::min(first_[s], first_[s + 1]);
        Step prev;
        prev.roots = sample(0);
        for (const Root& r : prev.roots) {
            prev.track.push_back(new_track());
            append(prev.track.back(), r, 1.0);
        }
        Progress steps("mactrack: speed steps", ns - 1);
        for (int s = 1; s < ns; ++s) {
            Step cur;
            cur.roots = sample(s);
            prev = advance(prev, std::move(cur), 0);
            if (progress_enabled())
                steps.note("(" + std::to_string(out_.refined_steps) + " refined, " + std::to_string(out_.solves) +
                           " extra solves)");
            steps.step();
        }
        steps.finish();
        Progress minima("mactrack: close approaches");
        find_minima();
        return std::move(out_);
    }

private:
    const models::ModalMatrices& m_;
    const CampbellResult& samples_;
    ModalTrackingOptions o_;
    ModalSpeedSolver solver_;
    double kmh_per_Omega_ = 0;
    std::vector<int> first_;
    ModalTracking out_;
    std::vector<std::vector<int>> track_blocks_;  // per track, per point: the root's block
    // Pairs of tracks that met exactly at the last speed: their roots one step before.
    std::map<std::pair<int, int>, std::pair<Root, Root>> pending_;

    double kmh(double Omega) const { return Omega * kmh_per_Omega_; }

    Root make_root(CampbellRoot&& c, double Omega, int campbell) const {
        Root r;
        r.Omega = Omega;
        r.kmh = kmh(Omega);
        r.z.resize(c.x.size());
        for (Eigen::Index j = 0; j < c.x.size(); ++j) r.z[j] = Cplx(c.x[j], c.xi.size() ? c.xi[j] : 0.0);
        r.block = solver_.block_of(r.z);
        r.campbell = campbell;
        c.x.resize(0);
        c.xi.resize(0);
        r.c = std::move(c);
        return r;
    }

    std::vector<Root> solve(double Omega, const std::vector<int>* blocks) {
        ++out_.solves;
        ModalSpeedPoint p = solver_.solve(0, Omega, true, blocks);
        std::vector<Root> roots;
        for (auto& c : p.roots) roots.push_back(make_root(std::move(c), Omega, -1));
        return roots;
    }

    // A sample's roots: the campbell result's, with their vectors when it kept them, else
    // the same solver's at that speed (the same roots in the same order).
    std::vector<Root> sample(int s) {
        const int a = first_[s], b = first_[s + 1];
        const double Omega = samples_.Omega[s];
        const bool stored = b > a && samples_.roots[a].x.size() == m_.size();
        std::vector<Root> roots;
        if (stored) {
            for (int k = a; k < b; ++k) {
                CampbellRoot c = samples_.roots[k];
                roots.push_back(make_root(std::move(c), Omega, k));
            }
            return roots;
        }
        ModalSpeedPoint p = presolved(s);
        if (static_cast<int>(p.roots.size()) != b - a)
            throw DataError("the campbell file's roots at " + fmt("%.6g", samples_.speed_kmh[s]) +
                            " km/h are not those of its modal matrices (made with another --fmax or --coupling-tol?)");
        for (size_t j = 0; j < p.roots.size(); ++j)
            roots.push_back(make_root(std::move(p.roots[j]), Omega, a + static_cast<int>(j)));
        return roots;
    }

    // Samples without stored vectors are solved again, kBatch speeds at a time in parallel
    // (each speed independent: the same roots whatever the thread count); only the batch is kept.
    static constexpr int kBatch = 32;
    std::vector<ModalSpeedPoint> batch_;
    int batch_first_ = -1;
    ModalSpeedPoint presolved(int s) {
        if (batch_first_ < 0 || s < batch_first_ || s >= batch_first_ + static_cast<int>(batch_.size())) {
            const int n = std::min(kBatch, static_cast<int>(samples_.Omega.size()) - s);
            batch_.assign(n, ModalSpeedPoint{});
            batch_first_ = s;
            parallel_for(n, o_.threads, [&](int k, int) { batch_[k] = solver_.solve(s + k, samples_.Omega[s + k], true); });
        }
        return std::move(batch_[s - batch_first_]);
    }

    int new_track() {
        out_.tracks.emplace_back();
        track_blocks_.emplace_back();
        return static_cast<int>(out_.tracks.size()) - 1;
    }

    ModalTrackPoint point(const Root& r, double mac_value) const {
        ModalTrackPoint p;
        p.speed_kmh = r.kmh;
        p.freq_hz = r.f();
        p.growth = r.c.omega.imag();
        p.h = r.c.h;
        p.direction = r.c.direction;
        p.nc = r.c.label.nc;
        p.family = r.c.label.family;
        p.mac = mac_value;
        p.campbell_root = r.campbell;
        return p;
    }

    void append(int t, const Root& r, double mac_value) {
        out_.tracks[t].points.push_back(point(r, mac_value));
        track_blocks_[t].push_back(r.block);
    }

    static double mac_of(const Root& a, const Root& b) {
        if (a.block != b.block) return 0.0;  // disjoint supports
        return mac(a.z, b.z);
    }

    // MAC of each previous root with each current one; within a cluster of (nearly)
    // degenerate previous roots, the MAC with the subspace they span (plus a small share of
    // the individual MAC, which only orders the cluster's members).
    Eigen::MatrixXd scores(const std::vector<Root>& P, const std::vector<Root>& C) const {
        const Eigen::Index np = static_cast<Eigen::Index>(P.size()), nc = static_cast<Eigen::Index>(C.size());
        Eigen::MatrixXd S = Eigen::MatrixXd::Zero(np, nc);
        for (Eigen::Index i = 0; i < np; ++i)
            for (Eigen::Index j = 0; j < nc; ++j) S(i, j) = mac_of(P[i], C[j]);
        std::vector<int> order(np);
        for (Eigen::Index i = 0; i < np; ++i) order[i] = static_cast<int>(i);
        std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
            if (P[a].block != P[b].block) return P[a].block < P[b].block;
            return P[a].f() < P[b].f();
        });
        for (size_t a = 0; a < order.size();) {
            size_t b = a + 1;
            while (b < order.size() && P[order[b]].block == P[order[a]].block &&
                   P[order[b]].f() - P[order[b - 1]].f() <= kCluster * std::max(P[order[b]].f(), 1.0))
                ++b;
            if (b - a >= 2) {
                Eigen::MatrixXcd Z(P[order[a]].z.size(), static_cast<Eigen::Index>(b - a));
                for (size_t k = a; k < b; ++k) Z.col(static_cast<Eigen::Index>(k - a)) = P[order[k]].z;
                Eigen::HouseholderQR<Eigen::MatrixXcd> qr(Z);
                const Eigen::MatrixXcd Q = qr.householderQ() * Eigen::MatrixXcd::Identity(Z.rows(), Z.cols());
                for (Eigen::Index j = 0; j < nc; ++j) {
                    if (C[j].block != P[order[a]].block) continue;
                    const double sub = (Q.adjoint() * C[j].z).squaredNorm() / C[j].z.squaredNorm();
                    for (size_t k = a; k < b; ++k) S(order[k], j) = sub * (1 - 1e-3) + 1e-3 * S(order[k], j);
                }
            }
            a = b;
        }
        return S;
    }

    // Roots of prev continued to cur (cur.Omega > prev.Omega); halves the interval while a
    // pairing is unsure. Appends cur's points to their tracks and returns cur with tracks.
    Step advance(const Step& prev, Step cur, int depth) {
        const Eigen::MatrixXd S = scores(prev.roots, cur.roots);
        // Roots enter and leave the band at its top, the zeros are one subspace, and a rigid
        // root makes no event with what it may be mistaken for: none needs a sure pairing.
        const double edge = 0.98 * o_.fmax_hz, zero = 1.0;
        const auto unsure_root = [&](const Root& r, double best_mac) {
            const double f = r.f();
            return f < edge && f > zero && !no_event_between(r.family(), r.family()) && best_mac < o_.mac_sure;
        };
        const double none = -1;  // the best MAC of a root with nothing to pair with
        bool unsure = false;
        for (Eigen::Index i = 0; i < S.rows() && !unsure; ++i)
            unsure = unsure_root(prev.roots[i], S.cols() ? S.row(i).maxCoeff() : none);
        for (Eigen::Index j = 0; j < S.cols() && !unsure; ++j)
            unsure = unsure_root(cur.roots[j], S.rows() ? S.col(j).maxCoeff() : none);
        const double Op = prev.roots.empty() ? 0 : prev.roots[0].Omega, Oc = cur.roots.empty() ? Op : cur.roots[0].Omega;
        if (unsure && kmh(Oc - Op) > 2 * o_.min_step_kmh) {
            if (depth == 0) ++out_.refined_steps;
            Step mid;
            mid.roots = solve(0.5 * (Op + Oc), nullptr);
            Step m = advance(prev, std::move(mid), depth + 1);
            return advance(m, std::move(cur), depth + 1);
        }
        if (unsure) ++out_.unsure_steps;
        // Roots of different blocks have disjoint supports (MAC 0): one assignment per block.
        std::map<int, std::pair<std::vector<int>, std::vector<int>>> by_block;
        for (size_t i = 0; i < prev.roots.size(); ++i) by_block[prev.roots[i].block].first.push_back(static_cast<int>(i));
        for (size_t j = 0; j < cur.roots.size(); ++j) by_block[cur.roots[j].block].second.push_back(static_cast<int>(j));
        std::vector<int> from(cur.roots.size(), -1);
        for (const auto& [blk, ij] : by_block) {
            const auto& [I, J] = ij;
            if (I.empty() || J.empty()) continue;
            Eigen::MatrixXd Sb(I.size(), J.size());
            for (size_t i = 0; i < I.size(); ++i)
                for (size_t j = 0; j < J.size(); ++j) Sb(i, j) = S(I[i], J[j]);
            const std::vector<int> a = max_assignment(Sb);
            for (size_t i = 0; i < a.size(); ++i)
                if (a[i] >= 0 && Sb(static_cast<Eigen::Index>(i), a[i]) >= o_.mac_min) from[J[a[i]]] = I[i];
        }
        // Two continued branches whose frequencies changed order within the step: an event.
        for (size_t j1 = 0; j1 < cur.roots.size(); ++j1)
            for (size_t j2 = j1 + 1; j2 < cur.roots.size(); ++j2) {
                const int i1 = from[j1], i2 = from[j2];
                if (i1 < 0 || i2 < 0) continue;
                if (no_event_between(prev.roots[i1].family(), prev.roots[i2].family())) continue;
                const double dp = prev.roots[i1].f() - prev.roots[i2].f(), dc = cur.roots[j1].f() - cur.roots[j2].f();
                const double fs = std::max({prev.roots[i1].f(), cur.roots[j1].f(), 1.0});
                const bool meet_p = std::abs(dp) <= kCluster * fs, meet_c = std::abs(dc) <= kCluster * fs;
                const int ta = prev.track[i1], tb = prev.track[i2];
                const std::pair<int, int> key{std::min(ta, tb), std::max(ta, tb)};
                if (!meet_p && meet_c && Oc > 0) {
                    // They meet at this very speed: the next step tells whether they cross.
                    pending_[key] = ta < tb ? std::make_pair(prev.roots[i1], prev.roots[i2])
                                            : std::make_pair(prev.roots[i2], prev.roots[i1]);
                    continue;
                }
                const Root* pa = &prev.roots[i1];
                const Root* pb = &prev.roots[i2];
                if (meet_p && !meet_c) {
                    // Leaving a meeting point: an event if the order before it has changed;
                    // else a degenerate pair splitting (the +-h pair leaving rest) or a touch.
                    auto it = pending_.find(key);
                    if (it == pending_.end()) continue;
                    const std::pair<Root, Root> before = std::move(it->second);
                    pending_.erase(it);
                    const Root& ba = ta < tb ? before.first : before.second;
                    const Root& bb = ta < tb ? before.second : before.first;
                    if ((ba.f() - bb.f()) * dc >= 0) continue;
                    if (order_change(ba, bb, cur.roots[j1], cur.roots[j2], ta, tb)) std::swap(from[j1], from[j2]);
                    continue;
                }
                if (meet_p || meet_c || dp * dc >= 0) continue;
                if (order_change(*pa, *pb, cur.roots[j1], cur.roots[j2], ta, tb)) std::swap(from[j1], from[j2]);
            }
        cur.track.assign(cur.roots.size(), -1);
        for (size_t j = 0; j < cur.roots.size(); ++j) {
            const int i = from[j];
            const int t = i >= 0 ? prev.track[i] : new_track();
            cur.track[j] = t;
            append(t, cur.roots[j], i >= 0 ? S(i, static_cast<Eigen::Index>(j)) : 1.0);
        }
        return cur;
    }

    // An event once: a veering spread over several refined steps is met again in each step
    // whose pairing by shape crosses it; the same two tracks at the same place are one event.
    void record(const ModalEvent& e) {
        for (const ModalEvent& o : out_.events) {
            const bool same_pair =
                (o.track_a == e.track_a && o.track_b == e.track_b) || (o.track_a == e.track_b && o.track_b == e.track_a);
            const double near = std::max({1e-3, 0.5 * o.zone_kmh, 0.5 * e.zone_kmh});
            if (same_pair && o.kind == e.kind && std::abs(o.speed_kmh - e.speed_kmh) <= near) return;
        }
        out_.events.push_back(e);
    }

    // The root of `roots` in `block` most like `ref`.
    static const Root* follow(const std::vector<Root>& roots, const Root& ref) {
        const Root* best = nullptr;
        double bm = -1;
        for (const Root& r : roots) {
            const double v = mac_of(ref, r);
            if (v > bm) {
                bm = v;
                best = &r;
            }
        }
        return best;
    }

    // |u_a^H P(Omega, omega) u_b| / (2 omega): with u_a, u_b the branches' shapes away from the
    // event (nearly the uncoupled ones) and P at the event, where their own terms are equal,
    // this is the off-diagonal term of the two-branch problem, half the gap it opens.
    // Also names the term that couples most: the gyroscopic 2 Omega omega G or the
    // stiffening Omega^2 Ks (their parts of the off-diagonal term).
    double coupling_hz(const Root& a, const Root& b, double Omega, double omega, std::string* by = nullptr) const {
        const Eigen::MatrixXd K0 = m_.K + (Omega * Omega) * m_.Ks;
        const Eigen::MatrixXcd P = (K0 - omega * omega * Eigen::MatrixXd::Identity(K0.rows(), K0.cols())).cast<Cplx>() -
                                   Cplx(0, 2 * Omega * omega) * m_.G.cast<Cplx>();
        const double scale = a.z.norm() * b.z.norm();
        const double pab = std::abs(a.z.dot(P * b.z)) / scale;
        if (by) {
            const double g = std::abs(a.z.dot(m_.G.cast<Cplx>() * b.z)) * 2 * Omega * omega / scale;
            const double k = std::abs(a.z.dot(m_.Ks.cast<Cplx>() * b.z)) * Omega * Omega / scale;
            *by = g >= k ? "G" : "Ks";
        }
        return omega > 0 ? units::rad_to_hz(pab / (2 * omega)) : 0.0;
    }

    // The two roots of `block` at Omega that lie most in span(Q), lower first.
    std::pair<Root, Root> pair_in(double Omega, int block, const Eigen::MatrixXcd& Q) {
        std::vector<int> blocks{block};
        std::vector<Root> roots = solve(Omega, &blocks);
        std::vector<std::pair<double, int>> w;
        for (size_t k = 0; k < roots.size(); ++k)
            w.push_back({-(Q.adjoint() * roots[k].z).squaredNorm(), static_cast<int>(k)});
        std::sort(w.begin(), w.end());
        if (w.size() < 2) throw NumericalError("mactrack: a branch of an event left the band during its location");
        Root a = roots[w[0].second], b = roots[w[1].second];
        if (a.f() > b.f()) std::swap(a, b);
        return {a, b};
    }

    static Eigen::MatrixXcd span(std::initializer_list<const Root*> roots) {
        Eigen::MatrixXcd Z((*roots.begin())->z.size(), static_cast<Eigen::Index>(roots.size()));
        Eigen::Index k = 0;
        for (const Root* r : roots) Z.col(k++) = r->z;
        Eigen::HouseholderQR<Eigen::MatrixXcd> qr(Z);
        return qr.householderQ() * Eigen::MatrixXcd::Identity(Z.rows(), Z.cols());
    }

    // Brent's precision (bits of the speed) that locates a minimum below `Omega` to min_step;
    // 26 is its limit (sqrt of the double precision).
    int brent_bits(double Omega) const {
        const double wmin = o_.min_step_kmh / kmh_per_Omega_;
        return std::clamp(static_cast<int>(std::ceil(-std::log2(wmin / std::max(Omega, wmin)))) + 1, 8, 26);
    }

    // The minimum of the gap of the two roots of `block` in span(Q) over [lo, hi] (Brent, to
    // the km/h of min_step): its speed, gap, and the pair there.
    struct Minimum {
        double Omega = 0, gap_hz = 0;
        Root lower, upper;
    };
    Minimum minimise_gap(double lo, double hi, int block, const Eigen::MatrixXcd& Q) {
        Minimum best;
        best.gap_hz = std::numeric_limits<double>::infinity();
        auto gap = [&](double Om) {
            auto [a, b] = pair_in(Om, block, Q);
            const double g = b.f() - a.f();
            if (g < best.gap_hz) best = {Om, g, a, b};
            return g;
        };
        const int bits = brent_bits(hi);
        std::uintmax_t iters = 200;
        boost::math::tools::brent_find_minima(gap, lo, hi, bits, iters);
        return best;
    }

    // How the two branches exchange their shapes about a located minimum: the pair followed
    // outwards from Omega* in doubling steps (each pair chosen in the span of the previous
    // one) until the shapes on the two sides have exchanged (MAC 0.99) or the speeds end.
    // Fills mac_keep, mac_exchange, zone_kmh (the interval over which the exchange reaches
    // 0.9) and coupling_hz from the shapes on the low side. slope: of the uncoupled branches'
    // difference [Hz per rad/s], 0 if unknown; the exchange takes about gap / slope, so the
    // steps start at a tenth of that rather than at min_step.
    void characterise(ModalEvent& e, const Minimum& at, int block, double slope) {
        const double wmin = o_.min_step_kmh / kmh_per_Omega_;
        const double first = samples_.Omega.front(), last = samples_.Omega.back();
        const double d0 = slope > 0 ? std::max(wmin, 0.1 * at.gap_hz / slope) : wmin;
        std::pair<Root, Root> left{at.lower, at.upper}, right{at.lower, at.upper};
        e.zone_kmh = 0;
        for (int k = 0; k < 60; ++k) {
            const double d = d0 * std::ldexp(1.0, k);
            const double Ol = std::max(at.Omega - d, first), Or = std::min(at.Omega + d, last);
            left = pair_in(Ol, block, span({&left.first, &left.second}));
            right = pair_in(Or, block, span({&right.first, &right.second}));
            const double ex = 0.5 * (mac_of(left.first, right.second) + mac_of(left.second, right.first));
            e.mac_exchange = ex;
            e.mac_keep = 0.5 * (mac_of(left.first, right.first) + mac_of(left.second, right.second));
            if (ex >= 0.9 && e.zone_kmh == 0) e.zone_kmh = kmh(Or - Ol);
            if (ex >= 0.99 || (Ol == first && Or == last)) break;
        }
        e.coupling_hz = coupling_hz(left.first, left.second, at.Omega, units::hz_to_rad(0.5 * (at.lower.f() + at.upper.f())),
                                    &e.coupled_by);
    }

    // pa, pb continue to ca, cb (by shape) and their frequencies changed order. Locates the
    // event, names it and says whether the tracks must follow the frequencies instead.
    bool order_change(const Root& pa, const Root& pb, const Root& ca, const Root& cb, int ta, int tb) {
        const bool a_lower = pa.f() < pb.f();
        const Root& lo_p = a_lower ? pa : pb;  // the lower branch before the event
        const Root& hi_p = a_lower ? pb : pa;
        const Root& lo_c = a_lower ? ca : cb;  // where the lower one's shape went
        const Root& hi_c = a_lower ? cb : ca;
        ModalEvent e;
        e.track_a = a_lower ? ta : tb;
        e.track_b = a_lower ? tb : ta;
        e.a = point(lo_p, 1);
        e.b = point(hi_p, 1);
        e.mac_keep = std::min(mac_of(lo_p, lo_c), mac_of(hi_p, hi_c));
        e.mac_exchange = std::max(mac_of(lo_p, hi_c), mac_of(hi_p, lo_c));
        const double wmin = o_.min_step_kmh / kmh_per_Omega_;
        double lo = pa.Omega, hi = ca.Omega;
        bool swap = false;
        if (pa.block != pb.block) {
            // Roots of uncoupled blocks: bisection on the signed difference, each block
            // solved alone and each root followed by shape.
            e.symmetric = true;
            e.kind = "crossing";
            std::vector<int> blocks{pa.block, pb.block};
            Root ua = pa, ub = pb;
            double dlo = pa.f() - pb.f(), dhi = ca.f() - cb.f();
            while (hi - lo > wmin) {
                const double mid = 0.5 * (lo + hi);
                const std::vector<Root> roots = solve(mid, &blocks);
                const Root* ra = follow(roots, ua);
                const Root* rb = follow(roots, ub);
                if (!ra || !rb) break;
                const double d = ra->f() - rb->f();
                if ((d < 0) == (dlo < 0)) {
                    lo = mid;
                    dlo = d;
                    ua = *ra;
                    ub = *rb;
                } else {
                    hi = mid;
                    dhi = d;
                }
            }
            e.min_gap_hz = std::min(std::abs(dlo), std::abs(dhi));
            e.coupling_G = solver_.coupling_G(solver_.blocks()[pa.block], solver_.blocks()[pb.block]);
            e.coupling_Ks = solver_.coupling_Ks(solver_.blocks()[pa.block], solver_.blocks()[pb.block]);
        } else {
            // One block: the gap between the two roots that span the pair's subspace,
            // minimised (Brent) over the interval.
            const Minimum mn = minimise_gap(lo, hi, pa.block, span({&pa, &pb, &ca, &cb}));
            const double slope = std::abs((ca.f() - cb.f()) - (pa.f() - pb.f())) / (hi - lo);
            const int bits = brent_bits(hi);
            const double floor_hz = slope * std::max(wmin, std::ldexp(std::abs(mn.Omega), -bits));
            e.min_gap_hz = mn.gap_hz;
            characterise(e, mn, pa.block, slope);
            // An avoided crossing: a gap that the located interval cannot account for, and a
            // coupling that accounts for it (a two-branch gap is twice the coupling; one of
            // round-off with a gap is a mismatched pair of roots, not an interaction).
            if (e.min_gap_hz > 10 * floor_hz && 2 * e.coupling_hz >= 0.1 * e.min_gap_hz) {
                e.kind = "veering";
                swap = true;
            } else {
                // The tracks keep their shapes through a crossing (characterise measures the
                // branches ordered by frequency, which exchange there), and a crossing inside
                // one block is exact by symmetry when the branches do not couple (the +h and
                // -h waves of one harmonic): the coupling is round-off.
                e.kind = "crossing";
                std::swap(e.mac_keep, e.mac_exchange);
                e.zone_kmh = 0;
                e.symmetric = e.coupling_hz <= 1e-9 * std::max(pa.f(), pb.f());
            }
            e.speed_kmh = kmh(mn.Omega);
            e.width_kmh = o_.min_step_kmh;
            e.resolved = true;
            record(e);
            return swap;
        }
        const double omega = units::hz_to_rad(0.5 * (pa.f() + pb.f()));
        const double at = 0.5 * (lo + hi);
        e.coupling_hz = coupling_hz(lo_p, hi_p, at, omega, &e.coupled_by);  // across uncoupled blocks: their round-off
        e.speed_kmh = kmh(at);
        e.width_kmh = kmh(hi - lo);
        e.resolved = e.width_kmh <= o_.min_step_kmh * (1 + 1e-6);
        record(e);
        return swap;
    }

    // Close approaches that do not change the order (wide veerings, near misses): local
    // minima of the gap between two tracks of one block, below gap_rel of the frequency,
    // located by Brent between the neighbouring points.
    void find_minima() {
        const int nt = static_cast<int>(out_.tracks.size()), ns = static_cast<int>(samples_.Omega.size());
        // Each track's point at each sample speed (refinement points are between samples).
        std::vector<std::vector<int>> at(nt, std::vector<int>(ns, -1));
        for (int t = 0; t < nt; ++t)
            for (size_t k = 0; k < out_.tracks[t].points.size(); ++k) {
                const int root = out_.tracks[t].points[k].campbell_root;
                if (root >= 0) at[t][samples_.roots[root].speed] = static_cast<int>(k);
            }
        for (int a = 0; a < nt; ++a)
            for (int b = a + 1; b < nt; ++b) {
                const auto& A = out_.tracks[a].points;
                const auto& B = out_.tracks[b].points;
                for (int s = 1; s + 1 < ns; ++s) {
                    const int k0 = at[a][s - 1], k1 = at[a][s], k2 = at[a][s + 1];
                    const int q0 = at[b][s - 1], q1 = at[b][s], q2 = at[b][s + 1];
                    if (k0 < 0 || k1 < 0 || k2 < 0 || q0 < 0 || q1 < 0 || q2 < 0) continue;
                    const int blk = track_blocks_[a][k1];
                    if (blk != track_blocks_[b][q1] || track_blocks_[a][k0] != blk || track_blocks_[b][q0] != blk ||
                        track_blocks_[a][k2] != blk || track_blocks_[b][q2] != blk)
                        continue;
                    const double g0 = A[k0].freq_hz - B[q0].freq_hz, g1 = A[k1].freq_hz - B[q1].freq_hz,
                                 g2 = A[k2].freq_hz - B[q2].freq_hz;
                    if (g0 * g1 <= 0 || g1 * g2 <= 0) continue;  // order changes are handled as they happen
                    if (!(std::abs(g1) < std::abs(g0) && std::abs(g1) <= std::abs(g2))) continue;
                    if (std::abs(g1) > o_.gap_rel * std::max(A[k1].freq_hz, B[q1].freq_hz)) continue;
                    if (A[k1].freq_hz < 1.0 || B[q1].freq_hz < 1.0) continue;
                    if (no_event_between(A[k1].family, B[q1].family)) continue;
                    approach(a, b, A[k0], B[q0], A[k2], B[q2], blk);
                }
            }
    }

    // The root of a fresh solve at `Omega` (block `block`) with this frequency.
    const Root* find_root(const std::vector<Root>& roots, double freq_hz) const {
        const Root* best = nullptr;
        for (const Root& r : roots)
            if (!best || std::abs(r.f() - freq_hz) < std::abs(best->f() - freq_hz)) best = &r;
        return best;
    }

    void approach(int ta, int tb, const ModalTrackPoint& a0, const ModalTrackPoint& b0, const ModalTrackPoint& a2,
                  const ModalTrackPoint& b2, int block) {
        const double O0 = a0.speed_kmh / kmh_per_Omega_, O2 = a2.speed_kmh / kmh_per_Omega_;
        std::vector<int> blocks{block};
        const std::vector<Root> r0 = solve(O0, &blocks), r2 = solve(O2, &blocks);
        const Root* pa = find_root(r0, a0.freq_hz);
        const Root* pb = find_root(r0, b0.freq_hz);
        const Root* ca = find_root(r2, a2.freq_hz);
        const Root* cb = find_root(r2, b2.freq_hz);
        if (!pa || !pb || !ca || !cb || pa == pb || ca == cb) return;
        const Minimum mn = minimise_gap(O0, O2, block, span({pa, pb, ca, cb}));
        const bool a_lower = pa->f() < pb->f();
        ModalEvent e;
        e.track_a = a_lower ? ta : tb;
        e.track_b = a_lower ? tb : ta;
        e.a = a_lower ? a0 : b0;
        e.b = a_lower ? b0 : a0;
        e.min_gap_hz = mn.gap_hz;
        // The gap away from the minimum, sqrt(gap^2 + (slope d)^2), gives the slope.
        const double g2 = std::abs(a2.freq_hz - b2.freq_hz), d2 = std::abs(O2 - mn.Omega);
        const double slope = d2 > 0 && g2 > mn.gap_hz ? std::sqrt(g2 * g2 - mn.gap_hz * mn.gap_hz) / d2 : 0.0;
        characterise(e, mn, block, slope);
        e.kind = e.mac_exchange > 0.5 && 2 * e.coupling_hz >= 0.1 * e.min_gap_hz ? "veering" : "approach";
        e.speed_kmh = kmh(mn.Omega);
        e.width_kmh = o_.min_step_kmh;
        e.resolved = true;
        record(e);
    }
};

}  // namespace

ModalTracking track_modal(const models::ModalMatrices& m, const CampbellResult& samples,
                          const ModalTrackingOptions& options) {
    for (size_t s = 1; s < samples.Omega.size(); ++s)
        if (!(samples.Omega[s] > samples.Omega[s - 1]))
            throw UsageError("mactrack needs increasing speeds (campbell --speed A:B:STEP with A < B)");
    // A rotating-frame diagram is refined in the rotating frame: the same matrices
    // campbell --frame rotating solved (the tracker's G and Ks are then C and Kg - Mj).
    const bool rotating = samples.frame == Frame::Rotating;
    models::require_frame(m.asymmetry, rotating ? "rotating" : "fixed", "mactrack");
    const models::ModalMatrices rm = rotating ? modal_rotating_frame(m) : models::ModalMatrices();
    Tracker t(rotating ? rm : m, samples, options);
    ModalTracking out = t.run();
    std::stable_sort(out.events.begin(), out.events.end(),
                     [](const ModalEvent& a, const ModalEvent& b) { return a.speed_kmh < b.speed_kmh; });
    return out;
}

std::string modal_tracks_tsv(const ModalTracking& t) {
    std::ostringstream s;
    s << "track\tspeed_kmh\tfreq_hz\th\tdirection\tmac\tnc\tfamily\trefined\n";
    for (size_t k = 0; k < t.tracks.size(); ++k)
        for (const auto& p : t.tracks[k].points)
            s << k + 1 << '\t' << fmt("%.9g", p.speed_kmh) << '\t' << fmt("%.6f", p.freq_hz) << '\t' << p.h << '\t'
              << direction_name(p.direction) << '\t' << fmt("%.6f", p.mac) << '\t' << p.nc << '\t' << to_string(p.family)
              << '\t' << (p.campbell_root < 0 ? "yes" : "no") << '\n';
    return s.str();
}

std::string modal_events_tsv(const ModalTracking& t) {
    std::ostringstream s;
    s << "track_a\ttrack_b\tkind\tspeed_kmh\twidth_kmh\tmin_gap_hz\th_a\tdirection_a\tnc_a\tfamily_a\th_b\tdirection_b\tnc_b"
         "\tfamily_b\tmac_keep\tmac_exchange\tzone_kmh\tcoupling_hz\tcoupling_G\tcoupling_Ks\tsymmetric\tresolved\tcoupled_"
         "by\n";
    for (const auto& e : t.events)
        s << e.track_a + 1 << '\t' << e.track_b + 1 << '\t' << e.kind << '\t' << fmt("%.9f", e.speed_kmh) << '\t'
          << fmt("%.2e", e.width_kmh) << '\t' << fmt("%.6e", e.min_gap_hz) << '\t' << e.a.h << '\t'
          << direction_name(e.a.direction) << '\t' << e.a.nc << '\t' << to_string(e.a.family) << '\t' << e.b.h << '\t'
          << direction_name(e.b.direction) << '\t' << e.b.nc << '\t' << to_string(e.b.family) << '\t'
          << fmt("%.6f", e.mac_keep) << '\t' << fmt("%.6f", e.mac_exchange) << '\t' << fmt("%.3e", e.zone_kmh) << '\t'
          << fmt("%.3e", e.coupling_hz) << '\t' << fmt("%.3e", e.coupling_G) << '\t' << fmt("%.3e", e.coupling_Ks) << '\t'
          << (e.symmetric ? "yes" : "no") << '\t' << (e.resolved ? "yes" : "no") << '\t' << e.coupled_by << '\n';
    return s.str();
}

void put_modal_tracking(io::MatFile& f, const ModalTracking& t, const CampbellResult& samples) {
    TracksTable table;
    for (const auto& track : t.tracks) {
        std::vector<TracksPoint>& points = table.tracks.emplace_back();
        for (const auto& p : track.points)
            points.push_back({p.campbell_root, p.h, p.direction, p.speed_kmh, p.freq_hz, p.mac});
    }
    std::vector<std::int64_t> sym;
    std::vector<double> ec;
    for (const auto& e : t.events) {
        table.events.push_back({e.track_a, e.track_b, e.speed_kmh, e.min_gap_hz, e.kind});
        sym.push_back(e.symmetric ? 1 : 0);
        ec.push_back(e.coupling_hz);
    }
    put_tracks(f, table, samples.roots.size());
    f.set("event_coupling_hz",
          Eigen::MatrixXd(Eigen::Map<const Eigen::MatrixXd>(ec.data(), static_cast<Eigen::Index>(ec.size()), 1)));
    f.set("event_symmetric", io::IntArray::column(sym));
}

}  // namespace ew::analysis
