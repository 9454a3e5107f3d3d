#include "ocp_group/modified_soma.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "ocp_group/work_limits.hpp"
#include "ocp_group/worker_pool.hpp"

namespace ocp_group {

namespace {
// n_s = #{k ≥ 1 : kδ < P_length} without counting one by one: a tiny step must not make this loop.
double walk_steps(double step, double path_length) {
  if (!(step > 0.0) || !(path_length > 0.0) || !std::isfinite(path_length)) return 0.0;
  const double guess = std::ceil(path_length / step) - 1.0;
  if (!(guess <= limits::kMaxStepsPerWalk)) return guess;
  long long k = std::max(0LL, static_cast<long long>(guess));
  while (k > 0 && k * step >= path_length) --k;
  while ((k + 1) * step < path_length) ++k;
  return static_cast<double>(k);
}
}  // namespace

int SomaOptions::steps_per_walk() const {
  const double k = walk_steps(step, path_length);
  return k <= limits::kMaxStepsPerWalk ? static_cast<int>(k) : 0;
}

long long SomaOptions::planned_evaluations() const {
  return population + static_cast<long long>(generations) * population * steps_per_walk();
}

int SomaOptions::resolved_threads() const {
  if (threads > 0) return threads;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : static_cast<int>(hw);
}

bool SomaOptions::IsValid(std::string* why) const {
  std::ostringstream err;
  if (population < 2) err << "population must be >= 2, got " << population << "; ";
  if (generations < 0) err << "generations must be >= 0, got " << generations << "; ";
  if (!(step > 0.0)) err << "step must be > 0, got " << step << "; ";
  if (!(path_length > 0.0)) err << "path_length must be > 0, got " << path_length << "; ";
  if (!std::isfinite(path_length)) err << "path_length must be finite; ";
  const double ns = walk_steps(step, path_length);
  if (step > 0.0 && path_length > 0.0 && ns < 1)
    err << "path_length (" << path_length << ") must exceed step (" << step << ") so a walk has a step; ";
  if (!(ns <= limits::kMaxStepsPerWalk))
    err << "path_length / step gives " << ns << " steps per walk (limit " << limits::kMaxStepsPerWalk << "); ";
  if (population > limits::kMaxPopulation)
    err << "population must be at most " << limits::kMaxPopulation << ", got " << population << "; ";
  if (tournament > population)
    err << "tournament (K = " << tournament << ") must not exceed the population (" << population << "); ";
  const double planned = population + static_cast<double>(generations) * population * ns;
  if (!(planned <= limits::kMaxPlannedEvaluations))
    err << "generations: population + generations * population * steps per walk gives " << planned
        << " evaluations (limit " << limits::kMaxPlannedEvaluations << "); ";
  if (!(prt >= 0.0 && prt <= 1.0)) err << "prt must be in [0, 1], got " << prt << "; ";
  if (!(alpha >= 0.0 && alpha < 1.0)) err << "alpha must be in [0, 1), got " << alpha << "; ";
  if (!(beta >= 0.0 && beta <= 1.0)) err << "beta must be in [0, 1], got " << beta << "; ";
  if (tournament < 1) err << "tournament (K) must be >= 1, got " << tournament << "; ";
  if (threads < 0 || threads > 1024) err << "threads must be in [0, 1024] (0 = hardware), got " << threads << "; ";
  if (max_evaluations < 0) err << "max_evaluations must be >= 0 (0 = none), got " << max_evaluations << "; ";
  if (max_evaluations > 0 && max_evaluations < population)
    err << "max_evaluations (" << max_evaluations << ") must cover the initial population (" << population << "); ";
  if (std::isnan(target_value)) err << "target_value must not be NaN; ";
  if (stall_generations < 0) err << "stall_generations must be >= 0 (0 = off), got " << stall_generations << "; ";
  if (restart_generations < 0)
    err << "restart_generations must be >= 0 (0 = off), got " << restart_generations << "; ";
  const std::string s = err.str();
  if (why) *why = s.empty() ? "" : s.substr(0, s.size() - 2);
  return s.empty();
}

const char* to_string(SomaStop stop) {
  switch (stop) {
    case SomaStop::kGenerations: return "generations";
    case SomaStop::kEvaluationBudget: return "evaluation_budget";
    case SomaStop::kTargetReached: return "target_reached";
    case SomaStop::kStalled: return "stalled";
    case SomaStop::kInterrupted: return "interrupted";
  }
  return "unknown";
}

namespace {

// One random stream per (seed, generation, individual): the draws of an individual do not depend on
// which thread runs it or in what order, which makes runs reproducible for any thread count.
class Stream {
 public:
  Stream(std::uint64_t seed, int generation, int individual) {
    std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                      static_cast<std::uint32_t>(generation), static_cast<std::uint32_t>(individual)};
    engine_.seed(seq);
  }
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }  // [0, 1)
  int index(int n) { return static_cast<int>(engine_() % static_cast<std::uint64_t>(n)); }

