// The frequencies of a receptance: a logarithmic grid refined around every resonance, so
// that no peak of a lightly damped wheel (half-power bandwidths of 0.02 % of the frequency)
// falls between two points.
#pragma once
#include <vector>

namespace ew::response {

// A resonance in the band, from the eigen-solution at the speed of the receptance.
struct Resonance {
    double freq_hz = 0;       // > 0, in the fixed frame
    double bandwidth_hz = 0;  // half-power bandwidth from the damping (0 undamped)
    int h = 0;                // signed harmonic of the wave (Model 3: exact; Model 2: its dominant one)
    int direction = 0;        // +1 forward, -1 backward, 0 standing (h = 0)
    double eta = 0;           // effective loss factor bandwidth / freq
};

struct GridSpec {
    double f_lo = 10, f_hi = 5000;  // [Hz], 0 < f_lo < f_hi
    int per_decade = 200;           // points of the logarithmic grid per decade
    int per_bandwidth = 4;          // points per half-power bandwidth near a resonance
    double span_bandwidths = 8;     // refined over +- span half-power bandwidths
    int max_points = 500000;        // UsageError beyond (a runaway refinement)
};

// Sorted, distinct (relative spacing > 1e-12), f_lo and f_hi included. Around each
// resonance with a bandwidth: points at f_k + j b / per_bandwidth, |j| <= span *
// per_bandwidth (f_k itself included); an undamped resonance (bandwidth below 1e-6 of its
// frequency) adds no point (its value there is infinite). Throws UsageError beyond max_points.
std::vector<double> frequency_grid(const GridSpec& spec, const std::vector<Resonance>& resonances);

}  // namespace ew::response
