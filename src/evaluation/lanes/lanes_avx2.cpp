// The lane kernel for AVX2 and FMA: four lanes; compiled with its own instruction-set flags (CMakeLists.txt).
#define OCP_LANE_NS avx2
#define OCP_LANES 4
#include "lane_kernel.inc"
