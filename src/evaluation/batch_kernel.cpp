#include "ocp_group/evaluation/batch_kernel.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "lanes/lane_kernels.hpp"
#include "ocp_group/evaluation/direct_evaluator.hpp"
#include "ocp_group/models/model_adapter.hpp"
#include "ocp_group/models/differential_drive.hpp"
#include "ocp_group/models/unicycle.hpp"
#include "ocp_group/evaluation/shooting_evaluator.hpp"

namespace ocp_group {

const char* to_string(SimdLevel level) {
  switch (level) {
    case SimdLevel::kSse2: return "sse2";
    case SimdLevel::kAvx2: return "avx2";
    case SimdLevel::kAvx512: return "avx512";
  }
  return "unknown";
}

bool simd_level_supported(SimdLevel level) {
  switch (level) {
    case SimdLevel::kSse2: return true;  // part of x86-64
    case SimdLevel::kAvx2: return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case SimdLevel::kAvx512: return __builtin_cpu_supports("avx512f");
  }
  return false;
}

SimdLevel best_simd_level() {
  static const SimdLevel best = simd_level_supported(SimdLevel::kAvx512) ? SimdLevel::kAvx512
                                : simd_level_supported(SimdLevel::kAvx2) ? SimdLevel::kAvx2
                                                                         : SimdLevel::kSse2;
  return best;
}

namespace {

// One instruction set's entry points.
struct LaneEntry {
  int (*lane_count)();
  long (*workspace_doubles)(const lanes::LaneProblem&);
  void (*evaluate)(const lanes::LaneProblem&, lanes::LaneFeed&, double*);
  void (*sincos)(const double*, double*, double*, int);
};

LaneEntry entry(SimdLevel level) {
  if (!simd_level_supported(level))
    throw std::invalid_argument(std::string("this processor does not run ") + to_string(level));
  switch (level) {
    case SimdLevel::kAvx512:
      return {lanes::avx512::lane_count, lanes::avx512::workspace_doubles, lanes::avx512::evaluate,
              lanes::avx512::sincos};
    case SimdLevel::kAvx2:
      return {lanes::avx2::lane_count, lanes::avx2::workspace_doubles, lanes::avx2::evaluate, lanes::avx2::sincos};
    case SimdLevel::kSse2: break;
  }
  return {lanes::sse2::lane_count, lanes::sse2::workspace_doubles, lanes::sse2::evaluate, lanes::sse2::sincos};
}

template <class M>
bool all_robots_are(const Group& g) {
  for (const Robot& r : g.robots())
    if (!dynamic_cast<const ModelAdapter<M>*>(r.model.get())) return false;
  return true;
}

struct Workspace final : BatchWorkspace {
  std::vector<double> work;  // lane storage, 64-byte aligned inside
  std::unique_ptr<EvaluatorScratch> scalar;  // for a vector whose t_lim lies beyond the step grid
  double* aligned() {
    double* p = work.data();
    return p + (64 - reinterpret_cast<std::uintptr_t>(p) % 64) % 64 / sizeof(double);
  }
};

// A batch as a feed.
class BatchFeed final : public EvaluationFeed {
 public:
  BatchFeed(std::span<const double> qs, std::span<Evaluation> out, int d) : qs_(qs), out_(out), d_(d) {}
  bool next(std::span<const double>& q, int& tag) override {
    if (next_ >= static_cast<int>(out_.size())) return false;
    tag = next_++;
    q = qs_.subspan(static_cast<std::size_t>(tag) * d_, d_);
    return true;
  }
  void done(int tag, const Evaluation& e) override { out_[tag] = e; }

