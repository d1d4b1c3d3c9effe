#pragma once
/// Outcome of a numerical fit (SPEC P5) as data, not as an exception
/// (STYLE "three kinds of failure"). NLopt's result codes are mapped here
/// once: NLopt counts MAXEVAL_REACHED and MAXTIME_REACHED as success, this
/// project does not, since the optimiser stopped before its tolerances were met.

#include <string>

namespace terramob {

enum class FitStatus {
  kConverged,     ///< NLopt met a tolerance and the residual check passed
  kNotConverged,  ///< stopped early (evaluation or time budget, round-off) or failed the residual
                  ///< check
  kFailed         ///< NLopt reported a failure (invalid arguments, out of memory, forced stop)
};

/// "converged", "not-converged", "failed" (the text written to reports).
const char* ToString(FitStatus status);

/// Maps an NLopt result code (nlopt_result / nlopt::result as int) to a status:
/// SUCCESS, STOPVAL_REACHED, FTOL_REACHED, XTOL_REACHED -> kConverged;
/// MAXEVAL_REACHED, MAXTIME_REACHED, ROUNDOFF_LIMITED -> kNotConverged;
/// FAILURE, INVALID_ARGS, OUT_OF_MEMORY, FORCED_STOP and unknown codes -> kFailed.
/// The caller still checks the residual (see MinimizeFromStarts).
FitStatus FitStatusFromNlopt(int nlopt_result);

/// NLopt's name of a result code ("XTOL_REACHED", ...), "UNKNOWN(<code>)" otherwise.
std::string NloptResultName(int nlopt_result);

}  // namespace terramob
