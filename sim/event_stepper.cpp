// Dormand-Prince 8(5,3) and 5(4) with dense output and event location; see
// event_stepper.h for the methods and their references.
#include "sim/event_stepper.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "sim/dop853_tableau.h"

namespace vppsim {
namespace {
// Constraint errors are projected to below this (m, rad), whatever the
// integration accuracy.
constexpr double kProjectionAccuracy = 1e-10;
// Consecutive rejected steps aimed at a kink before the step size is left
// to the error estimate alone (measured: 2 or 3 suffice).
constexpr int kMaxKinkAims = 4;
// A kink closer to the step start than this many event time tolerances is
// treated as behind it.
constexpr double kMinKinkAim = 100;
// Steps of a phase kept without allocating (PhaseStepMemory).
constexpr std::size_t kRememberedSteps = 256;

// Butcher tableau of RK5(4)7M (Dormand & Prince 1980).
constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
constexpr double a21 = 1.0 / 5;
constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561, a54 = -212.0 / 729;
constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                 a65 = -5103.0 / 18656;
constexpr double a71 = 35.0 / 384, a73 = 500.0 / 1113, a74 = 125.0 / 192, a75 = -2187.0 / 6784,
                 a76 = 11.0 / 84;
// Error coefficients b - b_hat.
constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                 e6 = 22.0 / 525, e7 = -1.0 / 40;
// Continuous extension (Hairer's dense output for DOPRI5).
constexpr double d1 = -12715105075.0 / 11282082432, d3 = 87487479700.0 / 32700410799,
                 d4 = -10690763975.0 / 1880347072, d5 = 701980252875.0 / 199316789632,
                 d6 = -1453857185.0 / 822651844, d7 = 69997945.0 / 29380423;

// The spacing of doubles at time t (s): no time step or event bracket can be
// narrower. At t = 1e3 s it is 1.1e-13 s, so an absolute tolerance such as
// accuracy / 1000 can lie below it.
double timeResolution(double t) {
  const double a = std::fabs(t);
  return std::nextafter(a, std::numeric_limits<double>::infinity()) - a;
}
// An event bracket is never asked to be narrower than this many time
// resolutions: a trial point half a tolerance inside it then always moves
// off its ends (half a tolerance below half a resolution rounds back onto
// the end, and the bracket stopped shrinking: accuracy 1e-13 hung).
constexpr double kMinToleranceResolutions = 4;

bool allFinite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}
}  // namespace

double minStepSize(double t) { return 1e-14 * std::max(1.0, std::fabs(t)); }

EventStepper::EventStepper(SteppedSystem& system) : system_(system) {}

void EventStepper::derivative(double t, const std::vector<double>& y, std::vector<double>& dy) {
  ++stats_.realizations;
  system_.derivative(t, y.data(), dy.data());
}

double EventStepper::dopri5Step(double t, double h, double acc) {
  auto& k = k_;
  auto stage = [&](auto&& combine) {
    for (int i = 0; i < n_; ++i) ytmp_[i] = y0_[i] + h * combine(i);
  };
  stage([&](int i) { return a21 * k[0][i]; });
  derivative(t + c2 * h, ytmp_, k[1]);
  stage([&](int i) { return a31 * k[0][i] + a32 * k[1][i]; });
  derivative(t + c3 * h, ytmp_, k[2]);
  stage([&](int i) { return a41 * k[0][i] + a42 * k[1][i] + a43 * k[2][i]; });
  derivative(t + c4 * h, ytmp_, k[3]);
  stage([&](int i) { return a51 * k[0][i] + a52 * k[1][i] + a53 * k[2][i] + a54 * k[3][i]; });
  derivative(t + c5 * h, ytmp_, k[4]);
  stage([&](int i) { return a61 * k[0][i] + a62 * k[1][i] + a63 * k[2][i] + a64 * k[3][i] + a65 * k[4][i]; });
  derivative(t + h, ytmp_, k[5]);
  for (int i = 0; i < n_; ++i)
    y1_[i] = y0_[i] + h * (a71 * k[0][i] + a73 * k[2][i] + a74 * k[3][i] + a75 * k[4][i] + a76 * k[5][i]);
  derivative(t + h, y1_, k[6]);  // FSAL: k7 = f(t + h, y1), next step's k1
  double sum = 0;
  for (int i = 0; i < n_; ++i) {
    err_[i] = h * (e1 * k[0][i] + e3 * k[2][i] + e4 * k[3][i] + e5 * k[4][i] + e6 * k[5][i] + e7 * k[6][i]);
    const double scale = acc + acc * std::max(std::fabs(y0_[i]), std::fabs(y1_[i]));
    sum += (err_[i] / scale) * (err_[i] / scale);
  }
  return std::sqrt(sum / n_);
}

