#include "hexaglide/check/accuracy_budget.hpp"

#include <cmath>
#include <cstdio>
#include <set>

#include "hexaglide/invalid_input.hpp"
#include "hexaglide/threads.hpp"

namespace hexaglide {
namespace {

using Q = LimitQuantity;

const LimitQuantityInfo kInfo[kLimitQuantities] = {
    {Q::monte_carlo_horizontal_max, "monte_carlo_horizontal_max", "max_mm", "mm", true},
    {Q::monte_carlo_horizontal_quantile, "monte_carlo_horizontal_quantile", "max_mm", "mm", true},
    {Q::monte_carlo_vertical_max, "monte_carlo_vertical_max", "max_mm", "mm", true},
    {Q::monte_carlo_vertical_quantile, "monte_carlo_vertical_quantile", "max_mm", "mm", true},
    {Q::monte_carlo_rotation_max, "monte_carlo_rotation_max", "max_deg", "deg", true},
    {Q::first_order_horizontal, "first_order_horizontal", "max_mm", "mm", true},
    {Q::first_order_vertical, "first_order_vertical", "max_mm", "mm", true},
    {Q::first_order_rotation, "first_order_rotation", "max_deg", "deg", true},
    {Q::first_order_amplification, "first_order_amplification", "max_mm_per_mm", "mm/mm", true},
    {Q::joint_error_amplification, "joint_error_amplification", "max_mm_per_mm", "mm/mm", true},
    {Q::condition_number, "condition_number", "max", "1", true},
    {Q::unreachable_poses, "unreachable_poses", "max_poses", "poses", true},
    {Q::reach_bar_angle, "reach_bar_angle", "min_deg", "deg", false},
    {Q::stroke_margin, "stroke_margin", "min_mm", "mm", false},
    {Q::ball_joint_angle, "ball_joint_angle", "max_deg", "deg", true},
    {Q::bar_clearance, "bar_clearance", "min_mm", "mm", false},
    {Q::predicted_accuracy, "predicted_accuracy", "max_mm", "mm", true},
};

std::string percent(double fraction) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", 100.0 * fraction);
  return std::string(buf) + " %";
}

}  // namespace

const LimitQuantityInfo& limit_quantity_info(LimitQuantity quantity) { return kInfo[static_cast<int>(quantity)]; }
const LimitQuantityInfo& limit_quantity_info(int quantity_index) { return kInfo[quantity_index]; }

bool limit_quantity_from_name(const std::string& name, LimitQuantity* quantity) {
  for (const LimitQuantityInfo& info : kInfo) {
    if (name == info.name) {
      *quantity = info.quantity;
      return true;
    }
  }
  return false;
}

bool is_monte_carlo(LimitQuantity q) {
  return q == Q::monte_carlo_horizontal_max || q == Q::monte_carlo_horizontal_quantile ||
         q == Q::monte_carlo_vertical_max || q == Q::monte_carlo_vertical_quantile ||
         q == Q::monte_carlo_rotation_max;
}

bool is_quantile(LimitQuantity q) {
  return q == Q::monte_carlo_horizontal_quantile || q == Q::monte_carlo_vertical_quantile;
}

long long required_quantile_samples(double quantile, double confidence) {
  // 1 − p^n ≥ c  ⇔  n ≥ ln(1 − c) / ln p. The ratio is rounded up after a relative nudge so that
  // an exact integer (e.g. p = 0.5, c = 0.75: n = 2) is not pushed to the next one by rounding.
  const double n = std::log1p(-confidence) / std::log(quantile);
  long long r = static_cast<long long>(std::ceil(n * (1.0 - 1e-12)));
  if (r < 1) r = 1;
  while (r > 1 && 1.0 - std::pow(quantile, static_cast<double>(r - 1)) >= confidence) --r;
  while (1.0 - std::pow(quantile, static_cast<double>(r)) < confidence) ++r;
  return r;
}

long long quantile_upper_bound_rank(long long n, double quantile, double confidence) {
  if (n < 1) return 0;
  // Upper tail T(r) = P(Bin(n, p) ≥ r), accumulated from r = n down; pmf in log space.
  const double alpha = 1.0 - confidence;
  const double lp = std::log(quantile), lq = std::log1p(-quantile);
  const double lgn = std::lgamma(static_cast<double>(n) + 1.0);
  auto pmf = [&](long long j) {
    return std::exp(lgn - std::lgamma(static_cast<double>(j) + 1.0) - std::lgamma(static_cast<double>(n - j) + 1.0) +
                    static_cast<double>(j) * lp + static_cast<double>(n - j) * lq);
  };
  double tail = pmf(n);
  if (tail > alpha) return 0;
  long long r = n;
  while (r > 1) {
    const double next = tail + pmf(r - 1);
    if (next > alpha) break;
    tail = next;
    --r;
  }
  return r;
}

