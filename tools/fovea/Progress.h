// The progress line of long runs and experiments: drawn in place on standard error when it is a
// terminal, and nothing at all otherwise, so that logs and pipes get only the results.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <ostream>
#include <string>

namespace fovea::cli {

struct ProgressState {
  std::uint64_t cycles = 0;       ///< cycles done
  std::uint64_t totalCycles = 0;  ///< cycles in all
  double simulated = 0.0;         ///< s of simulated time done
  double elapsed = 0.0;           ///< s of wall-clock time since the start
  std::size_t runs = 0;           ///< runs done (an experiment's)
  std::size_t totalRuns = 0;      ///< 0 for a single run: no runs field
};

/// One line, e.g. "runs 2/6 | cycle 1200/3636 (33 %) | 39.6 s simulated | 95 cycles/s, 3.1x real
/// time | 26 s left". Rate and time left appear once some wall-clock time has passed.
std::string formatProgress(const ProgressState& state);

/// A duration for people: "42 s", "3 min 05 s", "2 h 07 min".
std::string formatDuration(double seconds);

/// Draws ProgressState lines over each other ("\r", the line, erase to its end), at most every
/// `interval` s of wall-clock time; does nothing when not enabled. Safe to call from several
/// threads.
class ProgressLine {
 public:
  ProgressLine(std::ostream& out, bool enabled, double interval = 0.25);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  /// Whether standard error is a terminal (the line's usual place).
  static bool standardErrorIsTerminal();

  bool enabled() const { return enabled_; }
  /// Seconds since construction.
  double elapsed() const;
  /// Redraws with `state` if the interval has passed since the last draw, or if `force`.
  void update(const ProgressState& state, bool force = false);
  /// Removes the line, runs `print` (which writes whole lines to the same terminal) and draws
  /// the line again beneath: warnings during a run do not end up glued to it.
  void above(const std::function<void()>& print);
  /// Removes the line for good (the results follow on a clean terminal).
  void finish();

 private:
  void draw();
  void erase();

  std::ostream& out_;
  bool enabled_;
  double interval_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point lastDraw_;
  std::string line_;  ///< what is on the terminal now, "" if nothing
  std::mutex mutex_;
};

}  // namespace fovea::cli
