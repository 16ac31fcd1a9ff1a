#pragma once
// The trial loop of the fuzz tests: at least `min_trials` trials (what each test ran as a
// fixed count before), then more until the time budget is spent: HGMF_FUZZ_SECONDS of wall
// time per test (default 1 s, what `make test` runs; `make fuzz` gives each test its share
// of an hour under ASan).  The random generators are seeded, so trial k is the same input
// in every run; a longer budget only adds trials after it.
//
//     for (test::FuzzBudget budget(700); budget.next();) { ... budget.trial() ... }
#include <chrono>
#include <cstdlib>

namespace hgmf::test {

/// HGMF_FUZZ_SECONDS, or 1 s when it is not set or not a non-negative number.
inline double fuzz_seconds() {
  if (const char* text = std::getenv("HGMF_FUZZ_SECONDS"); text != nullptr && *text != '\0') {
    char* end = nullptr;
    const double seconds = std::strtod(text, &end);
    if (end != text && seconds >= 0.0) return seconds;
  }
  return 1.0;
}

class FuzzBudget {
 public:
  explicit FuzzBudget(const long min_trials, const double share = 1.0)
      : min_trials_(min_trials),
        deadline_(Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                     std::chrono::duration<double>(share * fuzz_seconds()))) {}

  /// Whether another trial runs (and counts it).
  [[nodiscard]] bool next() {
    if (done_ >= min_trials_ && Clock::now() >= deadline_) return false;
    ++done_;
    return true;
  }
  /// The index of the current trial (from 0).
  [[nodiscard]] long trial() const noexcept { return done_ - 1; }
  /// Trials run so far.
  [[nodiscard]] long trials() const noexcept { return done_; }

 private:
  using Clock = std::chrono::steady_clock;
  long min_trials_;
  Clock::time_point deadline_;
  long done_ = 0;
};

}  // namespace hgmf::test
