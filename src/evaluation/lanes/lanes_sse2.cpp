// The lane kernel for x86-64 baseline: two lanes of SSE2; compiled with its own instruction-set flags (CMakeLists.txt).
#define OCP_LANE_NS sse2
#define OCP_LANES 2
#include "lane_kernel.inc"
