// The issue limit of this core for fused multiply-adds, the yardstick of the batch kernel:
// independent FMA chains on full vectors, thread CPU time, median of 5.
//   bench_fma_limit
// Prints FMA instructions and double-lane FMAs per nanosecond for AVX2 (4 lanes) and AVX-512 (8).
#include <fmt/core.h>

#include <immintrin.h>

#include "bench_common.hpp"

namespace {

constexpr long kIterations = 50'000'000;

// 12 independent chains: enough to cover the FMA latency (4 cycles) on two pipes.
__attribute__((target("avx2,fma"))) double fma_avx2() {
  __m256d a[12];
  for (int i = 0; i < 12; ++i) a[i] = _mm256_set1_pd(1.0 + i * 1e-3);
  const __m256d m = _mm256_set1_pd(0.999999), c = _mm256_set1_pd(1e-7);
  for (long n = 0; n < kIterations; ++n)
    for (int i = 0; i < 12; ++i) a[i] = _mm256_fmadd_pd(a[i], m, c);
  __m256d s = a[0];
  for (int i = 1; i < 12; ++i) s = _mm256_add_pd(s, a[i]);
  return _mm256_cvtsd_f64(s);
}

__attribute__((target("avx512f"))) double fma_avx512() {
  __m512d a[12];
  for (int i = 0; i < 12; ++i) a[i] = _mm512_set1_pd(1.0 + i * 1e-3);
  const __m512d m = _mm512_set1_pd(0.999999), c = _mm512_set1_pd(1e-7);
  for (long n = 0; n < kIterations; ++n)
    for (int i = 0; i < 12; ++i) a[i] = _mm512_fmadd_pd(a[i], m, c);
  __m512d s = a[0];
  for (int i = 1; i < 12; ++i) s = _mm512_add_pd(s, a[i]);
  double out[8];
  _mm512_storeu_pd(out, s);
  return out[0] + out[7];
}

void report(const char* name, int lanes, double (*probe)()) {
  double sink = 0.0;
  const double seconds = ocp_group::bench::median_cpu_seconds(5, [&] { sink += probe(); });
  const double per_ns = 12.0 * kIterations / seconds * 1e-9;
  fmt::print("| {} | {} | {:.2f} | {:.2f} |{}\n", name, lanes, per_ns, per_ns * lanes, sink == 0.0 ? " !" : "");
}

}  // namespace

int main() {
  fmt::print("| instruction set | lanes | FMA instructions/ns | lane FMAs/ns |\n|---|---|---|---|\n");
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) report("AVX2", 4, fma_avx2);
  if (__builtin_cpu_supports("avx512f")) report("AVX-512", 8, fma_avx512);
  return 0;
}
