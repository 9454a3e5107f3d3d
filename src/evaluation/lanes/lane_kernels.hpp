#pragma once
// The lane kernels, one copy per instruction set (lanes_sse2.cpp, lanes_avx2.cpp, lanes_avx512.cpp);
// batch_kernel.cpp picks one at run time from what the processor supports.
#include "lane_problem.hpp"

#define OCP_DECLARE_LANE_KERNEL(ns)                                                                \
  namespace ocp_group::lanes::ns {                                                                 \
  int lane_count();                                                                                \
  long workspace_doubles(const LaneProblem& p);                                                    \
  void evaluate(const LaneProblem& p, LaneFeed& feed, double* work);                               \
  void sincos(const double* x, double* s, double* c, int count);                                   \
  }

OCP_DECLARE_LANE_KERNEL(sse2)
OCP_DECLARE_LANE_KERNEL(avx2)
OCP_DECLARE_LANE_KERNEL(avx512)
#undef OCP_DECLARE_LANE_KERNEL
