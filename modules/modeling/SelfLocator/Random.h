#pragma once

#include <cstddef>
#include <cstdint>
#include <numbers>
#include <random>

/// The filter's one random generator, shared by the motion model, the candidate generation and
/// the resampling: a run is reproducible from `seed` only if every draw comes from here in order.
class Random {
 public:
  void seed(std::uint64_t value) { engine_.seed(value); }
  double gauss(double sigma) { return sigma > 0.0 ? std::normal_distribution<double>(0.0, sigma)(engine_) : 0.0; }
  double uniform(double low, double high) { return std::uniform_real_distribution<double>(low, high)(engine_); }
  double uniformAngle() { return uniform(-std::numbers::pi, std::numbers::pi); }
  std::size_t uniformIndex(std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(engine_); }

 private:
  std::mt19937_64 engine_;
};
