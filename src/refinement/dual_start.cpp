#include "ocp_group/refinement/dual_start.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace ocp_group {

namespace {

constexpr double kSameTime = 1e-12;  // node times on the unit horizon (t_f = 1)

// The constraint points of a grid (nodes 1 … N−1 and the N midpoints, as ConstraintRows orders
// them): each one's time on the unit horizon, the time it stands for (half the spacing to each
// neighbouring point) and its index in ConstraintRows.
struct GridPoint {
  double time = 0.0, weight = 0.0;
  int point = 0;
};

std::vector<GridPoint> grid_points(const ShootingTranscription& tr) {
  const int N = tr.intervals();
  const ConstraintRows& rows = tr.rows();
  std::vector<GridPoint> out;
  out.reserve(2 * N - 1);
  for (int k = 0; k < N; ++k) {
    const double h = tr.interval_share(k), t0 = tr.node_time(1.0, k);
    if (k > 0) out.push_back({t0, 0.25 * (tr.interval_share(k - 1) + h), rows.node_point(k)});
    out.push_back({t0 + 0.5 * h, 0.5 * h, rows.midpoint_point(k)});
  }
  return out;  // in time order: mid 0, node 1, mid 1, …
}

double check_point_time(const ShootingTranscription& tr, const CheckPoint& c) {
  return tr.node_time(1.0, c.interval) + c.fraction * tr.interval_share(c.interval);
}

// parent[f]: the coarse interval fine interval f lies in; empty unless every coarse node is a fine node.
std::vector<int> coarse_parents(const ShootingTranscription& coarse, const ShootingTranscription& fine) {
  const int Nc = coarse.intervals(), Nf = fine.intervals();
  std::vector<int> parent(Nf);
  int kc = 0;
  for (int f = 0; f < Nf; ++f) {
    const double t0 = fine.node_time(1.0, f);
    while (kc + 1 < Nc && coarse.node_time(1.0, kc + 1) <= t0 + kSameTime) ++kc;
    parent[f] = kc;
    const bool starts_coarse = f == 0 || parent[f - 1] != kc;
    if (starts_coarse && std::abs(coarse.node_time(1.0, kc) - t0) > kSameTime) return {};
  }
  if (parent.back() != Nc - 1) return {};
  return parent;
}

// Variables: X_0 (fixed) and t_f keep theirs; a control's is shared by length.
void prolong_bounds(const ShootingTranscription& coarse, const NlpDuals& duals, const ShootingTranscription& fine,
                    const std::vector<int>& parent, NlpDuals& out) {
  const Group& g = coarse.problem().group;
  const int n = g.state_size(), m = g.control_size();
  out.lower.segment(fine.state_index(0), n) = duals.lower.segment(coarse.state_index(0), n);
  out.upper.segment(fine.state_index(0), n) = duals.upper.segment(coarse.state_index(0), n);
  out.lower[fine.time_index()] = duals.lower[coarse.time_index()];
  out.upper[fine.time_index()] = duals.upper[coarse.time_index()];
  for (int f = 0; f < fine.intervals(); ++f) {
    const int k = parent[f];
    const double share = fine.interval_share(f) / coarse.interval_share(k);
    out.lower.segment(fine.control_index(f), m) = share * duals.lower.segment(coarse.control_index(k), m);
    out.upper.segment(fine.control_index(f), m) = share * duals.upper.segment(coarse.control_index(k), m);
  }
}

// Defects: the costate at the end node, interpolated inside a coarse interval between its ends'
// (interval 0's start has no defect before it: its end's costate stands for it).
void prolong_defects(const ShootingTranscription& coarse, const NlpDuals& duals, const ShootingTranscription& fine,
                     const std::vector<int>& parent, NlpDuals& out) {
  const int n = coarse.problem().group.state_size();
  const ConstraintRows& cr = coarse.rows();
  const ConstraintRows& fr = fine.rows();
  for (int f = 0; f < fine.intervals(); ++f) {
    const int k = parent[f];
    const double t0 = coarse.node_time(1.0, k), h = coarse.interval_share(k);
    const auto end = duals.constraints.segment(cr.defects + k * n, n);
    const auto begin = duals.constraints.segment(cr.defects + std::max(k - 1, 0) * n, n);
    const double t = fine.node_time(1.0, f + 1);
    if (std::abs(t - coarse.node_time(1.0, k + 1)) <= kSameTime) {  // the coarse interval's end node
      out.constraints.segment(fr.defects + f * n, n) = end;
      continue;
    }
    const double theta = std::clamp((t - t0) / h, 0.0, 1.0);
    out.constraints.segment(fr.defects + f * n, n) = (1.0 - theta) * begin + theta * end;
  }
  out.constraints.segment(fr.terminal, n) = duals.constraints.segment(cr.terminal, n);
}

// Node and midpoint rows: density from the nearest coarse point, times the fine point's weight.
void prolong_point_rows(const ShootingTranscription& coarse, const NlpDuals& duals, const ShootingTranscription& fine,
                        NlpDuals& out) {
  const ConstraintRows& cr = coarse.rows();
  const ConstraintRows& fr = fine.rows();
  const std::vector<GridPoint> from = grid_points(coarse), to = grid_points(fine);
  for (const GridPoint& q : to) {
    const auto after = std::lower_bound(from.begin(), from.end(), q.time,
                                        [](const GridPoint& a, double t) { return a.time < t; });
    const GridPoint* near = after == from.end() ? &from.back() : &*after;
    if (after != from.begin() && (after == from.end() || q.time - (after - 1)->time < after->time - q.time))
      near = &*(after - 1);
    const double scale = q.weight / near->weight;
    // The same constraint's row there (the working sets may differ): both lists increase.
    const std::span<const int> have = cr.constraints_at(near->point), want = fr.constraints_at(q.point);
    std::size_t a = 0;
    for (std::size_t i = 0; i < want.size(); ++i) {
      while (a < have.size() && have[a] < want[i]) ++a;
      if (a < have.size() && have[a] == want[i])
        out.constraints[fr.first[q.point] + static_cast<int>(i)] =
            scale * duals.constraints[cr.first[near->point] + static_cast<int>(a)];
    }
  }
}

// Check points: the same point keeps its multiplier; a new one starts at 0.
void prolong_check_points(const ShootingTranscription& coarse, const NlpDuals& duals,
                          const ShootingTranscription& fine, NlpDuals& out) {
  const std::vector<CheckPoint>& old_points = coarse.settings().check_points;
  const std::vector<CheckPoint>& new_points = fine.settings().check_points;
  struct Timed {
    int constraint;
    double time;
    int index;
  };
  std::vector<Timed> old_timed;
  old_timed.reserve(old_points.size());
  for (std::size_t j = 0; j < old_points.size(); ++j)
    old_timed.push_back({old_points[j].constraint, check_point_time(coarse, old_points[j]), static_cast<int>(j)});
  const auto before = [](const Timed& a, const Timed& b) {
    return a.constraint != b.constraint ? a.constraint < b.constraint : a.time < b.time;
  };
  std::sort(old_timed.begin(), old_timed.end(), before);
  for (std::size_t i = 0; i < new_points.size(); ++i) {
    const Timed key{new_points[i].constraint, check_point_time(fine, new_points[i]) - kSameTime, 0};
    const auto at = std::lower_bound(old_timed.begin(), old_timed.end(), key, before);
    if (at != old_timed.end() && at->constraint == key.constraint && at->time <= key.time + 2.0 * kSameTime)
      out.constraints[fine.rows().extra_row(static_cast<int>(i))] = duals.constraints[coarse.rows().extra_row(at->index)];
  }
}

}  // namespace

NlpDuals prolong_duals(const ShootingTranscription& coarse, const NlpDuals& duals, const ShootingTranscription& fine) {
  if (!duals.fits(coarse) || coarse.settings().mode != fine.settings().mode || fine.intervals() < coarse.intervals())
    return {};
  const std::vector<int> parent = coarse_parents(coarse, fine);
  if (parent.empty()) return {};
  NlpDuals out;
  out.constraints = Eigen::VectorXd::Zero(fine.constraint_count());
  out.lower = Eigen::VectorXd::Zero(fine.variable_count());
  out.upper = Eigen::VectorXd::Zero(fine.variable_count());
  prolong_bounds(coarse, duals, fine, parent, out);
  prolong_defects(coarse, duals, fine, parent, out);
  if (fine.settings().mode != ConstraintMode::kHard || coarse.rows().per_point == 0) return out;
  prolong_point_rows(coarse, duals, fine, out);
  prolong_check_points(coarse, duals, fine, out);
  return out;
}

}  // namespace ocp_group
