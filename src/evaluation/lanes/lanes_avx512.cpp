// The lane kernel for AVX-512F: eight lanes; compiled with its own instruction-set flags (CMakeLists.txt).
#define OCP_LANE_NS avx512
#define OCP_LANES 8
#include "lane_kernel.inc"
