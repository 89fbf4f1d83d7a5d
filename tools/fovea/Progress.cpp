#include "Progress.h"

#include <sys/ioctl.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iostream>

namespace fovea::cli {

namespace {

std::string format(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

/// Columns of the terminal on standard error, 0 if unknown.
int terminalColumns() {
  winsize size{};
  if (::ioctl(STDERR_FILENO, TIOCGWINSZ, &size) != 0) return 0;
  return size.ws_col;
}

// Below this much wall-clock time a rate says more about start-up than about the run.
constexpr double kLeastElapsed = 0.5;  // s

}  // namespace

std::string formatDuration(double seconds) {
  const long total = std::lround(std::max(0.0, seconds));
  char text[32];
  if (total < 60) {
    std::snprintf(text, sizeof text, "%ld s", total);
  } else if (total < 3600) {
    std::snprintf(text, sizeof text, "%ld min %02ld s", total / 60, total % 60);
  } else {
    std::snprintf(text, sizeof text, "%ld h %02ld min", total / 3600, (total % 3600) / 60);
  }
  return text;
}

std::string formatProgress(const ProgressState& s) {
  std::string line;
  if (s.totalRuns > 0) line += "runs " + std::to_string(s.runs) + "/" + std::to_string(s.totalRuns) + " | ";
  line += "cycle " + std::to_string(s.cycles) + "/" + std::to_string(s.totalCycles);
  if (s.totalCycles > 0) {
    line += " (" + std::to_string(100 * s.cycles / s.totalCycles) + " %)";
  }
  line += " | " + format("%.1f", s.simulated) + " s simulated";
  if (s.elapsed >= kLeastElapsed && s.cycles > 0) {
    const double rate = static_cast<double>(s.cycles) / s.elapsed;
    line += " | " + format(rate < 10.0 ? "%.1f" : "%.0f", rate) + " cycles/s, " +
            format("%.1f", s.simulated / s.elapsed) + "x real time";
    if (s.cycles < s.totalCycles)
      line += " | " + formatDuration(static_cast<double>(s.totalCycles - s.cycles) / rate) + " left";
  }
  return line;
}

ProgressLine::ProgressLine(std::ostream& out, bool enabled, double interval)
    : out_(out), enabled_(enabled), interval_(interval), start_(std::chrono::steady_clock::now()), lastDraw_(start_) {}

ProgressLine::~ProgressLine() { finish(); }

bool ProgressLine::standardErrorIsTerminal() { return ::isatty(STDERR_FILENO) == 1; }

double ProgressLine::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void ProgressLine::update(const ProgressState& state, bool force) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const std::lock_guard<std::mutex> lock(mutex_);
  if (!force && !line_.empty() && std::chrono::duration<double>(now - lastDraw_).count() < interval_) return;
  lastDraw_ = now;
  line_ = formatProgress(state);
  // A line longer than the terminal wraps, and "\r" then returns only to its last part.
  const int columns = &out_ == &std::cerr ? terminalColumns() : 0;
  if (columns > 1 && line_.size() >= static_cast<std::size_t>(columns))
    line_.resize(static_cast<std::size_t>(columns - 1));
  draw();
}

void ProgressLine::above(const std::function<void()>& print) {
  if (!enabled_) {
    print();
    return;
  }
  const std::lock_guard<std::mutex> lock(mutex_);
  erase();
  print();
  draw();
}

void ProgressLine::finish() {
  if (!enabled_) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  erase();
  line_.clear();
}

void ProgressLine::draw() {
  if (line_.empty()) return;
  out_ << '\r' << line_ << "\x1b[K" << std::flush;
}

void ProgressLine::erase() {
  if (!line_.empty()) out_ << "\r\x1b[K" << std::flush;
}

}  // namespace fovea::cli
