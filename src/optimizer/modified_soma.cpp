#include "ocp_group/optimizer/modified_soma.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <functional>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "ocp_group/optimizer/migration.hpp"
#include "ocp_group/support/work_limits.hpp"
#include "ocp_group/support/worker_pool.hpp"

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

int SomaOptions::resolved_batch() const {
  if (batch > 0) return batch;
  const int t = resolved_threads();
  return (population + t - 1) / t;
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
  if (batch < 0) err << "batch must be >= 0 (0 = population / threads), got " << batch << "; ";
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

// One random stream per (seed, island, generation, individual): the draws of an individual do not
// depend on which thread runs it or in what order, which makes runs reproducible for any thread
// count. Island 0 seeds exactly as a population without islands does; another island adds its number.
class Stream {
 public:
  Stream(std::uint64_t seed, int island, int generation, int individual) {
    const std::array<std::uint32_t, 5> words{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                                             static_cast<std::uint32_t>(generation),
                                             static_cast<std::uint32_t>(individual), static_cast<std::uint32_t>(island)};
    std::seed_seq seq(words.begin(), words.begin() + (island == 0 ? 4 : 5));
    engine_.seed(seq);
  }
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }  // [0, 1)
  int index(int n) { return static_cast<int>(engine_() % static_cast<std::uint64_t>(n)); }

 private:
  std::mt19937_64 engine_;
};

// One task's buffers: a batch of points laid out one after the other, and their values.
struct BatchBuffers {
  std::vector<double> points;
  std::vector<double> values;
  std::vector<int> members;  // which individual each point belongs to
  std::vector<int> ready;    // a walk task: ring of individuals whose next trial waits for a value
  std::vector<int> steps;    // a walk task: the step each individual's trial is at
  void resize(int count, int d) {
    points.resize(static_cast<std::size_t>(count) * d);
    values.resize(count);
    members.resize(count);
    ready.resize(count);
    steps.resize(count);
  }
  double* point(int i, int d) { return points.data() + static_cast<std::size_t>(i) * d; }
};

// The values of the first `count` points of b; NaN ranks last.
void evaluate_batch(const Objective& objective, BatchBuffers& b, int count, int d, Objective::Scratch* scratch) {
  objective.values({b.points.data(), static_cast<std::size_t>(count) * d}, {b.values.data(), static_cast<std::size_t>(count)},
                   scratch);
  for (int i = 0; i < count; ++i)
    if (std::isnan(b.values[i])) b.values[i] = std::numeric_limits<double>::infinity();
}

double median_of(std::vector<double> v) {
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + mid, v.end());
  if (v.size() % 2 == 1) return v[mid];
  const double hi = v[mid];
  return 0.5 * (hi + *std::max_element(v.begin(), v.begin() + mid));
}

// The walks of one task as a feed: individual i's trial at step k + 1 is drawn as soon as its trial
// at step k has a value, so a many-lane objective never waits for the slowest walk of a step. Each
// walk's trials and acceptances are those of the plain loop over k, whatever the order of values.
template <class Draw, class Offer>
class WalkFeed final : public Objective::PointFeed {
 public:
  WalkFeed(BatchBuffers& b, int count, int d, int steps, Draw draw, Offer offer)
      : b_(b), count_(count), d_(d), steps_(steps), draw_(draw), offer_(offer) {
    for (int i = 0; i < count; ++i) {
      b_.steps[i] = 1;
      draw_(i, 1, b_.point(i, d_));
      b_.ready[i] = i;
    }
    tail_ = count;
  }
  bool next(std::span<const double>& q, int& tag) override {
    if (head_ == tail_) return false;
    tag = b_.ready[head_++ % count_];
    q = {b_.point(tag, d_), static_cast<std::size_t>(d_)};
    return true;
  }
  void done(int i, double value) override {
    offer_(i, std::isnan(value) ? std::numeric_limits<double>::infinity() : value, b_.point(i, d_));
    if (++b_.steps[i] > steps_) return;
    draw_(i, b_.steps[i], b_.point(i, d_));
    b_.ready[tail_++ % count_] = i;
  }