 private:
  std::mt19937_64 engine_;
};

double safe_value(const Objective& objective, std::span<const double> q, Objective::Scratch* scratch) {
  const double v = objective.value(q, scratch);
  return std::isnan(v) ? std::numeric_limits<double>::infinity() : v;
}

double median_of(std::vector<double> v) {
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + mid, v.end());
  if (v.size() % 2 == 1) return v[mid];
  const double hi = v[mid];
  return 0.5 * (hi + *std::max_element(v.begin(), v.begin() + mid));
}

}  // namespace

ModifiedSoma::ModifiedSoma(SomaOptions options) : options_(options) {
  std::string why;
  if (!options_.IsValid(&why)) throw std::invalid_argument("invalid SOMA options: " + why);
}

SomaResult ModifiedSoma::evolve(const Objective& objective, const SearchSpace& space, const SomaProgress& progress,
                                const std::vector<Eigen::VectorXd>& initial, const SomaObserver& observer) const {
  std::string why;
  if (!space.IsValid(&why)) throw std::invalid_argument("invalid search space: " + why);
  if (static_cast<int>(initial.size()) > options_.population)
    throw std::invalid_argument("more initial vectors (" + std::to_string(initial.size()) + ") than the population (" +
                                std::to_string(options_.population) + ")");
  for (const Eigen::VectorXd& v : initial)
    if (v.size() != space.dimension())
      throw std::invalid_argument("an initial vector has " + std::to_string(v.size()) + " components, the space " +
                                  std::to_string(space.dimension()));
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };

  const SomaOptions& o = options_;
  const int H = o.population, d = space.dimension(), ns = o.steps_per_walk();
  SomaResult result;
  result.threads = o.resolved_threads();
  WorkerPool pool(result.threads);
  std::vector<std::unique_ptr<Objective::Scratch>> scratch(pool.size());
  for (auto& s : scratch) s = objective.make_scratch();

  using Rows = std::vector<Eigen::VectorXd>;
  Rows q(H, Eigen::VectorXd(d)), hist(H, Eigen::VectorXd::Zero(d));
  std::vector<double> f(H);

  // Initial population (18)-(19): uniform in the box, sphere block normalised. A restart draws the
  // same way from streams of its own (individual index offset by H per restart).
  auto draw = [&](int j, int worker, int generation, int stream) {
    Stream rng(o.seed, generation, stream);
    for (int i = 0; i < d; ++i) q[j][i] = space.lower[i] + rng.uniform() * (space.upper[i] - space.lower[i]);
    space.project(q[j].data());
    hist[j].setZero();
    f[j] = safe_value(objective, {q[j].data(), static_cast<std::size_t>(d)}, scratch[worker].get());
  };
  pool.run(H, [&](int j, int worker) {
    if (j < static_cast<int>(initial.size())) {
      q[j] = initial[j];
      space.project(q[j].data());
      f[j] = safe_value(objective, {q[j].data(), static_cast<std::size_t>(d)}, scratch[worker].get());
    } else {
      draw(j, worker, 0, j);
    }
  });
  result.evaluations = H;
  int restarts = 0;
  double restart_reference = std::numeric_limits<double>::infinity();
  int since_improvement = 0;

  auto best_index = [&] { return static_cast<int>(std::min_element(f.begin(), f.end()) - f.begin()); };
  auto log_generation = [&](int generation) {
    GenerationRecord rec{generation, result.evaluations, f[best_index()], median_of(f), elapsed()};
    result.log.push_back(rec);
    return rec;
  };
  bool keep_going = true;
  if (observer) observer(0, q, f);
  {
    const GenerationRecord rec = log_generation(0);
    if (progress && !progress(rec, q[best_index()])) {
      keep_going = false;
      result.stop = SomaStop::kInterrupted;
    }
  }
  double best_so_far = f[best_index()];
  int stalled = 0;
  if (keep_going && best_so_far <= o.target_value) {
    keep_going = false;
    result.stop = SomaStop::kTargetReached;
  }

  Rows q_next(H, Eigen::VectorXd(d));
  std::vector<double> f_next(H);
  for (int g = 1; keep_going && g <= o.generations; ++g) {
    if (o.max_evaluations > 0 && result.evaluations + static_cast<long long>(H) * ns > o.max_evaluations) {
      result.stop = SomaStop::kEvaluationBudget;
      break;
    }
    if (o.restart_generations > 0 && since_improvement >= o.restart_generations &&
        (o.max_evaluations == 0 || result.evaluations + static_cast<long long>(H) * (ns + 1) <= o.max_evaluations)) {
      const int keep = best_index();
      ++restarts;
      pool.run(H, [&](int j, int worker) {
        if (j != keep) draw(j, worker, g, H * restarts + j);
      });
      result.evaluations += H - 1;
      since_improvement = 0;
      restart_reference = f[keep];
    }
    // Everything an individual reads of the others comes from the population as it stood here.
    const int leader = best_index();
    pool.run(H, [&](int j, int worker) {
      Stream rng(o.seed, g, j);
      // j*: the best of K+1 uniformly drawn individuals (24).
      int star = rng.index(H);
      for (int l = 0; l < o.tournament; ++l) {
        const int c = rng.index(H);
        if (f[c] < f[star]) star = c;
      }
      Eigen::VectorXd& h = hist[j];
      for (int i = 0; i < d; ++i) h[i] = o.alpha * h[i] + rng.uniform() * o.beta * (q[star][i] - q[j][i]);  // (25)
      Eigen::VectorXd cur = q[j], trial(d);
      double fc = f[j];
      for (int k = 1; k <= ns; ++k) {
        const double t = k * o.step;
        for (int i = 0; i < d; ++i) {  // (26)
          const double pull = rng.uniform() < o.prt ? t * (q[leader][i] - cur[i]) : 0.0;
          trial[i] = cur[i] + h[i] + pull;
        }
        space.project(trial.data());  // (27)-(28)
        const double ft = safe_value(objective, {trial.data(), static_cast<std::size_t>(d)}, scratch[worker].get());
        if (ft <= fc) {  // (30)-(31): accept at once; the walk goes on from here
          cur = trial;
          fc = ft;
        }
      }
      q_next[j] = cur;
      f_next[j] = fc;
    });
    std::swap(q, q_next);
    std::swap(f, f_next);
    result.evaluations += static_cast<long long>(H) * ns;

    const GenerationRecord rec = log_generation(g);
    if (observer) observer(g, q, f);
    if (rec.best < restart_reference - 1e-9 * std::max(1.0, std::abs(restart_reference))) {
      restart_reference = rec.best;
      since_improvement = 0;
    } else {
      ++since_improvement;
    }
    if (rec.best < best_so_far) {
      best_so_far = rec.best;
      stalled = 0;
    } else {
      ++stalled;
    }
    if (progress && !progress(rec, q[best_index()])) {
      result.stop = SomaStop::kInterrupted;
      break;
    }
    if (rec.best <= o.target_value) {
      result.stop = SomaStop::kTargetReached;
      break;
    }
    if (o.stall_generations > 0 && stalled >= o.stall_generations) {
      result.stop = SomaStop::kStalled;
      break;
    }
  }
  const int b = best_index();
  result.best = q[b];
  result.best_value = f[b];
  result.wall_seconds = elapsed();
  std::ostringstream msg;
  msg << "stopped by " << to_string(result.stop) << " after " << result.log.back().generation << " generations, "
      << result.evaluations << " evaluations, best " << result.best_value;
  if (restarts > 0) msg << ", " << restarts << " restarts";
  result.restarts = restarts;
  result.message = msg.str();
  return result;
}

}  // namespace ocp_group
