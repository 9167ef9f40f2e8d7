#include "libmatch/energy/elastic_params.h"

#include <cmath>
#include <string>

#include "libmatch/util/error.h"

namespace libmatch {
namespace {

void RequireNonNegative(double value, const char* name) {
  if (!std::isfinite(value) || value < 0.0)
    throw InputError(std::string("ElasticParams.") + name + " must be finite and >= 0, got " +
                     std::to_string(value));
}

}  // namespace

void ElasticParams::Check() const {
  RequireNonNegative(alpha, "alpha");
  RequireNonNegative(eta, "eta");
  RequireNonNegative(mu, "mu");
  RequireNonNegative(lambda, "lambda");
  RequireNonNegative(fold_weight, "fold_weight");
  if (!(mismatch_tangential > 0.0 && mismatch_tangential <= 1.0))
    throw InputError("ElasticParams.mismatch_tangential must lie in (0, 1], got " +
                     std::to_string(mismatch_tangential));
  if (!std::isfinite(fold_margin) || fold_margin > 1.0)
    throw InputError("ElasticParams.fold_margin must be finite and <= 1, got " +
                     std::to_string(fold_margin));
  if (mu == 0.0 && lambda == 0.0) throw InputError("ElasticParams: mu and lambda are both 0");
  if (!(epsilon > 0.0 && epsilon < std::exp(-1.0)))
    throw InputError("ElasticParams.epsilon must lie in (0, 1/e), got " + std::to_string(epsilon));
}

}  // namespace libmatch