 private:
  BatchBuffers& b_;
  int count_, d_, steps_;
  Draw draw_;
  Offer offer_;
  long head_ = 0, tail_ = 0;
};

}  // namespace

ModifiedSoma::ModifiedSoma(SomaOptions options) : options_(options) {
  std::string why;
  if (!options_.IsValid(&why)) throw std::invalid_argument("invalid SOMA options: " + why);
}

namespace {

void check_evolve_inputs(const SomaOptions& o, const SearchSpace& space, const std::vector<Eigen::VectorXd>& initial) {
  std::string why;
  if (!space.IsValid(&why)) throw std::invalid_argument("invalid search space: " + why);
  if (static_cast<int>(initial.size()) > o.population)
    throw std::invalid_argument("more initial vectors (" + std::to_string(initial.size()) + ") than the population (" +
                                std::to_string(o.population) + ")");
  for (const Eigen::VectorXd& v : initial)
    if (v.size() != space.dimension())
      throw std::invalid_argument("an initial vector has " + std::to_string(v.size()) + " components, the space " +
                                  std::to_string(space.dimension()));
}

// One population under evolution: its individuals, historical vectors and values, and the workers
// that evaluate them. The individuals go in tasks of B, each task one batch per evaluation round;
// which task or thread an individual lands in changes nothing, as every draw comes from its own stream.
class Population {
 public:
  Population(const SomaOptions& o, const Objective& objective, const SearchSpace& space,
             const std::vector<Eigen::VectorXd>& initial, int island)
      : o_(o), objective_(objective), space_(space), initial_(initial), island_(island), H_(o.population),
        d_(space.dimension()), ns_(o.steps_per_walk()), B_(std::min(o.resolved_batch(), H_)),
        tasks_((H_ + B_ - 1) / B_), pool_(o.resolved_threads()), scratch_(pool_.size()), q_(H_, Eigen::VectorXd(d_)),
        hist_(H_, Eigen::VectorXd::Zero(d_)), f_(H_), q_next_(H_, Eigen::VectorXd(d_)), f_next_(H_),
        buffers_(pool_.size()), streams_(pool_.size()) {
    for (auto& sc : scratch_) sc = objective.make_scratch();
    for (BatchBuffers& b : buffers_) b.resize(B_, d_);
    for (auto& v : streams_) v.reserve(B_);
  }

  int size() const { return H_; }
  long long walk_evaluations() const { return static_cast<long long>(H_) * ns_; }
  const std::vector<Eigen::VectorXd>& individuals() const { return q_; }
  const std::vector<double>& values() const { return f_; }
  // What a migration reads and changes (migration.hpp).
  IslandPopulation island_view() { return {q_, f_, hist_}; }
  int best_index() const { return static_cast<int>(std::min_element(f_.begin(), f_.end()) - f_.begin()); }

  // Initial population (18)-(19): uniform in the box, sphere block normalised (or `initial`).
  void initialise() {
    pool_.run(tasks_, [&](int c, int worker) { populate(c, worker, 0, 0, [](int) { return true; }); });
  }
  // A restart redraws all but `keep` the same way, from streams of its own (individual index offset
  // by H per restart).
  void restart(int generation, int restarts, int keep) {
    pool_.run(tasks_, [&](int c, int worker) {
      populate(c, worker, generation, H_ * restarts, [&](int j) { return j != keep; });
    });
  }
  // Generation g > 0: every individual walks once. Everything an individual reads of the others
  // comes from the population as it stood before the generation.
  void walk_all(int g) {
    const int leader = best_index();
    // The walks of a task advance together: step k of every individual is one batch.
    pool_.run(tasks_, [&](int c, int worker) { walk_task(g, leader, c, worker); });
    std::swap(q_, q_next_);
    std::swap(f_, f_next_);
  }

