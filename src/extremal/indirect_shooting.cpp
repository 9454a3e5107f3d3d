#include "ocp_group/extremal/indirect_shooting.hpp"

#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>

#include "ocp_group/extremal/shooting_system.hpp"
#include "ocp_group/extremal/smoothed_hamiltonian.hpp"

namespace ocp_group {

bool IndirectShootingSettings::IsValid(std::string* why) const {
  const auto fail = [&](const char* text) {
    if (why) *why = text;
    return false;
  };
  if (!(epsilon > 0.0)) return fail("epsilon must be positive");
  if (intervals < 1) return fail("intervals must be at least 1");
  if (substeps < 1) return fail("substeps must be at least 1");
  if (max_iterations < 0) return fail("max_iterations must not be negative");
  if (!(tolerance > 0.0)) return fail("tolerance must be positive");
  if (!(singular_band >= 0.0)) return fail("singular_band must not be negative");
  return true;
}

namespace {

Eigen::VectorXd interpolate(const std::vector<double>& times, const std::vector<Eigen::VectorXd>& values, double t) {
  if (t <= times.front()) return values.front();
  if (t >= times.back()) return values.back();
  const std::size_t i = std::upper_bound(times.begin(), times.end(), t) - times.begin();
  const double w = (t - times[i - 1]) / (times[i] - times[i - 1]);
  return (1.0 - w) * values[i - 1] + w * values[i];
}

std::string check_guess(const ExtremalGuess& g, int n) {
  if (g.times.empty() || g.times.size() != g.states.size() || g.times.size() != g.costates.size())
    return "guess: times, states and costates must be non-empty and of equal length";
  if (!(g.final_time > 0.0)) return "guess: final_time must be positive";
  for (std::size_t i = 0; i < g.times.size(); ++i) {
    if (g.states[i].size() != n || g.costates[i].size() != n) return "guess: states and costates need n values each";
    if (i > 0 && !(g.times[i] > g.times[i - 1])) return "guess: times must be strictly ascending";
  }
  return {};
}

// Newton with backtracking on ‖r‖₂; returns the iterations taken and leaves w at the last iterate.
int newton(const MultipleShooting& system, const IndirectShootingSettings& s, Eigen::VectorXd& w,
           IndirectShootingResult& out, const StopRequest& stop) {
  const auto stopped = [&] { return stop && stop(); };
  Eigen::SparseMatrix<double> jac;
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  Eigen::VectorXd r, trial_r;
  int iterations = 0;
  for (;; ++iterations) {
    if (stopped()) {
      out.message = "stopped";
      return iterations;
    }
    system.residual_jacobian(w, r, jac);
    out.residual_norm = r.lpNorm<Eigen::Infinity>();
    if (iterations == 0) out.initial_residual_norm = out.residual_norm;
    if (!std::isfinite(out.residual_norm)) {
      out.message = "the residual is not finite";
      return iterations;
    }
    if (out.residual_norm <= s.tolerance) {
      out.converged = true;
      return iterations;
    }
    if (iterations == s.max_iterations) {
      out.message = "no convergence within max_iterations";
      return iterations;
    }
    if (iterations == 0) lu.analyzePattern(jac);  // the pattern is fixed (structural zeros are stored)
    lu.factorize(jac);
    if (lu.info() != Eigen::Success) {
      out.message = "the shooting Jacobian is singular";
      return iterations;
    }
    const Eigen::VectorXd step = lu.solve(-r);
    const double merit = r.norm();
    bool accepted = false;
    for (double lambda = 1.0; lambda >= 1.0 / 4096.0 && !stopped(); lambda *= 0.5) {
      Eigen::VectorXd trial = w + lambda * step;
      if (!(MultipleShooting::final_time(trial) > 0.0)) continue;
      system.residual(trial, trial_r);
      const double m = trial_r.norm();
      if (std::isfinite(m) && m <= (1.0 - 1e-4 * lambda) * merit) {
        w = std::move(trial);
        accepted = true;
        break;
      }
    }
    if (!accepted && stopped()) {
      out.message = "stopped";
      return iterations;
    }
    if (!accepted) {
      out.message = "the line search found no decrease of the residual";
      return iterations;
    }
  }
}

void record(const MultipleShooting& system, const IndirectShootingSettings& s, const Eigen::VectorXd& w,
            IndirectShootingResult& out) {
  const SmoothedHamiltonian& h = system.hamiltonian();
  const int n = h.state_size(), m = h.control_size(), M = system.intervals();
  const double tf = MultipleShooting::final_time(w);
  const std::vector<Eigen::VectorXd> nodes = system.unpack(w);
  const Eigen::VectorXd centre = 0.5 * (h.group().control_upper() + h.group().control_lower());
  const Eigen::VectorXd radius = 0.5 * (h.group().control_upper() - h.group().control_lower());
  const double bang_share = std::tanh(s.singular_band / s.epsilon);
  out.final_time = tf;
  ArcSamples arc;
  double h_min = INFINITY, h_max = -INFINITY;
  int singular = 0;
  for (int k = 0; k < M; ++k) {
    Eigen::VectorXd z = nodes[k];
    out.node_states.push_back(z.head(n));
    out.node_costates.push_back(z.tail(n));
    system.integrate_arc(z, tf, &arc);
    out.obstacle_penalty += arc.obstacle_integral;
    out.collision_penalty += arc.collision_integral;
    const int steps = static_cast<int>(arc.z.size()) - 1;
    const int last = k + 1 == M ? steps : steps - 1;  // arcs share their end with the next one's start
    for (int i = 0; i <= last; ++i) {
      ExtremalSample e;
      e.t = tf * (k + static_cast<double>(i) / steps) / M;
      e.x = arc.z[i].head(n);
      e.psi = arc.z[i].tail(n);
      e.u.resize(m);
      e.sigma.resize(m);
      h.control(arc.z[i].data(), e.u.data(), e.sigma.data());
      e.hamiltonian = h.value(arc.z[i].data());
      h_min = std::min(h_min, e.hamiltonian);
      h_max = std::max(h_max, e.hamiltonian);
      bool in_band = false;
      for (int c = 0; c < m; ++c) {
        if (std::abs(e.sigma[c]) < s.singular_band) {
          in_band = true;
        } else if ((e.u[c] - centre[c]) * (e.sigma[c] > 0 ? 1.0 : -1.0) < radius[c] * bang_share * (1.0 - 1e-12)) {
          ++out.sign_violations;
        }
      }
      singular += in_band;
      out.trajectory.push_back(std::move(e));
    }
    if (k + 1 == M) {
      out.node_states.push_back(z.head(n));
      out.node_costates.push_back(z.tail(n));
    }
  }
  out.objective = tf + out.obstacle_penalty + out.collision_penalty;
  out.hamiltonian_drift = h_max - h_min;
  out.singular_fraction = static_cast<double>(singular) / out.trajectory.size();
}

}  // namespace

IndirectShootingResult solve_indirect_shooting(const Group& group, double a, double b, const ExtremalGuess& guess,
                                               const IndirectShootingSettings& settings, const StopRequest& stop) {
  IndirectShootingResult out;
  if (!settings.IsValid(&out.message)) return out;
  out.message = check_guess(guess, group.state_size());
  if (!out.message.empty()) return out;
  const SmoothedHamiltonian hamiltonian(group, a, b, settings.epsilon);
  const MultipleShooting system(hamiltonian, settings.intervals, settings.substeps);
  std::vector<Eigen::VectorXd> nodes;
  for (int k = 0; k < settings.intervals; ++k) {
    const double t = guess.final_time * k / settings.intervals;
    Eigen::VectorXd z(2 * group.state_size());
    z << interpolate(guess.times, guess.states, t), interpolate(guess.times, guess.costates, t);
    nodes.push_back(std::move(z));
  }
  Eigen::VectorXd w = system.pack(nodes, guess.final_time);
  out.iterations = newton(system, settings, w, out, stop);
  record(system, settings, w, out);
  return out;
}

ExtremalGuess guess_from(const IndirectShootingResult& result) {
  ExtremalGuess g;
  g.final_time = result.final_time;
  for (const ExtremalSample& e : result.trajectory) {
    g.times.push_back(e.t);
    g.states.push_back(e.x);
    g.costates.push_back(e.psi);
  }
  return g;
}

}  // namespace ocp_group
