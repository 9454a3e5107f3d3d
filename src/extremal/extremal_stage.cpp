#include "ocp_group/extremal/extremal_stage.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace ocp_group {

bool ExtremalReport::converged() const { return ran && result.converged && verification.consistent(); }

ExtremalGuess extremal_guess(const ShootingTranscription& tr, const NlpSolution& solution) {
  const Problem& p = tr.problem();
  const int n = p.group.state_size(), N = tr.intervals();
  ExtremalGuess guess;
  guess.final_time = solution.z[tr.time_index()];
  for (int k = 0; k <= N; ++k) {
    guess.times.push_back(guess.final_time * k / N);
    guess.states.push_back(solution.z.segment(tr.state_index(k), n));
    const int row = std::max(k - 1, 0) * n;  // defect k − 1 ends at node k
    guess.costates.push_back(solution.duals.constraints.segment(row, n));
  }
  return guess;
}

Trajectory trajectory_of(const IndirectShootingResult& r, int n, int m) {
  Trajectory t;
  t.state_size = n;
  t.control_size = m;
  t.has_costates = true;
  for (const ExtremalSample& s : r.trajectory) {
    std::vector<double> row{s.t};
    row.insert(row.end(), s.x.data(), s.x.data() + n);
    row.insert(row.end(), s.u.data(), s.u.data() + m);
    row.insert(row.end(), s.psi.data(), s.psi.data() + n);
    row.insert(row.end(), s.sigma.data(), s.sigma.data() + m);
    row.push_back(s.hamiltonian);
    t.rows.push_back(std::move(row));
  }
  return t;
}

namespace {

// The extremal's state at time t, linear between its samples.
Eigen::VectorXd state_at(const IndirectShootingResult& r, double t) {
  const auto& s = r.trajectory;
  auto it = std::lower_bound(s.begin(), s.end(), t, [](const ExtremalSample& a, double v) { return a.t < v; });
  if (it == s.begin()) return it->x;
  if (it == s.end()) return s.back().x;
  const ExtremalSample& b = *it;
  const ExtremalSample& a = *(it - 1);
  const double w = b.t > a.t ? (t - a.t) / (b.t - a.t) : 0.0;
  return a.x + w * (b.x - a.x);
}

}  // namespace

IndirectShootingSettings extremal_settings(const RefineSettings& refine) {
  IndirectShootingSettings is;
  is.epsilon = refine.extremal_epsilon;
  is.intervals = refine.extremal_intervals;
  is.substeps = refine.extremal_substeps;
  return is;
}

ExtremalReport certify_extremal(const Problem& problem, const StartResult& start) {
  return certify_extremal(problem, start, extremal_settings(problem.refine));
}

ExtremalReport certify_extremal(const Problem& p, const StartResult& start, const IndirectShootingSettings& settings,
                                const StopRequest& stop) {
  const auto begin = std::chrono::steady_clock::now();
  ExtremalReport report;
  report.ran = true;
  report.settings = settings;
  report.nlp_J = start.nlp.J;
  const ShootingTranscription tr(p, start.transcription);
  const int n = p.group.state_size(), m = p.group.control_size();
  report.result = solve_indirect_shooting(p.group, p.cost.a, p.cost.b, extremal_guess(tr, start.nlp), settings, stop);
  const IndirectShootingResult& r = report.result;
  if (!r.trajectory.empty()) {
    // Replay of the extremal's controls, held between its (dense) samples.
    const Evaluation e = reached_evaluation(p, r.final_time, r.obstacle_penalty, r.collision_penalty);
    // The smoothed control is continuous: replay it linear between the samples (distinct times only).
    std::vector<double> times;
    std::vector<std::vector<double>> values;
    for (const ExtremalSample& sample : r.trajectory) {
      std::vector<double> u(sample.u.data(), sample.u.data() + m);
      if (!times.empty() && sample.t <= times.back()) {
        values.back() = std::move(u);
      } else {
        times.push_back(sample.t);
        values.push_back(std::move(u));
      }
    }
    report.verification = verify_controls(p, InterpolatedControl(std::move(times), std::move(values)), e);
    // Direct against indirect: states at the NLP's nodes, and the NLP's bang arcs against σ.
    const int N = tr.intervals();
    const double t_nlp = start.nlp.z[tr.time_index()];
    const Eigen::VectorXd lo = p.group.control_lower(), hi = p.group.control_upper();
    int agree = 0;
    for (int k = 0; k <= N; ++k) {
      const double tk = t_nlp * k / N;
      report.max_state_distance = std::max(
          report.max_state_distance, (start.nlp.z.segment(tr.state_index(k), n) - state_at(r, tk)).norm());
      if (k == N) break;
      const double mid = t_nlp * (k + 0.5) / N;
      auto it = std::lower_bound(r.trajectory.begin(), r.trajectory.end(), mid,
                                 [](const ExtremalSample& a, double v) { return a.t < v; });
      if (it == r.trajectory.end()) continue;
      for (int i = 0; i < m; ++i) {
        if (std::abs(it->sigma[i]) < settings.singular_band) continue;
        ++report.bang_samples;
        const double u = start.nlp.z[tr.control_index(k) + i], centre = 0.5 * (lo[i] + hi[i]);
        if ((u - centre) * it->sigma[i] > 0.0) ++agree;
      }
    }
    report.sign_agreement = report.bang_samples ? static_cast<double>(agree) / report.bang_samples : 1.0;
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  std::ostringstream msg;
  msg << (r.converged ? "converged" : "not converged") << " in " << r.iterations << " Newton iterations, residual "
      << r.residual_norm << " (from " << r.initial_residual_norm << "), H_eps drift " << r.hamiltonian_drift
      << ", eps " << settings.epsilon << ", M " << settings.intervals << ", J " << r.objective << " (NLP "
      << report.nlp_J << "), max state distance to the NLP " << report.max_state_distance << ", sign agreement "
      << report.sign_agreement;
  report.message = msg.str();
  return report;
}

}  // namespace ocp_group
