#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <limits>

namespace fovea {

/// Duration statistics in constant memory: exact count, mean and max; percentiles from a
/// logarithmic histogram with 32 buckets per doubling (each percentile within 1.1 % of the
/// true value), so an hour-long run costs no more memory than a minute.
class DurationStatistics {
 public:
  void add(std::int64_t nanoseconds);
  std::uint64_t count() const { return count_; }
  double mean() const;        ///< s
  double max() const;         ///< s
  double percentile(double q) const;  ///< s, q in [0, 1]

 private:
  static constexpr int kBucketsPerDoubling = 32;
  static constexpr int kBuckets = 40 * kBucketsPerDoubling;  // up to ~1100 s
  std::array<std::uint32_t, kBuckets> buckets_{};
  std::uint64_t count_ = 0;
  long double sum_ = 0;
  std::int64_t max_ = 0;
};

/// Monotonic nanoseconds.
inline std::int64_t steadyNanoseconds() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace fovea
