#pragma once
// Bounds on the work one accepted problem can ask for (docs/problem-format.md, "Limits"). Every
// setting that multiplies work is checked against these before anything runs, so every accepted
// problem finishes in bounded time and memory, and a refusal names the limit.
namespace ocp_group::limits {

// t⁺ + the upper time shift: the longest simulation. The verification samples every 1e-3 s, so
// this also bounds its rows to 1e6.
inline constexpr double kMaxHorizon = 1000.0;
// Integrator steps (RK4), early-stop checks and trajectory rows of one evaluation.
inline constexpr double kMaxSamplesPerEvaluation = 1e6;
// Nodes per control component of the direct method (K).
inline constexpr double kMaxDirectNodes = 10000;
// Walk steps per individual and generation (n_s).
inline constexpr double kMaxStepsPerWalk = 1e6;
inline constexpr int kMaxPopulation = 100000;
// population × search dimension: the numbers the optimizer holds (three copies of each).
inline constexpr double kMaxPopulationNumbers = 1e7;
// H + G·H·n_s: the evaluations of an unstopped run.
inline constexpr double kMaxPlannedEvaluations = 1e15;
// CVODE steps per evaluation.
inline constexpr long kMaxCvodeSteps = 100000000;
// A problem file larger than this is refused before it is read.
inline constexpr long kMaxProblemFileBytes = 1 << 20;
// YAML nesting depth of a problem file, and its nodes counted with aliases expanded.
inline constexpr int kMaxNestingDepth = 32;
inline constexpr long kMaxYamlNodes = 1000000;

// The extremal stage: shooting arcs × RK4 substeps, the samples it records and writes as rows (12.5
// times the default 40 × 200), and those samples' numbers (states, costates, controls, σ).
inline constexpr double kMaxExtremalSamples = 1e5;
inline constexpr double kMaxExtremalNumbers = 2e7;
// The refinement's NLP on the full grid: variables + constraint rows (the KKT system's dimension),
// and the nonzeros of its constraint Jacobian and Hessian, which bound what MUMPS is asked to hold
// (its factor is a small multiple of them for the block-banded KKT system of multiple shooting).
inline constexpr double kMaxNlpDimension = 2e5;
inline constexpr double kMaxNlpNonzeros = 5e6;

// The address space the command needs at least (its threads' malloc arenas, BLAS's 128 MiB buffer
// per thread, which under a tighter limit OpenBLAS retries for ever): a smaller `ulimit -v` is
// refused at the start, exit 2, instead of hanging or crashing in the linear solver.
inline constexpr long long kMinAddressSpaceBytes = 1LL << 30;

}  // namespace ocp_group::limits