 private:
  std::span<const double> qs_;
  std::span<Evaluation> out_;
  int d_, next_ = 0;
};

class HeadingKernel final : public BatchKernel {
 public:
  HeadingKernel(const ShootingEvaluator& evaluator, const IntegratorSettings& settings, lanes::HeadingModel model,
                const BatchKernelOptions& options)
      : evaluator_(evaluator),
        level_(options.level.value_or(best_simd_level())),
        entry_(entry(level_)) {
    const Problem& pr = evaluator.problem();
    const Group& g = pr.group;
    const bool pmp = evaluator.method() == Method::kPmp;
    x0_ = to_std(g.initial_state());
    target_ = to_std(g.target_state());
    lower_ = to_std(g.control_lower());
    upper_ = to_std(g.control_upper());
    for (const CircularObstacle& o : g.obstacles()) obstacles_.insert(obstacles_.end(), {o.x, o.y, o.radius});
    std::vector<double> breakpoints;
    if (!pmp) {
      const auto& direct = dynamic_cast<const DirectEvaluator&>(evaluator);
      breakpoints.assign(direct.node_times().begin(), direct.node_times().end());
    }
    t_max_ = pmp ? pr.pmp.t_plus + pr.pmp.shift_upper : pr.direct.t_plus + pr.direct.shift_upper;
    build_grid(settings, breakpoints);

    lanes::LaneProblem& p = problem_;
    double max_turn = 0.0;  // |ω| ≤ this
    p.model = model;
    p.scheme = pmp ? lanes::Scheme::kPmp : lanes::Scheme::kDirect;
    p.robots = g.robot_count();
    p.n = g.state_size();
    p.m = g.control_size();
    const SearchLayout layout = evaluator.layout();
    p.dimension = layout.dimension();
    p.time_index = layout.time_index();
    p.costate_begin = pmp ? layout.costate_index(0) : 0;
    p.special_begin = pmp ? layout.special_index(0) : 0;
    p.x0 = x0_.data();
    p.target = target_.data();
    p.lower = lower_.data();
    p.upper = upper_.data();
    p.obstacles = static_cast<int>(g.obstacles().size());
    p.obstacle = obstacles_.data();
    p.min_distance = g.min_distance();
    for (int j = 0; j < g.robot_count(); ++j) {  // |v| ≤ this for every control within the bounds
      const Robot& r = g.robot(j);
      const double u0 = std::max(std::abs(r.control_lower[0]), std::abs(r.control_upper[0]));
      const double u1 = std::max(std::abs(r.control_lower[1]), std::abs(r.control_upper[1]));
      max_speed_.push_back(model == lanes::HeadingModel::kDifferentialDrive ? 0.5 * (u0 + u1) : u0);
      max_turn = std::max(max_turn, model == lanes::HeadingModel::kDifferentialDrive ? 0.5 * (u0 + u1) : u1);
    }
    p.max_speed = max_speed_.data();
    double h_max = 0.0;
    for (double h : grid_) h_max = std::max(h_max, std::abs(h));
    const int robots = g.robot_count();
    std::vector<double> margin(robots);
    for (int j = 0; j < robots; ++j) margin[j] = 1.5 * h_max * max_speed_[j] + 1e-9;
    for (int o = 0; o < p.obstacles; ++o)
      for (int j = 0; j < robots; ++j) {
        const double reach = obstacles_[3 * o + 2] + margin[j];
        obstacle_reach2_.push_back(reach * reach);
      }
    pair_reach2_.assign(static_cast<std::size_t>(robots) * robots, 0.0);
    for (int j = 0; j < robots; ++j)
      for (int i = 0; i < robots; ++i) {
        const double reach = p.min_distance + margin[j] + margin[i];
        pair_reach2_[static_cast<std::size_t>(robots) * j + i] = reach * reach;
      }
    p.obstacle_reach2 = obstacle_reach2_.data();
    p.pair_reach2 = pair_reach2_.data();
    p.a = pr.cost.a;
    p.b = pr.cost.b;
    p.epsilon = pr.cost.epsilon;
    p.epsilon0 = pr.cost.epsilon0;
    p.t_plus = pmp ? pr.pmp.t_plus : pr.direct.t_plus;
    p.nodes = pr.direct.node_count();
    p.node_dt = pr.direct.dt;
    p.steps = static_cast<int>(grid_.size());
    p.grid = grid_.data();
    p.continuous_stop = settings.stop_check_dt == 0.0;
    p.exact_trig = options.exact_trig;
    p.robot_steps = options.robot_steps;
    p.small_turns = settings.rk4_dt * max_turn <= 0.2;
  }

  SimdLevel level() const override { return level_; }

  std::unique_ptr<BatchWorkspace> make_workspace() const override {
    auto w = std::make_unique<Workspace>();
    w->work.resize(entry_.workspace_doubles(problem_) + 8);
    return w;
  }

  void evaluate(std::span<const double> qs, std::span<Evaluation> out, BatchWorkspace& base) const override {
    const int d = problem_.dimension;
    if (qs.size() != out.size() * d)
      throw std::invalid_argument("BatchKernel: the batch holds " + std::to_string(qs.size()) +
                                  " numbers, expected " + std::to_string(out.size()) + " vectors of " +
                                  std::to_string(d));
    BatchFeed feed(qs, out, d);
    evaluate(feed, base);
  }

