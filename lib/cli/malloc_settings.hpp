// glibc's malloc raises its mmap threshold, by default, to the size of the largest block it
// has freed (up to 32 MB): blocks below that then come from its heap, and freed, stay
// resident there. A tool run frees copies of its matrices (the container read, the shifted
// matrix after its factorisation), and that memory stayed counted in the process (and in a
// forked Sturm count's shared pages): 25 % of the tree's peak for modes at 35,280 DOF, where
// the --max-memory estimate, which counts a freed buffer as gone, could not bound it
// (docs/memory-limits.md, "The process tree"). A fixed threshold keeps every block of 1 MiB
// or more in its own mapping, returned to the system when freed. Set by `modes` only: in
// campbell, whose vectors and blocks of 1-32 MiB are made and freed at every step, each then
// a fresh mapping, it cost 29 % of the wall time at 136,620 DOF (bench/RESULTS-memory.md).
#pragma once

namespace ew::cli {

void return_freed_blocks_at_once();

}  // namespace ew::cli
