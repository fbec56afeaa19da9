// Progress lines for a long run, at most one per interval of wall time and the first only
// after one interval: a solve shorter than that says nothing (the host prints the lines on
// stderr unless --quiet, EngineContext::progress).
#pragma once

#include <chrono>
#include <functional>
#include <string>

namespace tdsim::multibody {

// Seconds of wall time between two progress lines.
constexpr double kProgressInterval = 0.5;

class ProgressThrottle {
 public:
  ProgressThrottle(const std::function<void(const std::string&)>& progress, double interval)
      : progress_(progress), interval_(interval) {}
  // True, and the interval restarted, when a line may be sent now.
  bool due() {
    if (!progress_ || std::chrono::duration<double>(clock::now() - last_).count() < interval_) return false;
    last_ = clock::now();
    return true;
  }
  void send(const std::string& line) const { progress_(line); }

 private:
  using clock = std::chrono::steady_clock;
  const std::function<void(const std::string&)>& progress_;
  double interval_;
  clock::time_point last_ = clock::now();
};

}  // namespace tdsim::multibody