 private:
  void draw(int j, int generation, int stream) {
    Stream rng(o_.seed, island_, generation, stream);
    for (int i = 0; i < d_; ++i) q_[j][i] = space_.lower[i] + rng.uniform() * (space_.upper[i] - space_.lower[i]);
    space_.project(q_[j].data());
    hist_[j].setZero();
  }
  // Draws (or takes from `initial`) the individuals of task c that `redraw` selects and evaluates them.
  void populate(int c, int worker, int generation, int stream_offset, const std::function<bool(int)>& redraw) {
    BatchBuffers& b = buffers_[worker];
    int count = 0;
    const int j1 = std::min(H_, (c + 1) * B_);
    for (int j = c * B_; j < j1; ++j) {
      if (!redraw(j)) continue;
      if (generation == 0 && j < static_cast<int>(initial_.size())) {
        q_[j] = initial_[j];
        space_.project(q_[j].data());
      } else {
        draw(j, generation, stream_offset + j);
      }
      std::copy(q_[j].data(), q_[j].data() + d_, b.point(count, d_));
      b.members[count++] = j;
    }
    if (count > 0) {
      evaluate_batch(objective_, b, count, d_, scratch_[worker].get());
      for (int i = 0; i < count; ++i) f_[b.members[i]] = b.values[i];
    }
  }
  void walk_task(int g, int leader, int c, int worker) {
    BatchBuffers& b = buffers_[worker];
    const int j0 = c * B_, count = std::min(H_, j0 + B_) - j0;
    std::vector<Stream>& rngs = streams_[worker];
    rngs.clear();
    for (int i = 0; i < count; ++i) {
      const int j = j0 + i;
      Stream& rng = rngs.emplace_back(o_.seed, island_, g, j);
      // j*: the best of K+1 uniformly drawn individuals (24).
      int star = rng.index(H_);
      for (int l = 0; l < o_.tournament; ++l) {
        const int cand = rng.index(H_);
        if (f_[cand] < f_[star]) star = cand;
      }
      Eigen::VectorXd& h = hist_[j];
      for (int x = 0; x < d_; ++x) h[x] = o_.alpha * h[x] + rng.uniform() * o_.beta * (q_[star][x] - q_[j][x]);  // (25)
      q_next_[j] = q_[j];
      f_next_[j] = f_[j];
    }
    // (26)-(28): the trial of step k from the walk's position; (30)-(31): accept at once.
    auto draw_trial = [&](int i, int k, double* trial) {
      const int j = j0 + i;
      const double t = k * o_.step;
      const Eigen::VectorXd& cur = q_next_[j];
      for (int x = 0; x < d_; ++x) {
        const double pull = rngs[i].uniform() < o_.prt ? t * (q_[leader][x] - cur[x]) : 0.0;
        trial[x] = cur[x] + hist_[j][x] + pull;
      }
      space_.project(trial);
    };
    auto offer = [&](int i, double value, const double* trial) {
      const int j = j0 + i;
      if (value <= f_next_[j]) {  // the walk goes on from here
        q_next_[j] = Eigen::Map<const Eigen::VectorXd>(trial, d_);
        f_next_[j] = value;
      }
    };
    WalkFeed feed(b, count, d_, ns_, draw_trial, offer);
    objective_.values(feed, scratch_[worker].get());
  }

  const SomaOptions& o_;
  const Objective& objective_;
  const SearchSpace& space_;
  const std::vector<Eigen::VectorXd>& initial_;
  const int island_, H_, d_, ns_, B_, tasks_;
  WorkerPool pool_;
  std::vector<std::unique_ptr<Objective::Scratch>> scratch_;
  std::vector<Eigen::VectorXd> q_, hist_;
  std::vector<double> f_;
  std::vector<Eigen::VectorXd> q_next_;
  std::vector<double> f_next_;
  std::vector<BatchBuffers> buffers_;
  std::vector<std::vector<Stream>> streams_;
};

// The generations since the last improvement, against two references: the restart rule's (a
// relative 1e-9 improvement of the best since the last restart) and the stall rule's (any).
struct Progress {
  double restart_reference = std::numeric_limits<double>::infinity();
  int since_improvement = 0;
  double best_so_far = std::numeric_limits<double>::infinity();
  int stalled = 0;