// The nonzero a_{i,j} of each DOP853 stage, in order of j: half the
// tableau is zero, and the stage sums were a sixth of a native hop. Adding
// the zero terms changed no sum (each added a zero).
struct Dop853Row {
  int count = 0;
  int j[dop853::kStages];
  double a[dop853::kStages];
};
const Dop853Row& dop853Row(int i) {
  static const auto rows = [] {
    std::array<Dop853Row, dop853::kStages + 1> out{};
    for (int r = 1; r <= dop853::kStages; ++r)
      for (int c = 1; c < r; ++c)
        if (dop853::kA[r][c] != 0.0) {
          out[r].j[out[r].count] = c;
          out[r].a[out[r].count++] = dop853::kA[r][c];
        }
    return out;
  }();
  return rows[i];
}

void EventStepper::dop853Stage(double t, double h, int i) {
  using namespace dop853;
  const Dop853Row& row = dop853Row(i);
  // Stage by stage over the components (each component's sum in the same
  // order as term by term: the same bits), which the compiler vectorises.
  double* const sum = ytmp_.data();
  for (int m = 0; m < n_; ++m) sum[m] = 0;
  for (int r = 0; r < row.count; ++r) {
    const double a = row.a[r];
    const double* const k = k_[row.j[r] - 1].data();
    for (int m = 0; m < n_; ++m) sum[m] += a * k[m];
  }
  for (int m = 0; m < n_; ++m) sum[m] = y0_[m] + h * sum[m];
  derivative(t + kC[i] * h, ytmp_, k_[i - 1]);
}

double EventStepper::dop853Step(double t, double h, double acc) {
  using namespace dop853;
  for (int i = 2; i <= 12; ++i) dop853Stage(t, h, i);
  double e3 = 0, e5 = 0;
  for (int m = 0; m < n_; ++m) {
    double slope = 0, err3 = 0;
    for (int j = 1; j <= 12; ++j) {
      slope += kB[j] * k_[j - 1][m];
      err3 += kEr[j] * k_[j - 1][m];
    }
    y1_[m] = y0_[m] + h * slope;
    const double err5 = slope - kBhh1 * k_[0][m] - kBhh9 * k_[8][m] - kBhh12 * k_[11][m];
    const double scale = acc + acc * std::max(std::fabs(y0_[m]), std::fabs(y1_[m]));
    e3 += (err3 / scale) * (err3 / scale);
    e5 += (err5 / scale) * (err5 / scale);
  }
  derivative(t + h, y1_, k_[12]);  // FSAL: stage 13 = f(t + h, y1), next step's stage 1
  double deno = e3 + 0.01 * e5;
  if (deno <= 0) deno = 1;
  return std::fabs(h) * e3 / std::sqrt(n_ * deno);
}

