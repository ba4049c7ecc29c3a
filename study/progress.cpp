#include "study/progress.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include <unistd.h>

namespace vppsim {
namespace {
constexpr double kBarInterval = 0.1;    // s: at most ~10 redraws per second
constexpr double kLineInterval = 10.0;  // s: a log line at most this often
constexpr std::size_t kBarWidth = 30;

double steadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

std::string formatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0)
    throw std::invalid_argument("formatDuration: " + std::to_string(seconds) +
                                " s is not a duration (must be finite and >= 0)");
  char buf[48];
  const long long s = std::llround(seconds);
  if (s < 60) {
    std::snprintf(buf, sizeof buf, "%llds", s);
  } else if (s < 3600) {
    std::snprintf(buf, sizeof buf, "%lldm%02llds", s / 60, s % 60);
  } else {
    const long long m = std::llround(seconds / 60);
    std::snprintf(buf, sizeof buf, "%lldh%02lldm", m / 60, m % 60);
  }
  return buf;
}

Progress::Progress(std::string label, std::size_t total, Mode mode, std::FILE* out, Clock clock)
    : label_(std::move(label)),
      total_(total),
      mode_(mode),
      out_(out),
      clock_(clock ? std::move(clock) : Clock(steadySeconds)) {
  if (mode_ != Mode::Quiet && out_ == nullptr)
    throw std::invalid_argument("Progress '" + label_ + "': no output stream");
  if (mode_ == Mode::Auto) mode_ = isatty(fileno(out_)) ? Mode::Bar : Mode::Lines;
  start_ = clock_();
  last_draw_ = start_;
  // A terminal shows the empty bar at once, so a person sees the work start.
  if (mode_ == Mode::Bar) drawBar("");
}

Progress::~Progress() {
  try {
    finish();
  } catch (...) {
    // A destructor must not throw; a clock or stream failure here only
    // loses the last line.
  }
}

std::string Progress::counts() const {
  const std::size_t percent = total_ == 0 ? 100 : done_ * 100 / total_;
  return std::to_string(done_) + "/" + std::to_string(total_) + " (" + std::to_string(percent) + " %)";
}

void Progress::drawBar(const std::string& tail) {
  const std::size_t filled = total_ == 0 ? kBarWidth : done_ * kBarWidth / total_;
  std::string line = label_ + " [" + std::string(filled, '#') + std::string(kBarWidth - filled, ' ') + "] " +
                     counts() + tail;
  const std::size_t length = line.size();
  if (length < bar_length_) line.append(bar_length_ - length, ' ');
  bar_length_ = length;
  std::fprintf(out_, "\r%s", line.c_str());
  std::fflush(out_);
}

void Progress::update(std::size_t done) {
  if (done > total_)
    throw std::invalid_argument("Progress '" + label_ + "': done " + std::to_string(done) + " > total " +
                                std::to_string(total_));
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_ || done < done_) return;
  done_ = done;
  if (mode_ == Mode::Quiet) return;
  const double now = clock_();
  const double elapsed = now - start_;
  const std::string eta = done_ == 0
                              ? std::string("unknown")
                              : formatDuration(std::max(0.0, elapsed) * static_cast<double>(total_ - done_) /
                                               static_cast<double>(done_));
  if (mode_ == Mode::Bar) {
    if (now - last_draw_ < kBarInterval && done_ < total_) return;
    last_draw_ = now;
    drawBar(", ETA " + eta);
  } else {
    // The line for done == total is finish()'s, not a progress line.
    if (now - last_draw_ < kLineInterval || done_ == total_) return;
    last_draw_ = now;
    std::fprintf(out_, "%s: %s, ETA %s\n", label_.c_str(), counts().c_str(), eta.c_str());
    std::fflush(out_);
  }
}

void Progress::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  finished_ = true;
  if (mode_ == Mode::Quiet) return;
  const std::string tail = (done_ == total_ ? ", done in " : ", stopped after ") +
                           formatDuration(std::max(0.0, clock_() - start_));
  if (mode_ == Mode::Bar) {
    drawBar(tail);
    std::fprintf(out_, "\n");
  } else {
    std::fprintf(out_, "%s: %s%s\n", label_.c_str(), counts().c_str(), tail.c_str());
  }
  std::fflush(out_);
}

}  // namespace vppsim
