// Recompile-as-you-type without recompiling on every key: a change arms
// the debouncer, each further change pushes the deadline back, and it
// fires once when the input has been quiet for the delay. Time is passed
// in, so the logic is tested without a clock or an event loop.
#pragma once
#include <chrono>
#include <optional>

namespace brdf {

class Debouncer {
public:
  using Clock = std::chrono::steady_clock;
  explicit Debouncer(std::chrono::milliseconds delay) : delay_(delay) {}

  // Something changed at `now`.
  void poke(Clock::time_point now) { deadline_ = now + delay_; }
  // When it will fire, if armed (the GUI sets a timer for this).
  std::optional<Clock::time_point> deadline() const { return deadline_; }
  // True once, at or after the deadline; then disarmed.
  bool fire(Clock::time_point now) {
    if (!deadline_ || now < *deadline_)
      return false;
    deadline_.reset();
    return true;
  }
  std::chrono::milliseconds delay() const { return delay_; }

private:
  std::chrono::milliseconds delay_;
  std::optional<Clock::time_point> deadline_;
};

} // namespace brdf
