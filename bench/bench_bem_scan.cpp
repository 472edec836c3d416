// The BEM's radiation efficiency of the wheel's own modes on a fine frequency scan, by three
// formulations without fictitious frequencies (CHIEF with 16 and 64 interior points,
// Burton-Miller) and, optionally, on a finer surface mesh: a feature that all of them show
// alike is the exterior field's, not the solver's (docs/radiation-bem.md, "The wheel").
// For each mode of harmonic H between MODE_FMIN and MODE_FMAX and each frequency of the scan
// (wheel_bem_grid over [F0, F1] with at least POINTS points), a TSV row of sigma per variant.
// Usage: bench_bem_scan AXI H F0 F1 POINTS [MODE_FMIN [MODE_FMAX [threads]]]
#include "io/matfile.hpp"
#include "io/mode_table.hpp"
#include "models/matrices_axi.hpp"
#include "noise/wheel_bem.hpp"
#include "noise/wheel_radiation.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <numbers>

using namespace ew;

int main(int argc, char** argv) {
    if (argc < 6) {
        std::fprintf(stderr, "usage: bench_bem_scan AXI H F0 F1 POINTS [MODE_FMIN [MODE_FMAX [threads]]]\n");
        return 2;
    }
    const int h = std::atoi(argv[2]), points = std::atoi(argv[5]);
    const double f0 = std::atof(argv[3]), f1 = std::atof(argv[4]);
    const double mode_fmin = argc > 6 ? std::atof(argv[6]) : 100, mode_fmax = argc > 7 ? std::atof(argv[7]) : 5000;
    const int threads = argc > 8 ? std::atoi(argv[8]) : 2;
    try {
        std::ifstream in(argv[1], std::ios::binary);
        if (!in) throw std::runtime_error(std::string("cannot open ") + argv[1]);
        const models::AxiMatrices m = models::get_axi_matrices(io::read_mat(in, argv[1]));
        noise::WheelRadiationSpec ws;
        ws.damping = response::make_damping("modal", "", "", "");
        ws.basis_fmax_hz = 2 * mode_fmax;
        ws.harmonics = {h};
        ws.threads = threads;
        const noise::WheelRadiator w(m, ws);
        const response::AxiHarmonic& s = w.systems()[0];
        // At least `points` frequencies: wheel_bem_grid takes 3 x per_band per octave.
        const int per_band = std::max(1, static_cast<int>(std::ceil((points - 1) / (3 * std::log2(f1 / f0)))));
        struct Variant {
            const char* name;
            radiation::Formulation formulation;
            int chief;
            double element;
        };
        const Variant variants[] = {{"chief16", radiation::Formulation::chief, 16, 0.02},
                                    {"chief64", radiation::Formulation::chief, 64, 0.02},
                                    {"burton_miller", radiation::Formulation::burton_miller, 16, 0.02},
                                    {"chief16_h/2", radiation::Formulation::chief, 16, 0.01}};
        std::vector<noise::WheelBem> bems;
        for (const Variant& v : variants) {
            noise::WheelBemSpec bs;
            bs.per_band = per_band, bs.formulation = v.formulation, bs.chief_count = v.chief;
            bs.element_max = v.element, bs.threads = threads;
            bems.emplace_back(m.mesh, w, f0, f1, bs);
        }
        // The h/2 variant: elements <= min(10 mm, wavelength/8) is not half of min(20 mm,
        // wavelength/8) above 2.1 kHz; its own rule is printed so that the reader knows.
        std::printf(
            "# harmonic %d, %ld frequencies %g..%g Hz; elements <= min(20 mm, wavelength/8), h/2: min(10 mm, "
            "wavelength/8)\n",
            h, static_cast<long>(bems[0].grid().size()), f0, f1);
        std::printf("h\tj\tfamily\tnc\tmode_hz\tf_hz");
        for (const Variant& v : variants) std::printf("\tsigma_%s", v.name);
        std::printf("\n");
        for (int j = 0; j < s.modes_in_basis; ++j) {
            const double fm = std::sqrt(std::max(s.w2(j), 0.0)) / (2 * std::numbers::pi);
            if (fm < mode_fmin || fm > mode_fmax) continue;
            for (Eigen::Index k = 0; k < bems[0].grid().size(); ++k) {
                const double f = bems[0].grid()(k);
                std::printf("%d\t%d\t%s\t%d\t%.1f\t%.1f", h, j, io::to_string(s.labels[static_cast<std::size_t>(j)].family),
                            s.labels[static_cast<std::size_t>(j)].nc, fm, f);
                for (const auto& b : bems) std::printf("\t%.4g", b.mode_sigma(0, j, f));
                std::printf("\n");
            }
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_bem_scan: %s\n", e.what());
        return 1;
    }
    return 0;
}
