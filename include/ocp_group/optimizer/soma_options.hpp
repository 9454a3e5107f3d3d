#pragma once
// Settings of the modified SOMA (SPEC §5). Defaults are the paper's.
#include <cstdint>
#include <limits>
#include <string>

namespace ocp_group {

struct SomaOptions {
  int population = 32;         // H
  int generations = 256;       // G (the paper's P)
  double path_length = 8.0;    // P_length
  double step = 0.22;          // δ
  double prt = 0.33;           // P_rt
  double alpha = 0.3;          // decay of the historical vector
  double beta = 0.2;           // pull towards the best of K+1 random individuals; 0 = classical SOMA
  int tournament = 7;          // K
  std::uint64_t seed = 1;
  int threads = 0;             // 0: the machine's hardware threads
  long long max_evaluations = 0;   // 0: no budget beyond the generations
  double target_value = -std::numeric_limits<double>::infinity();  // stop once best ≤ this
  int stall_generations = 0;   // 0: off; else stop after this many generations without improvement
  // Our extension, off by default (0) so that the default is the paper's algorithm: after this many
  // generations without improvement of the best by more than 1e-9 (relative), every individual but
  // the best is drawn anew and the historical vectors are cleared, so a collapsed population can
  // explore again within the same budget.
  int restart_generations = 0;
  // Individuals whose walks go in one task: step k of each is evaluated as one batch (SIMD lanes).
  // 0: the population split evenly over the threads. Results do not depend on it.
  int batch = 0;

  // Walk steps per individual and generation: #{k ≥ 1 : kδ < P_length}.
  int steps_per_walk() const;
  // H + G·H·n_s: the evaluations of a run that is not stopped early.
  long long planned_evaluations() const;
  int resolved_threads() const;
  int resolved_batch() const;
  // False with a message naming every bad value.
  bool IsValid(std::string* why) const;
};

}  // namespace ocp_group