  void evaluate(EvaluationFeed& feed, BatchWorkspace& base) const override {
    Context c{this, &feed, static_cast<Workspace*>(&base)};
    lanes::LaneFeed lf;
    lf.context = &c;
    lf.next = &next_ready;
    lf.done = &lane_done;
    entry_.evaluate(problem_, lf, c.workspace->aligned());
  }

 private:
  struct Context {
    const HeadingKernel* kernel;
    EvaluationFeed* feed;
    Workspace* workspace;
  };
  // A vector whose t_lim lies beyond the step grid (outside the search box) goes the scalar way.
  static bool next_ready(void* context, const double** q, int* tag) {
    auto& c = *static_cast<Context*>(context);
    const HeadingKernel& k = *c.kernel;
    const std::size_t t_index = k.problem_.time_index;
    std::span<const double> v;
    int t;
    while (c.feed->next(v, t)) {
      if (v.size() != static_cast<std::size_t>(k.problem_.dimension))
        throw std::invalid_argument("BatchKernel: a search vector has " + std::to_string(v.size()) +
                                    " components, expected " + std::to_string(k.problem_.dimension));
      if (!(k.problem_.t_plus + v[t_index] > k.t_max_)) {
        *q = v.data();
        *tag = t;
        return true;
      }
      if (!c.workspace->scalar) c.workspace->scalar = k.evaluator_.make_scratch();
      c.feed->done(t, k.evaluator_.evaluate(v, *c.workspace->scalar));
    }
    return false;
  }
  static void lane_done(void* context, int tag, const lanes::LaneOutcome& o, const double* x) {
    auto& c = *static_cast<Context*>(context);
    const int n = c.kernel->problem_.n;
    IntegrationStats stats;
    stats.steps = o.steps;
    stats.rhs_evaluations = 4 * o.steps;
    const auto status = static_cast<EvaluationStatus>(o.status);
    c.feed->done(tag, c.kernel->evaluator_.finish(status, o.t_final, x, x[n], x[n + 1], stats,
                                                  status == EvaluationStatus::kNonFinite
                                                      ? "non-finite state in RK4 step"
                                                      : ""));
  }

 private:
  static std::vector<double> to_std(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

  // The step grid of integrate_rk4 up to t_max, before any t_lim clamps it: the same arithmetic in
  // the same order, so every lane steps through exactly the times the scalar path does.
  void build_grid(const IntegratorSettings& s, const std::vector<double>& bps) {
    constexpr double kTiny = 1e-12;
    std::size_t bp = 0;
    double t = 0.0;
    const double grid = s.stop_check_dt;
    while (true) {
      while (bp < bps.size() && bps[bp] <= t + kTiny) ++bp;
      double h = s.rk4_dt;
      if (bp < bps.size()) h = std::min(h, bps[bp] - t);
      bool check = true;
      if (grid > 0.0) {
        const double next_check = (std::floor(t / grid + 1e-9) + 1.0) * grid;
        h = std::min(h, next_check - t);
        check = std::abs(t + h - next_check) < kTiny;
      }
      grid_.push_back(check ? -h : h);
      if (t >= t_max_) break;  // one step past the longest t_lim
      t += h;
    }
  }

  const ShootingEvaluator& evaluator_;
  SimdLevel level_;
  LaneEntry entry_;
  lanes::LaneProblem problem_;
  double t_max_ = 0.0;
  std::vector<double> x0_, target_, lower_, upper_, obstacles_, max_speed_;
  std::vector<double> grid_;  // step lengths, negated where the step tests the early stop
  std::vector<double> obstacle_reach2_, pair_reach2_;
};

}  // namespace

void lane_sincos(SimdLevel level, const double* x, double* s, double* c, int count) {
  entry(level).sincos(x, s, c, count);
}

int lane_count(SimdLevel level) { return entry(level).lane_count(); }

std::unique_ptr<BatchKernel> BatchKernel::make(const ShootingEvaluator& evaluator, const IntegratorSettings& settings,
                                               const BatchKernelOptions& options) {
  if (settings.kind != IntegratorKind::kRk4) return nullptr;
  const Group& g = evaluator.problem().group;
  if (g.robot_count() == 0) return nullptr;
  if (all_robots_are<models::DifferentialDrive>(g))
    return std::make_unique<HeadingKernel>(evaluator, settings, lanes::HeadingModel::kDifferentialDrive, options);
  if (all_robots_are<models::Unicycle>(g))
    return std::make_unique<HeadingKernel>(evaluator, settings, lanes::HeadingModel::kUnicycle, options);
  return nullptr;  // no lane kernel for this group: the scalar path
}

}  // namespace ocp_group
