#include "ocp_group/refinement/nlp_solver.hpp"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <dlfcn.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <sstream>
#include <string>

#include "ocp_group/support/process_pool.hpp"
#include "ocp_group/support/work_limits.hpp"

namespace ocp_group {

bool RefineSettings::IsValid(std::string* why) const {
  std::ostringstream err;
  std::string t;
  if (!transcription.IsValid(&t)) err << t << "; ";
  if (starts < 1 || starts > 64) err << "starts must be in [1, 64], got " << starts << "; ";
  if (max_iterations < 1 || max_iterations > 100000)
    err << "max_iterations must be in [1, 100000], got " << max_iterations << "; ";
  if (!(tolerance > 0.0 && tolerance < 1.0)) err << "tolerance must be in (0, 1), got " << tolerance << "; ";
  if (!(acceptable_tolerance > 0.0 && acceptable_tolerance < 1.0))
    err << "acceptable_tolerance must be in (0, 1), got " << acceptable_tolerance << "; ";
  if (!(acceptable_iterations >= 0 && acceptable_iterations <= 1000))
    err << "acceptable_iterations must be in [0, 1000], got " << acceptable_iterations << "; ";
  if (!(max_seconds > 0.0 && max_seconds <= 86400.0))
    err << "max_seconds must be in (0, 86400], got " << max_seconds << "; ";
  if (search_generations < 0) err << "search_generations must be >= 0 (0: the method's), got " << search_generations << "; ";
  if (!(extremal_epsilon >= 1e-8 && extremal_epsilon <= 1.0))
    err << "extremal_epsilon must be in [1e-8, 1], got " << extremal_epsilon << "; ";
  if (extremal_intervals < 1 || extremal_intervals > 2000)
    err << "extremal_intervals must be in [1, 2000], got " << extremal_intervals << "; ";
  if (extremal_substeps < 1 || extremal_substeps > 100000)
    err << "extremal_substeps must be in [1, 100000], got " << extremal_substeps << "; ";
  if (screen_intervals < 0 || screen_intervals > transcription.intervals)
    err << "screen_intervals must be in [0, intervals = " << transcription.intervals << "] (0: automatic), got "
        << screen_intervals << "; ";
  if (screen_intervals == 1) err << "screen_intervals must not be 1 (a grid needs 2 intervals), got 1; ";
  if (rollout_starts < 0 || rollout_starts > 16) err << "rollout_starts must be in [0, 16], got " << rollout_starts << "; ";
  if (screen_limit < 0 || screen_limit > 1000) err << "screen_limit must be in [0, 1000] (0: all), got " << screen_limit << "; ";
  if (screen_iterations < 0 || screen_iterations > 1000000)
    err << "screen_iterations must be in [0, 1000000] (0: max_iterations), got " << screen_iterations << "; ";
  if (screen_probe_iterations < 0 || screen_probe_iterations > 1000000)
    err << "screen_probe_iterations must be in [0, 1000000] (0: no probe), got " << screen_probe_iterations << "; ";
  if (processes < 1 || processes > 256) err << "processes must be in [1, 256], got " << processes << "; ";
  if (finalists < 1 || finalists > 64) err << "finalists must be in [1, 64], got " << finalists << "; ";
  if (!(finalist_gap >= 0.0 && finalist_gap <= 10.0)) err << "finalist_gap must be in [0, 10], got " << finalist_gap << "; ";
  if (margin_rounds < 0 || margin_rounds > 10) err << "margin_rounds must be in [0, 10], got " << margin_rounds << "; ";
  if (mesh_rounds < 0 || mesh_rounds > 6) err << "mesh_rounds must be in [0, 6], got " << mesh_rounds << "; ";
  const std::string s = err.str();
  if (why) *why = s.empty() ? "" : s.substr(0, s.size() - 2);
  return s.empty();
}

namespace {
std::vector<double> as_vector(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }
Eigen::VectorXd as_eigen(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}
}  // namespace

std::string to_bytes(const NlpSolution& s) {
  ByteWriter w;
  w.put(s.route).put(s.search_value).put(static_cast<long long>(s.status));
  w.put(static_cast<long long>(s.iterations)).put(s.seconds).put(s.margin);
  w.put(s.t_f).put(s.p_phi).put(s.p_chi).put(s.J).put(s.constraint_violation);
  w.put(as_vector(s.z)).put(as_vector(s.duals.constraints)).put(as_vector(s.duals.lower));
  w.put(as_vector(s.duals.upper)).put(s.message);
  w.put(static_cast<long long>(s.point_constraints.size()));
  for (const std::vector<int>& list : s.point_constraints) w.put(std::vector<double>(list.begin(), list.end()));
  return w.take();
}

NlpSolution nlp_solution_from_bytes(const std::string& bytes) {
  ByteReader r(bytes);
  NlpSolution s;
  s.route = r.text();
  s.search_value = r.real();
  const long long status = r.integer();
  if (status < 0 || status >= static_cast<long long>(EnumNames<NlpStatus>::table.size()))
    throw std::runtime_error("an NLP solution record has an unknown status");
  s.status = static_cast<NlpStatus>(status);
  s.iterations = static_cast<int>(r.integer());
  s.seconds = r.real();
  s.margin = r.real();
  s.t_f = r.real();
  s.p_phi = r.real();
  s.p_chi = r.real();
  s.J = r.real();
  s.constraint_violation = r.real();
  s.z = as_eigen(r.reals());
  s.duals.constraints = as_eigen(r.reals());
  s.duals.lower = as_eigen(r.reals());
  s.duals.upper = as_eigen(r.reals());
  s.message = r.text();
  const long long points = r.integer();
  if (points < 0 || points > 2 * 5000) throw std::runtime_error("an NLP solution record has a bad working set");
  s.point_constraints.resize(static_cast<std::size_t>(points));
  for (std::vector<int>& list : s.point_constraints)
    for (double c : r.reals()) list.push_back(static_cast<int>(c));
  if (!r.done()) throw std::runtime_error("an NLP solution record has trailing bytes");
  return s;
}

bool nlp_within_limits(const ShootingTranscription& tr, std::string* why) {
  const double dimension = static_cast<double>(tr.variable_count()) + tr.constraint_count();
  const double nonzeros = static_cast<double>(tr.jacobian_structure().size()) + tr.hessian_structure().size();
  if (dimension <= limits::kMaxNlpDimension && nonzeros <= limits::kMaxNlpNonzeros) return true;
  if (why) {
    std::ostringstream s;
    s << "the NLP is too large: " << tr.variable_count() << " variables and " << tr.constraint_count()
      << " constraint rows (limit " << limits::kMaxNlpDimension << " together), " << nonzeros
      << " Jacobian and Hessian nonzeros (limit " << limits::kMaxNlpNonzeros << ")";
    *why = s.str();
  }
  return false;
}

Eigen::VectorXd guess_from_trajectory(const ShootingTranscription& tr, const Trajectory& traj) {
  const Problem& p = tr.problem();
  const int n = p.group.state_size(), m = p.group.control_size(), N = tr.intervals();
  Eigen::VectorXd z = Eigen::VectorXd::Zero(tr.variable_count());
  const auto& rows = traj.rows;
  const double t_f = rows.empty() ? 1.0 : std::max(rows.back()[0], 1e-3);
  z[tr.time_index()] = std::clamp(t_f, tr.settings().t_f_lower, tr.settings().t_f_upper);
  if (rows.empty()) {
    for (int k = 0; k <= N; ++k) z.segment(tr.state_index(k), n) = p.group.initial_state();
    return z;
  }
  // States: linear interpolation between samples. Controls: the mean over the interval's samples
  // (a chattering sliding mode of the PMP search becomes its average, which is what it effects).
  std::size_t r = 0;
  for (int k = 0; k <= N; ++k) {
    const double t = tr.node_time(t_f, k);
    while (r + 1 < rows.size() && rows[r + 1][0] <= t) ++r;
    const auto& a = rows[r];
    const auto& b = rows[std::min(r + 1, rows.size() - 1)];
    const double span = b[0] - a[0];
    const double s = span > 0.0 ? std::clamp((t - a[0]) / span, 0.0, 1.0) : 0.0;
    for (int i = 0; i < n; ++i) z[tr.state_index(k) + i] = a[1 + i] + s * (b[1 + i] - a[1 + i]);
  }
  z.segment(tr.state_index(0), n) = p.group.initial_state();
  const Eigen::VectorXd ul = p.group.control_lower(), uu = p.group.control_upper();
  std::size_t first = 0;
  for (int k = 0; k < N; ++k) {
    const double t0 = tr.node_time(t_f, k), t1 = tr.node_time(t_f, k + 1);
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(m);
    int count = 0;
    while (first < rows.size() && rows[first][0] < t0) ++first;
    for (std::size_t i = first; i < rows.size() && rows[i][0] < t1; ++i, ++count)
      for (int c = 0; c < m; ++c) sum[c] += rows[i][1 + n + c];
    if (count == 0) {  // no sample inside: take the one before
      const auto& row = rows[first == 0 ? 0 : first - 1];
      for (int c = 0; c < m; ++c) sum[c] = row[1 + n + c];
      count = 1;
    }
    z.segment(tr.control_index(k), m) = (sum / count).cwiseMax(ul).cwiseMin(uu);
  }
  return z;
}

Eigen::VectorXd prolong(const ShootingTranscription& coarse, const Eigen::VectorXd& zc,
                        const ShootingTranscription& fine) {
  const int Nc = coarse.intervals(), Nf = fine.intervals();
  if (!coarse.uniform() || !fine.uniform()) return prolong_split(coarse, zc, fine);
  if (Nf % Nc != 0) return guess_from_trajectory(fine, trajectory_of(coarse, zc));
  const int r = Nf / Nc, n = coarse.problem().group.state_size(), m = coarse.problem().group.control_size();
  Eigen::VectorXd z = Eigen::VectorXd::Zero(fine.variable_count());
  z[fine.time_index()] = std::clamp(zc[coarse.time_index()], fine.settings().t_f_lower, fine.settings().t_f_upper);
  for (int k = 0; k < Nf; ++k) z.segment(fine.control_index(k), m) = zc.segment(coarse.control_index(k / r), m);
  for (int k = 0; k <= Nc; ++k) z.segment(fine.state_index(k * r), n) = zc.segment(coarse.state_index(k), n);
  // Pass p fills the p-th node inside every coarse interval from the one before it: the defect of
  // interval k is X_{k+1} − Φ(X_k), so Φ(X_k) = X_{k+1} − defect.
  Eigen::VectorXd g;
  for (int p = 1; p < r; ++p) {
    fine.evaluate(z, nullptr, nullptr, &g, nullptr);
    for (int k = 0; k < Nc; ++k) {
      const int node = k * r + p;
      z.segment(fine.state_index(node), n) -= g.segment((node - 1) * n, n);
    }
  }
  return z;
}

Eigen::VectorXd prolong_split(const ShootingTranscription& coarse, const Eigen::VectorXd& zc,
                              const ShootingTranscription& fine) {
  const int Nc = coarse.intervals(), Nf = fine.intervals();
  const int n = coarse.problem().group.state_size(), m = coarse.problem().group.control_size();
  // parent[k]: the coarse interval fine interval k lies in, when every coarse node is a fine node.
  std::vector<int> parent(Nf, -1), first(Nc + 1, -1);
  {
    int kc = 0;
    first[0] = 0;
    for (int k = 0; k < Nf; ++k) {
      const double t0 = fine.node_time(1.0, k);
      while (kc < Nc && std::abs(coarse.node_time(1.0, kc + 1) - t0) <= 1e-12) first[++kc] = k;
      if (kc >= Nc) break;
      parent[k] = kc;
    }
    if (kc < Nc && std::abs(coarse.node_time(1.0, kc + 1) - 1.0) <= 1e-12) first[++kc] = Nf;
    if (kc != Nc || std::find(parent.begin(), parent.end(), -1) != parent.end())
      return guess_from_trajectory(fine, trajectory_of(coarse, zc));
  }
  Eigen::VectorXd z = Eigen::VectorXd::Zero(fine.variable_count());
  z[fine.time_index()] = std::clamp(zc[coarse.time_index()], fine.settings().t_f_lower, fine.settings().t_f_upper);
  for (int k = 0; k < Nf; ++k) z.segment(fine.control_index(k), m) = zc.segment(coarse.control_index(parent[k]), m);
  for (int k = 0; k <= Nc; ++k) z.segment(fine.state_index(first[k]), n) = zc.segment(coarse.state_index(k), n);
  // Pass p fills the p-th fine node inside every coarse interval from the one before it (as prolong).
  int most = 0;
  for (int k = 0; k < Nc; ++k) most = std::max(most, first[k + 1] - first[k]);
  Eigen::VectorXd g;
  for (int p = 1; p < most; ++p) {
    fine.evaluate(z, nullptr, nullptr, &g, nullptr);
    for (int k = 0; k < Nc; ++k) {
      const int node = first[k] + p;
      if (node >= first[k + 1]) continue;
      z.segment(fine.state_index(node), n) -= g.segment((node - 1) * n, n);
    }
  }
  return z;
}

Trajectory trajectory_of(const ShootingTranscription& tr, const Eigen::VectorXd& z) {
  const Problem& p = tr.problem();
  const int n = p.group.state_size(), m = p.group.control_size(), N = tr.intervals();
  Trajectory t;
  t.state_size = n;
  t.control_size = m;
  const double t_f = z[tr.time_index()];
  for (int k = 0; k <= N; ++k) {
    std::vector<double> row(1 + n + m);
    row[0] = tr.node_time(t_f, k);
    for (int i = 0; i < n; ++i) row[1 + i] = z[tr.state_index(k) + i];
    const int uk = std::min(k, N - 1);
    for (int c = 0; c < m; ++c) row[1 + n + c] = z[tr.control_index(uk) + c];
    t.rows.push_back(std::move(row));
  }
  return t;
}

namespace {

using Ipopt::Index;
using Ipopt::Number;

// The transcription as IPOPT's TNLP. Values and derivatives at a point are computed together
// (the sensitivities serve the gradient and the Jacobian) and cached until the point changes.
class TranscriptionNlp final : public Ipopt::TNLP {
 public:
  TranscriptionNlp(const ShootingTranscription& tr, const Eigen::VectorXd& z0, const StopRequest& stop,
                   const NlpDuals* duals)
      : tr_(tr), z0_(z0), stop_(stop), duals_(duals && duals->fits(tr) ? *duals : NlpDuals{}) {}
  bool warm_duals() const { return duals_.fits(tr_); }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = tr_.variable_count();
    m = tr_.constraint_count();
    nnz_jac = static_cast<Index>(tr_.jacobian_structure().size());
    nnz_h = static_cast<Index>(tr_.hessian_structure().size());
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
    Eigen::VectorXd zl, zu, gl_, gu_;
    tr_.bounds(zl, zu, gl_, gu_);
    std::copy(zl.data(), zl.data() + n, xl);
    std::copy(zu.data(), zu.data() + n, xu);
    std::copy(gl_.data(), gl_.data() + m, gl);
    std::copy(gu_.data(), gu_.data() + m, gu);
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U, Index m,
                          bool init_lambda, Number* lambda) override {
    if (init_x) std::copy(z0_.data(), z0_.data() + n, x);
    if ((init_z || init_lambda) && !warm_duals()) return false;  // asked only when warm_duals()
    if (init_z) {
      std::copy(duals_.lower.data(), duals_.lower.data() + n, z_L);
      std::copy(duals_.upper.data(), duals_.upper.data() + n, z_U);
    }
    if (init_lambda) std::copy(duals_.constraints.data(), duals_.constraints.data() + m, lambda);
    return true;
  }
  bool eval_f(Index n, const Number* x, bool new_x, Number& f) override {
    if (!update(n, x, new_x)) return false;
    f = f_;
    return true;
  }
  bool eval_grad_f(Index n, const Number* x, bool new_x, Number* grad) override {
    if (!update(n, x, new_x)) return false;
    std::copy(grad_.data(), grad_.data() + n, grad);
    return true;
  }
  bool eval_g(Index n, const Number* x, bool new_x, Index m, Number* g) override {
    if (!update(n, x, new_x)) return false;
    std::copy(g_.data(), g_.data() + m, g);
    return true;
  }
  bool eval_jac_g(Index n, const Number* x, bool new_x, Index, Index nele, Index* rows, Index* cols,
                  Number* values) override {
    if (!values) {
      const auto& s = tr_.jacobian_structure();
      for (Index i = 0; i < nele; ++i) {
        rows[i] = s[i].row;
        cols[i] = s[i].col;
      }
      return true;
    }
    if (!update(n, x, new_x)) return false;
    std::copy(jac_.begin(), jac_.end(), values);
    return true;
  }
  bool eval_h(Index n, const Number* x, bool, Number obj_factor, Index, const Number* lambda, bool, Index nele,
              Index* rows, Index* cols, Number* values) override {
    if (!values) {
      const auto& s = tr_.hessian_structure();
      for (Index i = 0; i < nele; ++i) {
        rows[i] = s[i].row;
        cols[i] = s[i].col;
      }
      return true;
    }
    tr_.hessian(Eigen::Map<const Eigen::VectorXd>(x, n), obj_factor, lambda, hess_, &stop_);
    std::copy(hess_.begin(), hess_.end(), values);
    return true;
  }
  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number, Number, Number, Number, Number, Number,
                             Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    iterations_ = iter;
    return !(stop_ && stop_());
  }
  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number* z_L, const Number* z_U,
                         Index m, const Number* g, const Number* lambda, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    status_ = status;
    z_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    solution_duals_.constraints = Eigen::Map<const Eigen::VectorXd>(lambda, m);
    solution_duals_.lower = Eigen::Map<const Eigen::VectorXd>(z_L, n);
    solution_duals_.upper = Eigen::Map<const Eigen::VectorXd>(z_U, n);
    Eigen::VectorXd zl, zu, gl, gu;
    tr_.bounds(zl, zu, gl, gu);
    violation_ = 0.0;
    for (Index i = 0; i < m; ++i) violation_ = std::max({violation_, gl[i] - g[i], g[i] - gu[i]});
  }

  Ipopt::SolverReturn status() const { return status_; }
  const Eigen::VectorXd& solution() const { return z_; }
  const NlpDuals& duals() const { return solution_duals_; }
  double violation() const { return violation_; }
  int iterations() const { return iterations_; }

 private:
  bool update(Index n, const Number* x, bool new_x) {
    if (new_x || !valid_) {
      const Eigen::VectorXd z = Eigen::Map<const Eigen::VectorXd>(x, n);
      valid_ = tr_.evaluate(z, &f_, &grad_, &g_, &jac_);
    }
    return valid_;
  }

  const ShootingTranscription& tr_;
  Eigen::VectorXd z0_;
  StopRequest stop_;
  bool valid_ = false;
  double f_ = 0.0;
  Eigen::VectorXd grad_, g_;
  std::vector<double> jac_, hess_;
  Ipopt::SolverReturn status_ = Ipopt::UNASSIGNED;
  NlpDuals duals_;  // the starting multipliers (empty: IPOPT's own initialisation)
  Eigen::VectorXd z_;
  NlpDuals solution_duals_;
  double violation_ = 0.0;
  int iterations_ = 0;
};