double EventStepper::initialStep(double t, double max_step, double acc) {
  // Hairer, Norsett, Wanner II.4: h0 from |y0| and |f0|, one explicit Euler
  // step to estimate the second derivative, then h with h^order |y''| about
  // 0.01 in the scaled norm.
  const int order = method_ == RkMethod::Dop853 ? 8 : 5;
  double dnf = 0, dny = 0;
  for (int i = 0; i < n_; ++i) {
    const double scale = acc + acc * std::fabs(y0_[i]);
    dnf += (k_[0][i] / scale) * (k_[0][i] / scale);
    dny += (y0_[i] / scale) * (y0_[i] / scale);
  }
  double h = (dnf <= 1e-10 || dny <= 1e-10) ? 1e-6 : 0.01 * std::sqrt(dny / dnf);
  h = std::min(h, max_step);
  for (int i = 0; i < n_; ++i) ytmp_[i] = y0_[i] + h * k_[0][i];
  derivative(t + h, ytmp_, err_);
  double der2 = 0;
  for (int i = 0; i < n_; ++i) {
    const double scale = acc + acc * std::fabs(y0_[i]);
    der2 += ((err_[i] - k_[0][i]) / scale) * ((err_[i] - k_[0][i]) / scale);
  }
  der2 = std::sqrt(der2) / h;
  const double der12 = std::max(der2, std::sqrt(dnf));
  const double h1 = der12 <= 1e-15 ? std::max(1e-6, h * 1e-3) : std::pow(0.01 / der12, 1.0 / order);
  return std::min({100 * h, h1, max_step});
}

double EventStepper::rkStep(double t, double h, double acc) {
  dense_ready_ = false;
  return method_ == RkMethod::Dop853 ? dop853Step(t, h, acc) : dopri5Step(t, h, acc);
}

double EventStepper::stepFactor(double err) const {
  const bool eighth = method_ == RkMethod::Dop853;
  const double factor = 0.9 * std::pow(std::max(err, 1e-10), eighth ? -1.0 / 8 : -0.2);
  return err > 1.0 ? std::max(eighth ? 1.0 / 3 : 0.2, factor)
                   : std::min(eighth ? 6.0 : 5.0, std::max(eighth ? 1.0 / 3 : 0.2, factor));
}

void EventStepper::prepareDenseOutput(double t, double h) {
  if (dense_ready_) return;
  dense_ready_ = true;
  const std::vector<double>& k_end = k_[fsal_];  // f(t + h, y1)
  for (int i = 0; i < n_; ++i) {
    const double dy = y1_[i] - y0_[i];
    const double bspl = h * k_[0][i] - dy;
    dense_[0][i] = y0_[i];
    dense_[1][i] = dy;
    dense_[2][i] = bspl;
    dense_[3][i] = dy - h * k_end[i] - bspl;
  }
  if (method_ == RkMethod::Dopri5) {
    for (int i = 0; i < n_; ++i)
      dense_[4][i] =
          h * (d1 * k_[0][i] + d3 * k_[2][i] + d4 * k_[3][i] + d5 * k_[4][i] + d6 * k_[5][i] + d7 * k_[6][i]);
    return;
  }
  using namespace dop853;
  for (int i = 14; i <= 16; ++i) dop853Stage(t, h, i);
  for (int r = 0; r < 4; ++r)
    for (int m = 0; m < n_; ++m) {
      double sum = 0;
      for (int j = 1; j <= kStages; ++j) sum += kD[r][j] * k_[j - 1][m];
      dense_[4 + r][m] = h * sum;
    }
}

void EventStepper::interpolate(double theta, std::vector<double>& y) const {
  const double theta1 = 1.0 - theta;
  if (method_ == RkMethod::Dopri5) {
    for (int i = 0; i < n_; ++i)
      y[i] =
          dense_[0][i] +
          theta * (dense_[1][i] + theta1 * (dense_[2][i] + theta * (dense_[3][i] + theta1 * dense_[4][i])));
    return;
  }
  for (int i = 0; i < n_; ++i)
    y[i] = dense_[0][i] +
           theta * (dense_[1][i] +
                    theta1 * (dense_[2][i] +
                              theta * (dense_[3][i] +
                                       theta1 * (dense_[4][i] +
                                                 theta * (dense_[5][i] +
                                                          theta1 * (dense_[6][i] + theta * dense_[7][i]))))));
}

