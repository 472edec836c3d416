// Large matrices (a 3-D basis or 3-D matrices: 0.2-0.4 GB) are read, copied and written
// several times in a tool run. With 4 KB pages every fresh buffer costs a page fault per
// 4 KB, and on virtual machines that was most of a tool's time (matinfo of a 0.33 GB file:
// 5.0 s with 4 KB pages, 1.0 s with transparent huge pages; campbell on a 200-mode Model 2
// basis about halved). glibc backs its large allocations with huge pages under the tunable
// glibc.malloc.hugetlb=1, which it reads only when a program starts: so every tool starts
// itself once more with it set. Output does not depend on it. EW_HUGE_PAGES=0 turns it off
// (e.g. under a debugger or a sanitizer).
#pragma once

namespace ew::cli {

// Returns only if no restart is needed or possible (then the run goes on with 4 KB pages).
void restart_with_huge_pages(char** argv);

}  // namespace ew::cli
