// One coupled run of rollnoise: the wheel's radiation and the bands of an interaction run,
// the checks that the wheel and the track given are the ones the interaction used, the
// levels, and the tables and container variables rollnoise writes (docs/rolling-noise.md).
#pragma once
#include "core/memory_budget.hpp"
#include "io/matfile.hpp"
#include "noise/rolling_noise.hpp"
#include "noise/rollnoise_container.hpp"
#include "noise/wheel_radiation.hpp"
#include "response/contact_receptances.hpp"

#include <string>
#include <vector>

namespace ew::noise {

class WheelBem;

struct RollNoiseRun {
    BandNoise b;
    BandLevels levels;
    WheelRadiator::Result wheel;
    // The wheel's and the rail's displacement at the contact recomputed here against the
    // interaction's (largest relative difference of the columns).
    double wheel_check = 0, rail_check = 0;
};

// `what` names the run's grid in messages ("the rotating wheel's grid").
RollNoiseRun rollnoise_run(const InteractionRun& r, const WheelRadiator& wheel, const response::TrackAtContact& track,
                           const InteractionInput& in, const TrackInput& t, const Eigen::VectorXd& bands,
                           const NoiseGeometry& g, const std::string& what, const WheelBem* bem);

// DataError naming the wheel's (or the track's) source when its check is not below `tol`:
// with another wheel or track the powers would belong to another system.
void check_against_interaction(const RollNoiseRun& r, const std::string& wheel_source, const std::string& track_source,
                               double tol = 1e-6);

// The memory of a run before it is made: the wheel's matrices' copy, and per frequency of
// each run the wheel's powers and contact displacements per harmonic (the K_<h> of the
// axi-matrices container) and the bands' densities.
std::vector<MemoryItem> rollnoise_memory(const io::MatFile& axi_matrices, const InteractionInput& in);

// --totals: a header and one row of A-weighted totals (with the wheel at rest's when `rest`).
std::string totals_table(double speed_kmh, const Eigen::VectorXd& bands, const RollNoiseRun& rot, const RollNoiseRun* rest);
// --tsv: a header and one row per band.
std::string band_table(const Eigen::VectorXd& bands, const RollNoiseRun& rot, const RollNoiseRun* rest);

// The run's variables of the rollnoise container, their names ending in `suffix` ("" or "_static").
void put_run(io::MatFile& out, const RollNoiseRun& r, const Eigen::VectorXd& bands, const WheelRadiator& wheel,
             const std::string& suffix);

}  // namespace ew::noise
