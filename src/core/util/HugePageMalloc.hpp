#pragma once
// Large buffers on transparent huge pages. A full-size CT (512 x 512 x 400 voxels) and what is
// derived from it for the GPU take a few GiB, first touched page by page: with 4 KiB pages that is
// over a million page faults, which cost more than the decoding and the filtering together on the
// virtual machines we measure on (docs/BENCHMARKS.md, "Loading a full-size CT"). glibc's malloc
// asks for huge pages when started with the tunable glibc.malloc.hugetlb=1, which it reads only at
// process start, so each program calls this first thing in main(): it re-executes the program once
// with the tunable added to GLIBC_TUNABLES, unless it is there already, the kernel has huge pages
// off, or VESALIUS_NO_HUGE_PAGES is set. Nothing else changes: same arguments, same environment
// otherwise, children inherit it. When the re-execution fails the program simply goes on.

namespace ves {

void reexecWithHugePageMalloc(char** argv);

} // namespace ves