  void record(int g, double best) {
    if (g > 0) {
      if (best < restart_reference - 1e-9 * std::max(1.0, std::abs(restart_reference))) {
        restart_reference = best;
        since_improvement = 0;
      } else {
        ++since_improvement;
      }
    }
    if (g == 0 || best < best_so_far) {
      best_so_far = best;
      stalled = 0;
    } else {
      ++stalled;
    }
  }
};

std::string stop_message(const SomaResult& r) {
  std::ostringstream msg;
  msg << "stopped by " << to_string(r.stop) << " after " << r.log.back().generation << " generations, "
      << r.evaluations << " evaluations, best " << r.best_value;
  if (r.restarts > 0) msg << ", " << r.restarts << " restarts";
  return msg.str();
}

}  // namespace

SomaResult ModifiedSoma::evolve(const Objective& objective, const SearchSpace& space, const SomaProgress& progress,
                                const std::vector<Eigen::VectorXd>& initial, const SomaObserver& observer,
                                Migration* migration) const {
  const SomaOptions& o = options_;
  check_evolve_inputs(o, space, initial);
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  Population pop(o, objective, space, initial, migration ? migration->island() : 0);
  SomaResult result;
  result.threads = o.resolved_threads();
  const int H = pop.size();
  pop.initialise();
  result.evaluations = H;
  Progress track;
  // Generation 0 is the initial population; each later one walks every individual once.
  for (int g = 0;; ++g) {
    if (g > 0) {
      if (o.restart_generations > 0 && track.since_improvement >= o.restart_generations &&
          (o.max_evaluations == 0 || result.evaluations + H + pop.walk_evaluations() <= o.max_evaluations)) {
        const int keep = pop.best_index();
        pop.restart(g, ++result.restarts, keep);
        result.evaluations += H - 1;
        track.since_improvement = 0;
        track.restart_reference = pop.values()[keep];
      }
      pop.walk_all(g);
      result.evaluations += pop.walk_evaluations();
    }
    const std::vector<double>& f = pop.values();
    const GenerationRecord rec{g, result.evaluations, f[pop.best_index()], median_of(f), elapsed()};
    result.log.push_back(rec);
    if (observer) observer(g, pop.individuals(), f);
    track.record(g, rec.best);
    // Why this population stops here, first reason first.
    std::optional<SomaStop> stop;
    if (progress && !progress(rec, pop.individuals()[pop.best_index()])) stop = SomaStop::kInterrupted;
    else if (rec.best <= o.target_value) stop = SomaStop::kTargetReached;
    else if (o.stall_generations > 0 && track.stalled >= o.stall_generations) stop = SomaStop::kStalled;
    else if (g >= o.generations) stop = SomaStop::kGenerations;
    else if (o.max_evaluations > 0 && result.evaluations + pop.walk_evaluations() > o.max_evaluations)
      stop = SomaStop::kEvaluationBudget;  // the next generation would exceed the budget
    if (migration) {
      // Islands stop together, so that none waits for one that has stopped.
      const std::optional<SomaStop> agreed = migration->after_generation(g, stop, pop.island_view());
      if (!stop) stop = agreed;
    }
    if (stop) {
      result.stop = *stop;
      break;
    }
  }
  const int b = pop.best_index();
  result.best = pop.individuals()[b];
  result.best_value = pop.values()[b];
  result.wall_seconds = elapsed();
  result.message = stop_message(result);
  return result;
}

}  // namespace ocp_group