double EventStepper::locateCrossing(int j, double t, double h, double hi, double wlo, double whi,
                                    double time_tol) {
  // Illinois: keep [lo, hi] bracketing the sign change.
  double lo = t;
  int side = 0;
  const double tol =
      std::max(time_tol, kMinToleranceResolutions * timeResolution(std::max(std::fabs(t), std::fabs(hi))));
  while (hi - lo > tol) {
    // Once one end has converged to the root, the secant lands on it (or
    // past it, by rounding), and the bracket would shrink only by the
    // halvings: about ten more iterates, measured. A trial kept half a
    // tolerance inside the ends closes the bracket at once. (The bracket is
    // wider than the tolerance, so the clamp is not empty.)
    const double guard = 0.5 * tol;
    double tm = (lo * whi - hi * wlo) / (whi - wlo);
    if (!std::isfinite(tm)) tm = 0.5 * (lo + hi);
    tm = std::clamp(tm, lo + guard, hi - guard);
    // By the floor on tol this does not happen; should rounding ever leave
    // the trial on an end, the bracket is as narrow as t can resolve.
    if (tm <= lo || tm >= hi) break;
    prepareDenseOutput(t, h);
    interpolate((tm - t) / h, ytmp_);
    const double wm = witness(j, tm, ytmp_);
    if (wm == 0) return tm;
    if ((wm < 0) == (wlo < 0)) {
      lo = tm, wlo = wm;
      if (side == -1) whi *= 0.5;
      side = -1;
    } else {
      hi = tm, whi = wm;
      if (side == 1) wlo *= 0.5;
      side = 1;
    }
  }
  return hi;
}

bool EventStepper::crossed(int j, double w0, double w1) const {
  return (triggers_[j].rising && w0 < 0 && w1 >= 0) || (triggers_[j].falling && w0 > 0 && w1 <= 0);
}

double EventStepper::kinkCrossing(double t, double h, double time_tol) {
  // At the rejected step's end, where its FSAL stage was evaluated.
  int first = -1;
  double w_first = 0, earliest = 2.0;
  for (int j = 0; j < static_cast<int>(triggers_.size()); ++j) {
    if (!triggers_[j].kink) continue;
    const double w1 = system_.witness(j, t + h, y1_.data());
    if (!crossed(j, w0_[j], w1)) continue;
    const double linear = w0_[j] / (w0_[j] - w1);
    if (linear < earliest) earliest = linear, first = j, w_first = w1;
  }
  if (first < 0) return t + h;
  return locateCrossing(first, t, h, t + h, w0_[first], w_first, time_tol);
}

double EventStepper::witness(int event, double t, std::vector<double>& y) {
  ++stats_.witness_evaluations;
  return system_.witness(event, t, y.data());
}

void EventStepper::prepare(const StepperSettings& set) {
  n_ = system_.size();
  for (auto* v : {&y0_, &y1_, &ytmp_, &err_}) v->assign(n_, 0.0);
  method_ = set.method;
  const bool eighth = method_ == RkMethod::Dop853;
  k_.assign(eighth ? dop853::kStages : 7, std::vector<double>(n_, 0.0));
  fsal_ = eighth ? 12 : 6;
  dense_.assign(eighth ? 8 : 5, std::vector<double>(n_, 0.0));
  const int ne = system_.eventCount();
  triggers_.resize(ne);
  for (int j = 0; j < ne; ++j) triggers_[j] = system_.trigger(j);
  w0_.assign(ne, 0.0);
  w1_.assign(ne, 0.0);
  crossings_.reserve(ne);
  stats_ = StepperStats{};
  memory_.reset(ne);
  kink_ = KinkRetry{};
}

void EventStepper::restart(double t) {
  derivative(t, y0_, k_[0]);
  for (int j = 0; j < static_cast<int>(triggers_.size()); ++j) w0_[j] = system_.witness(j, t, y0_.data());
}

void EventStepper::startSampling(double t, const StepperSettings& set, const Sampler& sampler) {
  clock_ = SampleClock{&sampler, set.sample_interval, t, 0};
  if (sampler && set.sample_interval > 0) {
    sampler(t, y0_.data());
    clock_.index = 1;
  }
}

