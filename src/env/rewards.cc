#include "env/rewards.h"

#include <cmath>

#include "common/enum_names.h"
#include "common/error.h"

namespace sb::env {

namespace {

// dm_control's names, in the enum's order
constexpr EnumName<Sigmoid> kSigmoidNames[] = {
    {Sigmoid::kGaussian, "gaussian"},   {Sigmoid::kHyperbolic, "hyperbolic"},
    {Sigmoid::kLongTail, "long_tail"},  {Sigmoid::kReciprocal, "reciprocal"},
    {Sigmoid::kCosine, "cosine"},       {Sigmoid::kLinear, "linear"},
    {Sigmoid::kQuadratic, "quadratic"}, {Sigmoid::kTanhSquared, "tanh_squared"}};

// Maps a scaled distance x >= 0 to (0, 1], with f(0) = 1 and f(1) = value_at_1.
double ApplySigmoid(double x, double value_at_1, Sigmoid sigmoid) {
  switch (sigmoid) {
    case Sigmoid::kGaussian: {
      const double scale = std::sqrt(-2.0 * std::log(value_at_1));
      return std::exp(-0.5 * (x * scale) * (x * scale));
    }
    case Sigmoid::kHyperbolic: {
      const double scale = std::acosh(1.0 / value_at_1);
      return 1.0 / std::cosh(x * scale);
    }
    case Sigmoid::kLongTail: {
      const double scale = std::sqrt(1.0 / value_at_1 - 1.0);
      return 1.0 / ((x * scale) * (x * scale) + 1.0);
    }
    case Sigmoid::kReciprocal: {
      const double scale = 1.0 / value_at_1 - 1.0;
      return 1.0 / (std::abs(x) * scale + 1.0);
    }
    case Sigmoid::kCosine: {
      const double scale = std::acos(2.0 * value_at_1 - 1.0) / M_PI;
      const double scaled = x * scale;
      return std::abs(scaled) < 1.0 ? (1.0 + std::cos(M_PI * scaled)) / 2.0 : 0.0;
    }
    case Sigmoid::kLinear: {
      const double scale = 1.0 - value_at_1;
      const double scaled = x * scale;
      return std::abs(scaled) < 1.0 ? 1.0 - scaled : 0.0;
    }
    case Sigmoid::kQuadratic: {
      const double scale = std::sqrt(1.0 - value_at_1);
      const double scaled = x * scale;
      return std::abs(scaled) < 1.0 ? 1.0 - scaled * scaled : 0.0;
    }
    case Sigmoid::kTanhSquared: {
      const double scale = std::atanh(std::sqrt(1.0 - value_at_1));
      const double t = std::tanh(x * scale);
      return 1.0 - t * t;
    }
  }
  SB_CHECK(false, "unhandled sigmoid");
}

}  // namespace

const char* SigmoidName(Sigmoid s) { return NameOf(kSigmoidNames, s); }

Sigmoid ParseSigmoid(const std::string& name) {
  if (const auto s = ValueOf(kSigmoidNames, name)) return *s;
  throw InputError("sigmoid '" + name + "': unknown (expected one of " + NameList(kSigmoidNames) +
                   ")");
}

double Tolerance(double x, Bounds bounds, double margin, Sigmoid sigmoid, double value_at_margin) {
  if (!(bounds.lower <= bounds.upper))
    throw InputError("Tolerance: bounds: lower " + std::to_string(bounds.lower) + " > upper " +
                     std::to_string(bounds.upper));
  if (!(margin >= 0.0) || !std::isfinite(margin))
    throw InputError("Tolerance: margin " + std::to_string(margin) + " must be finite and >= 0");
  const bool zero_ok =
      sigmoid == Sigmoid::kLinear || sigmoid == Sigmoid::kQuadratic || sigmoid == Sigmoid::kCosine;
  if (!(value_at_margin < 1.0) || !(zero_ok ? value_at_margin >= 0.0 : value_at_margin > 0.0))
    throw InputError(std::string("Tolerance: value_at_margin ") + std::to_string(value_at_margin) +
                     " outside " + (zero_ok ? "[0, 1)" : "(0, 1)") + " for sigmoid " +
                     SigmoidName(sigmoid));
  if (std::isnan(x)) throw InputError("Tolerance: x is nan");
  const bool in_bounds = bounds.lower <= x && x <= bounds.upper;
  if (margin == 0.0) return in_bounds ? 1.0 : 0.0;
  if (in_bounds) return 1.0;
  const double d = (x < bounds.lower ? bounds.lower - x : x - bounds.upper) / margin;
  const double value = ApplySigmoid(d, value_at_margin, sigmoid);
  return value < 0.0 ? 0.0 : (value > 1.0 ? 1.0 : value);
}

}  // namespace sb::env