void validate_accuracy_budget(const AccuracyBudget& b) {
  validate_tolerances(b.tolerances);
  if (b.workspace.poses.empty()) throw InvalidInput("/workspace", "0 poses", "the workspace must hold at least one pose");
  const MonteCarloBudget& mc = b.monte_carlo;
  if (!(mc.confidence >= 0.5 && mc.confidence <= 0.9999)) {
    throw InvalidInput("/monte_carlo/confidence", value_text(mc.confidence), "confidence must be between 0.5 and 0.9999");
  }
  if (mc.samples_per_pose < 1 || mc.samples_per_pose > kMaxBudgetSamplesPerPose) {
    throw InvalidInput("/monte_carlo/samples_per_pose", std::to_string(mc.samples_per_pose),
                       "samples per pose must be between 1 and " + std::to_string(kMaxBudgetSamplesPerPose));
  }
  validate_threads(mc.threads, "/monte_carlo/threads");
  if (b.limits.empty()) throw InvalidInput("/limits", "[]", "a budget needs at least one limit");
  std::set<std::string> names;
  for (size_t k = 0; k < b.limits.size(); ++k) {
    const Limit& l = b.limits[k];
    const LimitQuantityInfo& info = limit_quantity_info(l.quantity);
    const std::string at = "/limits/" + std::to_string(k);
    if (l.name.empty()) throw InvalidInput(at + "/name", "\"\"", "every limit needs a name");
    if (!names.insert(l.name).second) {
      throw InvalidInput(at + "/name", l.name, "limit names must be unique; this one is used twice");
    }
    const std::string key = at + "/" + info.limit_key;
    if (!std::isfinite(l.limit)) throw InvalidInput(key, value_text(l.limit), "limit must be a finite number");
    const bool may_be_negative = l.quantity == Q::reach_bar_angle || l.quantity == Q::stroke_margin;
    if (!may_be_negative && l.limit < 0.0) throw InvalidInput(key, value_text(l.limit), "limit must not be negative");
    if (info.upper && l.quantity != Q::unreachable_poses && !(l.limit > 0.0)) {
      throw InvalidInput(key, value_text(l.limit), "an upper limit must be positive");
    }
    if (l.quantity == Q::unreachable_poses && l.limit != std::floor(l.limit)) {
      throw InvalidInput(key, value_text(l.limit), "a number of poses must be a whole number");
    }
    if (l.quantity == Q::reach_bar_angle && !(l.limit > -90.0 && l.limit < 90.0)) {
      throw InvalidInput(key, value_text(l.limit), "the bar angle limit must lie between -90 and 90 degrees");
    }
    if (l.quantity == Q::condition_number && !(l.limit >= 1.0)) {
      throw InvalidInput(key, value_text(l.limit), "a condition number is at least 1");
    }
    if (!is_quantile(l.quantity)) continue;
    if (!(l.quantile > 0.0 && l.quantile < 1.0)) {
      throw InvalidInput(at + "/quantile", value_text(l.quantile), "quantile must lie strictly between 0 and 1");
    }
    const long long needed = required_quantile_samples(l.quantile, mc.confidence);
    if (mc.samples_per_pose < needed) {
      throw InvalidInput("/monte_carlo/samples_per_pose", std::to_string(mc.samples_per_pose),
                         "limit '" + l.name + "' (" + at + ") bounds the " + value_text(l.quantile) +
                             " quantile; at " + percent(mc.confidence) + " confidence that needs at least " +
                             std::to_string(needed) + " samples per pose (the largest of n samples exceeds it with "
                             "probability 1 - quantile^n, whatever the distribution)");
    }
  }
}

void require_predicted_accuracy(const AccuracyBudget& budget, bool available) {
  if (available) return;
  for (size_t k = 0; k < budget.limits.size(); ++k) {
    if (budget.limits[k].quantity == Q::predicted_accuracy) {
      throw InvalidInput("/limits/" + std::to_string(k) + "/quantity", "predicted_accuracy",
                         "a predicted_accuracy limit needs a calibrated model or a recording to diagnose");
    }
  }
}

}  // namespace hexaglide