NlpStatus nlp_status_of(Ipopt::SolverReturn s) {
  switch (s) {
    case Ipopt::SUCCESS: return NlpStatus::kOptimal;
    case Ipopt::MAXITER_EXCEEDED: return NlpStatus::kIterationLimit;
    case Ipopt::CPUTIME_EXCEEDED: return NlpStatus::kTimeLimit;
    case Ipopt::STOP_AT_TINY_STEP: return NlpStatus::kTinyStep;
    case Ipopt::STOP_AT_ACCEPTABLE_POINT: return NlpStatus::kAcceptable;
    case Ipopt::LOCAL_INFEASIBILITY: return NlpStatus::kLocallyInfeasible;
    case Ipopt::USER_REQUESTED_STOP: return NlpStatus::kInterrupted;
    case Ipopt::FEASIBLE_POINT_FOUND: return NlpStatus::kFeasiblePoint;
    case Ipopt::DIVERGING_ITERATES: return NlpStatus::kDiverging;
    case Ipopt::RESTORATION_FAILURE: return NlpStatus::kRestorationFailure;
    case Ipopt::ERROR_IN_STEP_COMPUTATION: return NlpStatus::kStepComputationError;
    case Ipopt::INVALID_NUMBER_DETECTED: return NlpStatus::kInvalidNumber;
    case Ipopt::TOO_FEW_DEGREES_OF_FREEDOM: return NlpStatus::kTooFewDegreesOfFreedom;
    case Ipopt::INVALID_OPTION: return NlpStatus::kInvalidOption;
    case Ipopt::OUT_OF_MEMORY: return NlpStatus::kOutOfMemory;
    case Ipopt::INTERNAL_ERROR: return NlpStatus::kInternalError;
    case Ipopt::UNASSIGNED: return NlpStatus::kNotRun;
  }
  return NlpStatus::kInternalError;
}