void EventStepper::sampleThrough(double t0, double h, double t_stop) {
  const Sampler& sampler = *clock_.sampler;
  if (!sampler || clock_.interval <= 0) return;
  for (;;) {
    const double ts = clock_.t_start + clock_.index * clock_.interval;
    if (ts > t_stop + 1e-15) break;
    prepareDenseOutput(t0, h);
    interpolate(std::clamp((ts - t0) / h, 0.0, 1.0), ytmp_);
    sampler(ts, ytmp_.data());
    ++clock_.index;
  }
}

void EventStepper::PhaseStepMemory::reset(std::size_t events) {
  steps.assign(events, {});
  recording.assign(events, {});
  // Room for the longest phases measured (69 steps at accuracy 1e-13), so
  // that remembering a phase allocates nothing after the first hops.
  for (auto* lists : {&steps, &recording})
    for (std::vector<double>& v : *lists) v.reserve(kRememberedSteps);
  event = -1;
  step = 0;
}

void EventStepper::PhaseStepMemory::record(double h) {
  if (event < 0) return;
  recording[event].push_back(h);
  ++step;
}

double EventStepper::PhaseStepMemory::cap(double h) const {
  if (event >= 0 && step < steps[event].size() && steps[event][step] > 0)
    return std::min(h, steps[event][step]);
  return h;
}

void EventStepper::PhaseStepMemory::begin(int fired, double& h) {
  if (event >= 0) {
    steps[event].swap(recording[event]);
    recording[event].clear();
  }
  event = fired;
  step = 0;
  if (!steps[fired].empty() && steps[fired][0] > 0) h = steps[fired][0];
}

std::optional<StepperStop> EventStepper::guardStep(double t, double& h, const StepperSettings& set) {
  const bool last = t + h >= set.t_end;
  if (last) h = set.t_end - t;
  // Checked before every step, not only after a rejection: a step this
  // short is pure rounding (t + h can equal t), and the last step to
  // t_end may be shorter by right.
  else if (h < minStepSize(t))
    return StepperStop::StepSizeTooSmall;
  if (set.max_steps_per_phase > 0 && stats_.phase_steps >= set.max_steps_per_phase)
    return StepperStop::TooManySteps;
  ++stats_.phase_steps;
  return std::nullopt;
}

double EventStepper::retryAcrossKink(double t, double h, double err, double time_tol) {
  ++stats_.rejected;
  // A step that fails across a kink is retried to just past it, where
  // the kink is located on its interpolant: a step that straddles a
  // kink by dt errs by about the jump in the derivative times dt^2, so
  // halving onto it takes many rejections (up to 20 measured after an
  // XTSLIP takeoff), and a step that ends short of it is followed by
  // another that straddles it. The rejected step's interpolant places
  // the kink to within tens of microseconds; a retry that still fails
  // places it again on its own, far better, interpolant.
  const double to_kink = kinkCrossing(t, h, time_tol) - t;
  // A kink at the very start (the step before ended within rounding
  // short of it) is no reason to shorten the step.
  const bool aim = to_kink > kMinKinkAim * time_tol && to_kink < (1 - 1e-9) * h && kink_.aims < kMaxKinkAims;
  if (aim && kink_.h_past == 0) kink_.h_past = h;
  kink_.aims = aim ? kink_.aims + 1 : 0;
  return aim ? to_kink : h * stepFactor(err);
}

void EventStepper::acceptStep(double h, double err, const StepperSettings& set) {
  ++stats_.steps;
  // A step aimed at a kink says nothing of the size the phase needs: 0.
  if (memory_.event >= 0) memory_.record(kink_.aims == 0 ? std::min(set.max_step, h * stepFactor(err)) : 0.0);
  kink_.aims = 0;
}

