#pragma once
// The modified SOMA of SPEC §5 (Algorithm 1 with the historical vector), as a seeded object with
// evolve(): any objective over a SearchSpace. Same seed ⇒ same result for every thread count.
#include <Eigen/Dense>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "ocp_group/optimizer/migration.hpp"
#include "ocp_group/optimizer/search_space.hpp"
#include "ocp_group/optimizer/soma_options.hpp"

namespace ocp_group {

// What the optimizer minimises. value() must be safe to call from several threads at once, each
// with its own scratch (from make_scratch()).
class Objective {
 public:
  class Scratch {
   public:
    virtual ~Scratch() = default;
  };
  virtual ~Objective() = default;
  virtual std::unique_ptr<Scratch> make_scratch() const { return nullptr; }
  virtual double value(std::span<const double> q, Scratch* scratch) const = 0;
  // The values of out.size() points stored one after the other in batch (pagmo's batch_fitness):
  // an objective that evaluates several points at once (SIMD lanes) overrides it. Each value must
  // be what value() gives for that point alone, whatever else is in the batch.
  virtual void values(std::span<const double> batch, std::span<double> out, Scratch* scratch) const {
    const std::size_t d = out.empty() ? 0 : batch.size() / out.size();
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = value(batch.subspan(i * d, d), scratch);
  }
  // A supply of points that may grow as values come in: next() hands out a ready point and its
  // tag (false: none ready now), done() takes each value, in any order. A point stays valid until
  // its done().
  class PointFeed {
   public:
    virtual ~PointFeed() = default;
    virtual bool next(std::span<const double>& q, int& tag) = 0;
    virtual void done(int tag, double value) = 0;
  };
  // The values of what the feed supplies, as it supplies it, so that an objective evaluating
  // several points at once never waits for a whole batch (the walks of the SOMA use it).
  virtual void values(PointFeed& feed, Scratch* scratch) const {
    std::span<const double> q;
    int tag;
    while (feed.next(q, tag)) feed.done(tag, value(q, scratch));
  }
};

// An Objective from a plain function, for tests and small examples.
class FunctionObjective final : public Objective {
 public:
  explicit FunctionObjective(std::function<double(std::span<const double>)> f) : f_(std::move(f)) {}
  double value(std::span<const double> q, Scratch*) const override { return f_(q); }

 private:
  std::function<double(std::span<const double>)> f_;
};

struct GenerationRecord {
  int generation = 0;        // 0 is the initial population
  long long evaluations = 0; // cumulative
  double best = 0.0;
  double median = 0.0;
  double wall_seconds = 0.0;
};

enum class SomaStop { kGenerations, kEvaluationBudget, kTargetReached, kStalled, kInterrupted };
const char* to_string(SomaStop stop);

struct SomaResult {
  Eigen::VectorXd best;
  double best_value = 0.0;
  long long evaluations = 0;
  double wall_seconds = 0.0;
  int threads = 1;
  int restarts = 0;
  SomaStop stop = SomaStop::kGenerations;
  std::vector<GenerationRecord> log;
  std::string message;
};

// Called after each generation with its record and the best vector so far; return false to stop.
using SomaProgress = std::function<bool(const GenerationRecord&, const Eigen::VectorXd& best)>;
// Called on the calling thread with the whole population and its values, after the initial
// population (generation 0) and after every generation: how a caller keeps an archive.
using SomaObserver = std::function<void(int generation, const std::vector<Eigen::VectorXd>& population,
                                        const std::vector<double>& values)>;

class ModifiedSoma {
 public:
  // Throws std::invalid_argument, naming every bad value, if !options.IsValid().
  explicit ModifiedSoma(SomaOptions options);
  const SomaOptions& options() const { return options_; }
  // `initial` vectors (projected onto the space) replace the first random individuals, for warm starts.
  // With `migration`, this population is one island of several (migration.hpp); without, or as
  // island 0 of one, the result is that of a lone population.
  SomaResult evolve(const Objective& objective, const SearchSpace& space, const SomaProgress& progress = {},
                    const std::vector<Eigen::VectorXd>& initial = {}, const SomaObserver& observer = {},
                    Migration* migration = nullptr) const;

 private:
  SomaOptions options_;
};

}  // namespace ocp_group
