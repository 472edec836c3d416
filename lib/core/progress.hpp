// Progress of long runs on stderr, for a person watching a terminal.
//
//   ew::Progress p("campbell: speeds", speeds.size());
//   for (...) { ...; p.step(); }
//
// Off unless the process switched it on (the cli driver does when stderr is a terminal and
// -q is not given): then the constructor reads one flag and step() is one predictable
// branch, so library code can carry a Progress in any loop at no cost. It never touches
// stdout nor anything the computation reads, so results are the same with or without it.
//
// When on: step() is thread-safe (an atomic counter); the line is redrawn with '\r' at most
// ~10 times a second, by whichever thread finds it due, and by a ticker thread every
// quarter second while nothing else does (a stage with no steps, e.g. a factorisation,
// still shows its clock running). Bars alive at once (a sweep whose
// every step runs an inner solver) share one line, outer first. The line is cleared when
// the last bar ends; progress_interrupt() gives the line up to other output.
#pragma once
#include <atomic>
#include <chrono>
#include <mutex>
#include <string>

namespace ew {

// Process-wide switch; off by default (tests, library users, pipes).
void set_progress_enabled(bool on);
bool progress_enabled();

// Before anything else is written to the terminal (a diagnostic, an error, data when stdout
// is the same terminal): clears the progress line and, if progress was drawn since the last
// line ended, ends it with '\n', so that the text starts a line of its own in a transcript
// of the terminal too (script(1), CI logs), not after the overwritten progress text. On the
// screen that costs one blank line. Bars still running redraw below at their next step.
void progress_interrupt();

class Progress {
public:
    // `total` = number of steps expected; 0 when unknown (the count alone is shown).
    // Draws the label at once (a stage that has no steps, e.g. a factorisation, is seen).
    explicit Progress(std::string label, long total = 0);
    ~Progress();
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;

    void step(long n = 1) {
        if (!on_) return;
        const long before = done_.fetch_add(n, std::memory_order_relaxed);
        tick(before < total_ && before + n >= total_);  // the last step is always shown
    }
    // Text shown after the count, e.g. "converged 12/40" (replaces the previous one).
    void note(const std::string& text);
    // Ends the bar before its destructor (consecutive stages in one scope).
    void finish();

    // The part of the line this bar contributes: "label: done/total (pct%) note".
    std::string text() const;
    std::chrono::steady_clock::time_point started() const { return start_; }

private:
    void tick(bool force);
    bool on_;
    bool registered_ = false;
    std::string label_;
    long total_;
    std::atomic<long> done_{0};
    mutable std::mutex note_mutex_;
    std::string note_;
    std::chrono::steady_clock::time_point start_;
};

}  // namespace ew
