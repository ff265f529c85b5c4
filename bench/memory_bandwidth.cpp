// SPDX-License-Identifier: MIT
// The memory bandwidth one core sees, for the large-N floor in docs/performance.md: a plain
// read of one array (one stream) and b = c b + a over two (two read streams and one write
// stream, like the kick-drift), for arrays inside and beyond the caches (the read at 4–32 MiB
// finds the edge of the L3 cache this core gets: 8–16 MB here, session 16). Counted bytes are the
// ones the loop names (a write to a line just read needs no extra read).
#include <benchmark/benchmark.h>

#include <cstddef>
#include <numeric>
#include <vector>

static void BM_ReadOneStream(benchmark::State& b) {
    const auto n = static_cast<std::size_t>(b.range(0)) << 17;  // range(0) MiB of doubles
    std::vector<double> a(n, 1.0);
    for (auto _ : b) {
        // Eight partial sums, so that the adds do not form one dependent chain.
        double s[8] = {};
        for (std::size_t i = 0; i < n; i += 8)
            for (std::size_t k = 0; k < 8; ++k) s[k] += a[i + k];
        benchmark::DoNotOptimize(std::accumulate(s, s + 8, 0.0));
    }
    b.SetBytesProcessed(static_cast<std::int64_t>(b.iterations()) * static_cast<std::int64_t>(n * sizeof(double)));
}
BENCHMARK(BM_ReadOneStream)->Arg(4)->Arg(8)->Arg(16)->Arg(32)->Arg(64)->Arg(256)->Unit(benchmark::kMillisecond);

static void BM_ScaleAddTwoStreams(benchmark::State& b) {
    const auto n = static_cast<std::size_t>(b.range(0)) << 17;
    std::vector<double> a(n, 1.0), c(n, 2.0);
    for (auto _ : b) {
        for (std::size_t i = 0; i < n; ++i) c[i] = 0.999 * c[i] + a[i];
        benchmark::ClobberMemory();
    }
    b.SetBytesProcessed(static_cast<std::int64_t>(b.iterations()) * static_cast<std::int64_t>(3 * n * sizeof(double)));
}
BENCHMARK(BM_ScaleAddTwoStreams)->Arg(4)->Arg(16)->Arg(64)->Arg(256)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
