// Progress reports for long work (sweeps, robustness, long runs) on stderr.
// No equations: the estimated time left is the linear extrapolation
// ETA = elapsed * (total - done) / done, which assumes the remaining units
// cost on average what the finished ones did.
//
// On a terminal a bar is redrawn in place ("\r") at most 10 times per
// second; elsewhere (a log file, CI) a plain line is printed at most every
// 10 s, so logs stay short. Either way finish() prints one final line.
#pragma once

#include <cstddef>
#include <cstdio>
#include <functional>
#include <mutex>
#include <string>

namespace vppsim {

class Progress {
 public:
  // Auto: Bar when `out` is a terminal (isatty), Lines otherwise.
  // Bar:   "\rsweep [#####                         ] 40/225 (17 %), ETA 3m12s"
  // Lines: "sweep: 40/225 (17 %), ETA 3m12s"
  // Quiet: nothing at all.
  enum class Mode { Auto, Bar, Lines, Quiet };
  // Seconds since any fixed origin; the default is std::chrono::steady_clock.
  // Injectable so that the timing rules can be tested.
  using Clock = std::function<double()>;

  // label names the work ("sweep"), total is its number of units.
  Progress(std::string label, std::size_t total, Mode mode = Mode::Auto, std::FILE* out = stderr,
           Clock clock = {});
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // Thread-safe. done counts finished units; a value below an earlier one is
  // ignored (reports may arrive out of order). Throws std::invalid_argument
  // when done > total.
  void update(std::size_t done);
  // The final line ("sweep: 225/225 (100 %), done in 3m12s", or "stopped
  // after ..." when not all units were done) and a newline. Idempotent; also
  // called by the destructor. update() after finish() prints nothing.
  void finish();

 private:
  std::string counts() const;  // "40/225 (17 %)"
  void drawBar(const std::string& tail);

  std::string label_;
  std::size_t total_;
  Mode mode_;
  std::FILE* out_;
  Clock clock_;
  std::mutex mutex_;
  double start_;
  double last_draw_;
  std::size_t done_ = 0;
  std::size_t bar_length_ = 0;  // of the last bar drawn, to blank leftovers
  bool finished_ = false;
};

// Rounded to whole seconds: "45s" below a minute, "3m12s" below an hour,
// then rounded to whole minutes: "1h02m". Throws std::invalid_argument for a
// negative or non-finite value.
std::string formatDuration(double seconds);

}  // namespace vppsim
