#pragma once
// The shaped-term kernel of dm_control (suite/utils/rewards.py): Tolerance(x, bounds, margin,
// sigmoid, value_at_margin) is 1 inside [lower, upper] and falls off outside, reaching
// value_at_margin at distance `margin` from the nearest bound. Always in [0, 1].
// The Walker tasks of the reference use plain linear terms (tasks.md 3.2), so none of them calls
// this yet; it is here for tasks that shape with bounded terms.
#include <string>

namespace sb::env {

enum class Sigmoid {
  kGaussian,
  kHyperbolic,
  kLongTail,
  kReciprocal,
  kCosine,
  kLinear,
  kQuadratic,
  kTanhSquared
};

// Parses "gaussian", "linear", ... (dm_control's names); throws InputError listing them.
Sigmoid ParseSigmoid(const std::string& name);
const char* SigmoidName(Sigmoid s);

struct Bounds {
  double lower = 0.0;
  double upper = 0.0;
};

// Throws InputError if lower > upper, margin < 0 or non-finite, or value_at_margin outside (0, 1)
// (for kLinear, kQuadratic and kCosine [0, 1) is allowed, as in dm_control).
double Tolerance(double x, Bounds bounds, double margin = 0.0, Sigmoid sigmoid = Sigmoid::kGaussian,
                 double value_at_margin = 0.1);

}  // namespace sb::env
