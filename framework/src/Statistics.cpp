#include "fovea/Statistics.h"

#include <algorithm>
#include <cmath>

namespace fovea {

namespace {
// Bucket b covers [2^(b/32), 2^((b+1)/32)) ns; bucket 0 also takes everything below 1 ns.
int bucketOf(std::int64_t ns) {
  if (ns <= 1) return 0;
  const int b = static_cast<int>(std::log2(static_cast<double>(ns)) * 32.0);
  return std::clamp(b, 0, 40 * 32 - 1);
}
double bucketMid(int b) { return std::exp2((b + 0.5) / 32.0); }
}  // namespace

void DurationStatistics::add(std::int64_t ns) {
  ns = std::max<std::int64_t>(ns, 0);
  ++buckets_[static_cast<std::size_t>(bucketOf(ns))];
  ++count_;
  sum_ += ns;
  max_ = std::max(max_, ns);
}

double DurationStatistics::mean() const { return count_ ? static_cast<double>(sum_ / count_) * 1e-9 : 0.0; }

double DurationStatistics::max() const { return static_cast<double>(max_) * 1e-9; }

double DurationStatistics::percentile(double q) const {
  if (count_ == 0) return 0.0;
  const auto rank = static_cast<std::uint64_t>(std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(count_)));
  std::uint64_t seen = 0;
  for (int b = 0; b < kBuckets; ++b) {
    seen += buckets_[static_cast<std::size_t>(b)];
    if (seen >= std::max<std::uint64_t>(rank, 1)) return std::min(bucketMid(b), static_cast<double>(max_)) * 1e-9;
  }
  return max();
}

}  // namespace fovea
