#ifndef RAILVBI_APPS_HUGE_PAGES_H_
#define RAILVBI_APPS_HUGE_PAGES_H_

namespace railvbi::app {

// Restarts the process (same program, same arguments, same pid) with glibc's malloc asking the
// kernel for transparent huge pages (GLIBC_TUNABLES=glibc.malloc.hugetlb=1; glibc >= 2.35), then
// returns there. Why: where the kernel's THP mode is `madvise` (the Debian default) every fresh
// 4 KiB page costs a fault, 8.5-8.8 us each on the virtual machines this was measured on, and
// the solvers touch 0.1-2 GB of fresh memory: the smoother spent 60% of its time there
// (docs/performance.md). Returns at once, without restarting, when GLIBC_TUNABLES already names
// glibc.malloc.hugetlb (a user's own choice: =0 opts out), in the restarted process (marked by
// RAILVBI_RESTARTED, whatever glibc made of the tunable), in a setuid or otherwise secure
// process, when the running executable is not this program (a launcher such as valgrind or
// the dynamic loader runs it), and when the restart fails. Call first in main, before the
// program's own threads, handlers or files exist.
void RestartWithTransparentHugePages(char** argv);

// Keeps the memory malloc gets for reuse within the process: blocks up to 32 MB (glibc's
// largest mmap threshold) come from its heap rather than from a fresh mmap each time, and
// freed memory is not handed back to the kernel. Why: the solvers allocate and free the same
// large blocks (the inner problems' stage matrices and factors) at every factorization, and each
// fresh block's pages fault and are zeroed again; kept, the smoother of the time (issue 11) on
// the default job took 0.30-0.37 s instead of 0.35-0.47 s (docs/performance.md).
// The cost: the process keeps its peak memory until it exits (a batch program's).
void KeepFreedMemoryForReuse();

}  // namespace railvbi::app

#endif  // RAILVBI_APPS_HUGE_PAGES_H_
