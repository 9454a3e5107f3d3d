// The NLP transcription's kernels on one problem: values with the Jacobian, and the Lagrangian
// Hessian, at a geometric start's point (keep_right), one thread, CPU time, median of the repeats.
//   bench_transcription PROBLEM.yaml [intervals=47] [soft|hard] [repeats=21]
// A screening solve of an 8-robot layout evaluates both once an iteration (47 intervals is its grid).
#include <fmt/core.h>

#include <string>

#include "bench_common.hpp"
#include "ocp_group/problem/problem_loader.hpp"
#include "ocp_group/refinement/geometric_starts.hpp"
#include "ocp_group/refinement/nlp_solver.hpp"
#include "ocp_group/refinement/transcription.hpp"

int main(int argc, char** argv) {
  using namespace ocp_group;
  if (argc < 2) {
    fmt::print(stderr, "usage: bench_transcription PROBLEM.yaml [intervals] [soft|hard] [repeats]\n");
    return 2;
  }
  const Problem p = load_problem(argv[1]);
  TranscriptionSettings ts = p.refine.transcription;
  ts.intervals = argc > 2 ? std::stoi(argv[2]) : 47;
  ts.mode = argc > 3 && std::string(argv[3]) == "hard" ? ConstraintMode::kHard : ConstraintMode::kSoft;
  const int repeats = argc > 4 ? std::stoi(argv[4]) : 21;

  const double t_guess = p.direct.t_plus;
  const std::vector<StartGuess> starts = straight_line_candidates(p, t_guess);
  const StartGuess& start = starts.back();  // keep_right
  ShootingTranscription tr(p, ts);
  const Eigen::VectorXd z = guess_from_trajectory(tr, start.trajectory);
  tr.couple_only_near(z, 2.0 * p.group.min_distance());  // as the refinement's solves do
  const Eigen::VectorXd lambda = Eigen::VectorXd::Constant(tr.constraint_count(), 0.3);

  double objective = 0.0;
  Eigen::VectorXd gradient, g;
  std::vector<double> jacobian, hessian;
  const double values_s =
      bench::median_cpu_seconds(repeats, [&] { tr.evaluate(z, &objective, &gradient, &g, &jacobian); });
  const double hessian_s = bench::median_cpu_seconds(repeats, [&] { tr.hessian(z, 0.7, lambda.data(), hessian); });
  double checksum = 0.0;
  for (double v : hessian) checksum += v;
  fmt::print("{} robots, {} intervals, {}: values+Jacobian {:.3f} ms, Hessian {:.3f} ms ({} entries, sum {:.12g})\n",
             p.group.robot_count(), ts.intervals, ts.mode == ConstraintMode::kHard ? "hard" : "soft", 1e3 * values_s,
             1e3 * hessian_s, hessian.size(), checksum);
  return 0;
}