// MUMPS, IPOPT's linear solver here, keeps global state: one solve at a time per process.
std::mutex& ipopt_mutex() {
  static std::mutex m;
  return m;
}

// MUMPS factors through BLAS; OpenBLAS gives each of its threads (one per core by default) a
// 128 MiB buffer, and under a memory limit it retries a failed buffer for ever. The solves are one
// at a time and the transcription has its own workers, so BLAS runs on the calling thread alone.
void single_threaded_blas() {
  static const bool done = [] {
    using SetThreads = void (*)(int);
    if (auto set = reinterpret_cast<SetThreads>(::dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) set(1);
    return true;
  }();
  (void)done;
}

}  // namespace

NlpSolution solve_transcription(const ShootingTranscription& tr, const Eigen::VectorXd& z0,
                                    const NlpOptions& settings, const StopRequest& stop, StartKind kind,
                                    const NlpDuals* duals) {
  const auto start = std::chrono::steady_clock::now();
  NlpSolution out;
  out.margin = tr.settings().margin;
  if (std::string why; !nlp_within_limits(tr, &why)) {  // never ask MUMPS for more than the documented bound
    out.status = NlpStatus::kTooLarge;
    out.message = why;
    return out;
  }
  Ipopt::SmartPtr<TranscriptionNlp> nlp = new TranscriptionNlp(tr, z0, stop, duals);
  {
    std::lock_guard<std::mutex> lock(ipopt_mutex());
    single_threaded_blas();
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    auto opt = app->Options();
    opt->SetStringValue("sb", "yes");
    opt->SetIntegerValue("print_level", 0);
    opt->SetIntegerValue("max_iter", settings.max_iterations);
    opt->SetNumericValue("tol", settings.tolerance);
    opt->SetNumericValue("max_cpu_time", settings.max_seconds);
    if (settings.acceptable_iterations > 0) {
      opt->SetNumericValue("acceptable_tol", std::max(settings.acceptable_tolerance, settings.tolerance));
      opt->SetIntegerValue("acceptable_iter", settings.acceptable_iterations);
      // IPOPT's own acceptable defect and complementarity (1e-2 each) would accept a trajectory that
      // does not close its intervals: an acceptable point must be nearly as feasible as an optimal one.
      opt->SetNumericValue("acceptable_constr_viol_tol", 1e-6);
      opt->SetNumericValue("acceptable_compl_inf_tol", 1e-6);
    } else {
      opt->SetIntegerValue("acceptable_iter", 0);  // IPOPT's 0: never stop at an acceptable point
    }
    if (kind != StartKind::kCold) {
      const bool resume = kind == StartKind::kResume && nlp->warm_duals();
      opt->SetStringValue("mu_strategy", "monotone");
      opt->SetNumericValue("mu_init", resume ? 1e-9 : kind == StartKind::kWarm ? 1e-3 : 1e-6);
    } else {
      opt->SetStringValue("mu_strategy", "adaptive");
    }
    // MUMPS's automatic ordering picks SCOTCH for the big full-grid systems, and SCOTCH's random
    // generator carries its state from one ordering to the next: a solve's result depended on the
    // orderings its process had made before (one 16-robot start converged in 52–68 iterations from
    // run to run). AMF carries no state and was measured as fast as the automatic choice or faster
    // (docs/performance.md, "The linear solver's ordering").
    opt->SetIntegerValue("mumps_pivot_order", 2);
    opt->SetNumericValue("bound_push", 1e-6);  // the guess's controls often sit on their bounds
    opt->SetNumericValue("bound_frac", 1e-6);
    if (nlp->warm_duals()) {
      // A primal-dual point of a nearby problem: IPOPT's warm-start pushes (1e-3 by default) would
      // move it off the contacts it touches, the same as bound_push above.
      opt->SetStringValue("warm_start_init_point", "yes");
      for (const char* push : {"warm_start_bound_push", "warm_start_bound_frac", "warm_start_slack_bound_push",
                               "warm_start_slack_bound_frac", "warm_start_mult_bound_push"})
        opt->SetNumericValue(push, 1e-6);
    }
    // IPOPT's Initialize() reads ./ipopt.opt when one is there: a file left in the user's working
    // directory would change every solve without a word. The solver's options are the ones set
    // above, from NlpOptions, and nothing else ("" skips the file).
    if (app->Initialize(std::string()) != Ipopt::Solve_Succeeded) {
      out.status = NlpStatus::kInvalidOption;
      out.message = "IPOPT could not be initialised";
      return out;
    }
    app->OptimizeTNLP(nlp);
  }
  out.status = nlp_status_of(nlp->status());
  out.iterations = nlp->iterations();
  out.z = nlp->solution();
  out.duals = nlp->duals();
  out.constraint_violation = nlp->violation();
  if (out.z.size() == tr.variable_count()) {
    out.t_f = out.z[tr.time_index()];
    tr.penalty_integrals(out.z, &out.p_phi, &out.p_chi);
    out.J = weighted_cost(tr.problem().cost, out.t_f, 0.0, out.p_phi, out.p_chi).J;  // X_N = x_f: Σδ = 0
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::ostringstream msg;
  msg << "IPOPT " << to_string(out.status) << " after " << out.iterations << " iterations, max constraint violation "
      << out.constraint_violation;
  out.message = msg.str();
  return out;
}

}  // namespace ocp_group
