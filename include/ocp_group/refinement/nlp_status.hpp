#pragma once
// How one NLP solve of the refinement ended: IPOPT's return codes, and the refinement's own
// (a solve not run, one that failed before IPOPT, one refused as too large). The names are the
// summary's `status` and `screen_status` values.
#include <array>
#include <utility>

#include "ocp_group/support/enum_names.hpp"

namespace ocp_group {

enum class NlpStatus {
  kNotRun,                  // no solve (screened out, or cut by a stop)
  kFailed,                  // the solve ended without a result (a worker process lost)
  kTooLarge,                // refused: beyond the documented NLP size (support/work_limits.hpp)
  kInvalidOption,           // IPOPT could not be initialised
  kOptimal,                 // IPOPT: SUCCESS
  kAcceptable,              // IPOPT: STOP_AT_ACCEPTABLE_POINT
  kIterationLimit,          // IPOPT: MAXITER_EXCEEDED
  kTimeLimit,               // IPOPT: CPUTIME_EXCEEDED
  kTinyStep,                // IPOPT: STOP_AT_TINY_STEP
  kLocallyInfeasible,       // IPOPT: LOCAL_INFEASIBILITY
  kInterrupted,             // IPOPT: USER_REQUESTED_STOP (our stop request)
  kFeasiblePoint,           // IPOPT: FEASIBLE_POINT_FOUND
  kDiverging,               // IPOPT: DIVERGING_ITERATES
  kRestorationFailure,      // IPOPT: RESTORATION_FAILURE
  kStepComputationError,    // IPOPT: ERROR_IN_STEP_COMPUTATION
  kInvalidNumber,           // IPOPT: INVALID_NUMBER_DETECTED
  kTooFewDegreesOfFreedom,  // IPOPT: TOO_FEW_DEGREES_OF_FREEDOM
  kOutOfMemory,             // IPOPT: OUT_OF_MEMORY
  kInternalError,           // IPOPT: INTERNAL_ERROR, or a code this build does not know
};

template <>
struct EnumNames<NlpStatus> {
  static constexpr std::array<std::pair<NlpStatus, const char*>, 19> table{{
      {NlpStatus::kNotRun, "not_run"},
      {NlpStatus::kFailed, "failed"},
      {NlpStatus::kTooLarge, "too_large"},
      {NlpStatus::kInvalidOption, "invalid_option"},
      {NlpStatus::kOptimal, "optimal"},
      {NlpStatus::kAcceptable, "acceptable"},
      {NlpStatus::kIterationLimit, "iteration_limit"},
      {NlpStatus::kTimeLimit, "time_limit"},
      {NlpStatus::kTinyStep, "tiny_step"},
      {NlpStatus::kLocallyInfeasible, "locally_infeasible"},
      {NlpStatus::kInterrupted, "interrupted"},
      {NlpStatus::kFeasiblePoint, "feasible_point"},
      {NlpStatus::kDiverging, "diverging"},
      {NlpStatus::kRestorationFailure, "restoration_failure"},
      {NlpStatus::kStepComputationError, "step_computation_error"},
      {NlpStatus::kInvalidNumber, "invalid_number"},
      {NlpStatus::kTooFewDegreesOfFreedom, "too_few_degrees_of_freedom"},
      {NlpStatus::kOutOfMemory, "out_of_memory"},
      {NlpStatus::kInternalError, "internal_error"},
  }};
};
inline const char* to_string(NlpStatus status) { return enum_name(status); }

// A solve stopped at IPOPT's iteration or time limit: its iterate may still be usable.
inline bool at_limit(NlpStatus s) { return s == NlpStatus::kIterationLimit || s == NlpStatus::kTimeLimit; }

}  // namespace ocp_group
