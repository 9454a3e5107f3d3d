#pragma once
// The default run's second way to a trajectory that keeps the constraints, for a group whose hard
// problem does not get there (hard_refinement.hpp's hard_from_soft): the soft problem again, on
// the same grid, with the penalty weights a and b raised, from the soft optimum that broke the
// tolerance. A heavier penalty pulls the optimum out of the obstacles it cut (its cut shrinks
// with the weight), at the price of a t_f a little above the penalised one; the result is a soft
// solution and is judged as one, by the replay and the problem's tolerance.
//
// Why not always the hard problem: at 32 robots its solve from the soft optimum stopped at IPOPT's
// 60 s limit still 0.7 inside an obstacle (an iteration 0.8 s: MUMPS's factorisation over 7,793
// inequality rows), where the soft problem with weights 10 times the problem's converged in 134
// iterations (20 s) and kept the constraints (docs/performance.md, "Hard rounds resumed, a
// weighted fallback …"). Where the hard problem finishes it comes first: it keeps them to 1e-5.
#include "ocp_group/refinement/refinement_stage.hpp"
#include "ocp_group/support/worker_pool.hpp"

namespace ocp_group {

// The weight factors the fallback tries, each from the last one's solution, until one keeps the
// constraints. A short pass through an obstacle's middle costs little penalty: one robot through
// r = 0.3 at a = 2 stayed on its straight line at 10 and 100 times the weights and went round at
// 1000 (tests/test_weighted_fallback.cpp); an eight-robot field's cut of 0.12 fell to 0.024 at 10.
inline constexpr double kFallbackWeightFactors[] = {10.0, 100.0, 1000.0, 10000.0};

// The soft problem of `from`'s grid with a and b multiplied by `factor` (relative to `problem`'s),
// solved from `from`'s solution and multipliers, resumed (StartKind::kResume: on field_08_5 65
// iterations, against 115 hot and 336 warm), with the NLP options of problem.refine, and
// verified under `problem`'s own weights: its J and its feasibility are the problem's, not the
// heavier problem's. The solve's route is `from`'s with "_weighted".
StartResult weighted_soft_solve(const Problem& problem, const StartResult& from, double factor, WorkerPool* pool,
                                const StopRequest& stop = {});

}  // namespace ocp_group
