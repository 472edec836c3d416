#include "analysis/quadrature_pairs.hpp"

#include "analysis/labels_fe3d.hpp"
#include "core/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace ew::analysis {

// Pairs every basis mode of h >= 1 with the mode of the same h, family and nc (of the two
// nearest in frequency, within 5 %) with which it makes a travelling wave: the labeller's
// sign share of phi_a + i phi_b above 0.9. Degenerate pairs always qualify (any orthonormal
// pair of a +-h eigenspace is in quadrature); so do the halves of a pair split by a small
// perturbation, whose standing shapes are still cos and sin of h theta.
models::ModalMatrices pair_quadrature_partners(models::ModalMatrices out, int threads) {
    const Fe3dModeLabeller labeller(out.mesh, out.material);
    const int k = static_cast<int>(out.modes.size());
    std::vector<std::vector<int>> candidates(k);
    for (int a = 0; a < k; ++a) {
        const models::ModalBasisMode& ma = out.modes[a];
        if (ma.h < 1) continue;
        std::vector<int> c;
        for (int b = a + 1; b < k; ++b) {
            const models::ModalBasisMode& mb = out.modes[b];
            if (mb.h == ma.h && mb.family == ma.family && mb.nc == ma.nc &&
                std::abs(mb.freq_hz - ma.freq_hz) <= 0.05 * std::max(ma.freq_hz, 1.0))
                c.push_back(b);
        }
        std::stable_sort(c.begin(), c.end(), [&](int x, int y) {
            return std::abs(out.modes[x].freq_hz - ma.freq_hz) < std::abs(out.modes[y].freq_hz - ma.freq_hz);
        });
        if (c.size() > 2) c.resize(2);
        candidates[a] = c;
    }
    // The labels of every candidate pair in parallel, then the pairing in mode order.
    std::vector<std::pair<int, int>> tasks;
    for (int a = 0; a < k; ++a)
        for (int b : candidates[a]) tasks.push_back({a, b});
    std::vector<int> signed_h(tasks.size(), 0);
    parallel_for(static_cast<int>(tasks.size()), threads, [&](int t, int) {
        const auto [a, b] = tasks[t];
        const Fe3dModeLabel l = labeller.label(out.Phi.col(a), out.Phi.col(b), std::max(out.modes[a].freq_hz, 1.0), 0.0);
        if (std::abs(l.h) == out.modes[a].h && l.sign_fraction > 0.9) signed_h[t] = l.h > 0 ? 1 : -1;
    });
    for (size_t t = 0; t < tasks.size(); ++t) {
        const auto [a, b] = tasks[t];
        if (signed_h[t] == 0 || out.modes[a].quadrature >= 0 || out.modes[b].quadrature >= 0) continue;
        out.modes[a].quadrature = b;
        out.modes[a].sense = signed_h[t];
        out.modes[b].quadrature = a;
        out.modes[b].sense = -signed_h[t];
    }
    return out;
}

}  // namespace ew::analysis
