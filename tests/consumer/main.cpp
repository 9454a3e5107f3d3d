// Evaluates the paper's direct vector through the installed library and checks t_f.
#include <cmath>
#include <cstdio>

#include <ocp_group/evaluation/direct_evaluator.hpp>
#include <ocp_group/problem/example_problems.hpp>

int main() {
  const ocp_group::Problem p = ocp_group::paper_problem();
  const ocp_group::DirectEvaluator ev(p);
  const std::vector<double> q = {
      15.0129, 17.4687, 17.6772, 2.2532,   12.5488,  9.0041,  0.3886,  19.9999, 19.3899, 19.01849, -8.8472,
      -15.2669, 10.5164, 19.9044, 16.5724, 18.0328,  17.5597, 18.3563, 16.8607, 8.2100,  -18.7127, 4.3724,
      -8.9377, -0.7936, 10.6309,  18.9660, 18.4597,  18.9742, 17.2781, 14.6362, 18.4152, -13.7367, -2.8521,
      17.0837, 18.1753, 17.5278,  9.4618,  19.5178,  17.6007, 11.3479, -0.6898, -5.4015, 19.9215,  9.6850,
      0.6628};
  auto scratch = ev.make_scratch();
  const ocp_group::Evaluation e = ev.evaluate(q, *scratch);
  std::printf("consumer: t_f = %.4f, F = %.4f\n", e.t_f, e.F);
  return std::abs(e.t_f - 2.04) < 0.005 ? 0 : 1;
}