EventStepper::EventInStep EventStepper::firstEventInStep(double t, double h, double time_tol) {
  const int nh = static_cast<int>(triggers_.size());
  EventInStep event{-1, t + h};
  // At the step's end, where its FSAL stage was evaluated.
  for (int j = 0; j < nh; ++j) w1_[j] = system_.witness(j, t + h, y1_.data());
  // The likeliest first (by the linear interpolation of the witness)
  // is located on the whole step; every other crossing only if its
  // witness has already crossed at the event found so far (a flight step
  // past the touchdown sees the hip cross the ground as well).
  crossings_.clear();
  for (int j = 0; j < nh; ++j)
    if (crossed(j, w0_[j], w1_[j])) crossings_.push_back({w0_[j] / (w0_[j] - w1_[j]), j});
  std::sort(crossings_.begin(), crossings_.end());
  for (const auto& [linear, j] : crossings_) {
    double hi = t + h, whi = w1_[j];
    if (event.handler >= 0) {
      prepareDenseOutput(t, h);
      interpolate((event.t - t) / h, ytmp_);
      whi = witness(j, event.t, ytmp_);
      if (!crossed(j, w0_[j], whi)) continue;
      hi = event.t;
    }
    event.t = locateCrossing(j, t, h, hi, w0_[j], whi, time_tol);
    event.handler = j;
  }
  return event;
}

void EventStepper::advance(double& t, double& h, double err, const StepperSettings& set) {
  sampleThrough(t, h, t + h);
  t += h;
  y0_.swap(y1_);
  k_[0].swap(k_[fsal_]);
  w0_.swap(w1_);
  // An enabled holonomic constraint (XTSLIP's stance) drifts under
  // integration of its acceleration form: once its position or velocity
  // error exceeds the projection accuracy, project the state back onto
  // it and restart the FSAL stage from there. Most steps drift less and
  // keep their FSAL stage.
  if (system_.project(t, y0_.data(), kProjectionAccuracy)) restart(t);
  h = std::min(set.max_step, h * stepFactor(err));
  h = memory_.cap(h);
  if (set.after_step) set.after_step();
}

bool EventStepper::fireEvent(double& t, double& h, const EventInStep& event, const StepperSettings& set) {
  // The state at the event from the accepted step's interpolant.
  sampleThrough(t, h, event.t);
  prepareDenseOutput(t, h);
  interpolate((event.t - t) / h, y1_);
  t = event.t;
  const bool kink = triggers_[event.handler].kink;
  const bool terminate = system_.handle(event.handler, t, y1_.data(), set.accuracy);
  y0_.swap(y1_);
  ++stats_.events;
  if (!kink) stats_.phase_steps = 0;
  if (set.after_step) set.after_step();
  if (terminate) return true;
  restart(t);
  if (kink) {
    if (kink_.h_past > 0) h = kink_.h_past;
  } else {
    memory_.begin(event.handler, h);
  }
  kink_.h_past = 0;
  return false;
}

StepperStop EventStepper::run(double& t, std::vector<double>& y, const StepperSettings& set,
                              const Sampler& sampler) {
  prepare(set);
  std::copy(y.begin(), y.end(), y0_.begin());
  const StepperStop stop = integrate(t, set, sampler);
  std::copy(y0_.begin(), y0_.end(), y.begin());
  return stop;
}

StepperStop EventStepper::integrate(double& t, const StepperSettings& set, const Sampler& sampler) {
  const double time_tol = std::min(1e-10, set.accuracy * 1e-3);
  restart(t);
  startSampling(t, set, sampler);
  double h = initialStep(t, set.max_step, set.accuracy);
  while (t < set.t_end) {
    if (const std::optional<StepperStop> stop = guardStep(t, h, set)) return *stop;
    const double err = rkStep(t, h, set.accuracy);
    if (!allFinite(y1_)) return StepperStop::NonFinite;
    if (err > 1.0) {
      h = retryAcrossKink(t, h, err, time_tol);
      continue;
    }
    acceptStep(h, err, set);
    const EventInStep event = firstEventInStep(t, h, time_tol);
    if (event.handler < 0)
      advance(t, h, err, set);
    else if (fireEvent(t, h, event, set))
      return StepperStop::Terminated;
  }
  return StepperStop::TimeLimit;
}

}  // namespace vppsim
