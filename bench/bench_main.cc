// The benchmarks' main: Google Benchmark's, in a process that runs as `railvbi` does (with
// transparent huge pages for malloc and its freed memory kept, apps/huge_pages.h), so that the
// figures are the program's.

#include <benchmark/benchmark.h>

#include "huge_pages.h"

int main(int argc, char** argv) {
  railvbi::app::RestartWithTransparentHugePages(argv);
  railvbi::app::KeepFreedMemoryForReuse();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
