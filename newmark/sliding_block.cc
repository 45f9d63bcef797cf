#include "newmark/sliding_block.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>

namespace slopesph::newmark {

namespace {

// One straight piece of the history as the excess acceleration e(tau) = a - a_y = excess0 +
// slope * tau, m/s^2, for tau in [0, length_s] from start_s.
struct Piece {
  double start_s;
  double length_s;
  double excess0;  // m/s^2
  double slope;    // m/s^3
  double excess(double tau) const { return excess0 + slope * tau; }
};

// Where on [from, length) a sticking block starts to slide, (N1)-(N2): at once when e > 0, or
// where a rising e crosses 0; length_s when it does not. A block that stopped on this piece had
// e <= 0 there and can start again only where a rising e crosses 0 (`after_stop`), which keeps
// round-off at the stop from restarting it at once.
double start_on_piece(const Piece& piece, double from, bool after_stop) {
  if (!after_stop && piece.excess(from) > 0.0) return from;
  if (piece.slope <= 0.0) return piece.length_s;
  const double crossing = -piece.excess0 / piece.slope;
  return crossing >= from && crossing < piece.length_s ? crossing : piece.length_s;
}

// The first x in (0, remaining] at which v(x) = v + e x + slope x^2 / 2 (the integral of (N1))
// returns to 0, if any. Roots by the cancellation-free form of the quadratic formula.
std::optional<double> stop_after(double v, double e, double slope, double remaining) {
  std::optional<double> stop;
  if (v <= 0.0) {
    // Just started (v = 0, e >= 0 up to round-off): it stops again only if e falls below 0.
    if (e > 0.0 && slope < 0.0) stop = -2.0 * e / slope;
  } else if (slope == 0.0) {
    if (e < 0.0) stop = -v / e;
  } else {
    const double discriminant = e * e - 2.0 * slope * v;
    if (discriminant >= 0.0) {
      const double q = -0.5 * (e + std::copysign(std::sqrt(discriminant), e));
      const double roots[2] = {q / (0.5 * slope), v / q};  // q != 0 since v > 0
      for (const double x : roots) {
        if (x > 0.0 && (!stop || x < *stop)) stop = x;
      }
    }
  }
  if (stop && *stop > remaining) stop.reset();
  return stop;
}

class Integrator {
 public:
  explicit Integrator(double yield_acceleration) : yield_(yield_acceleration) {}

  // The block over one straight piece: at most stop, start again (rising e) or start, stop
  // (falling e), so the loop ends after three passes.
  void advance(const Piece& piece) {
    double tau = 0.0;
    bool stopped_here = false;
    while (tau < piece.length_s) {
      if (!sliding_) {
        tau = start_on_piece(piece, tau, stopped_here);
        if (tau < piece.length_s) begin_episode(piece.start_s + tau);
        continue;
      }
      const double e = piece.excess(tau);
      const double remaining = piece.length_s - tau;
      const std::optional<double> stop = stop_after(velocity_, e, piece.slope, remaining);
      slide(stop.value_or(remaining), e, piece.slope, stop.has_value());
      tau = stop ? tau + *stop : piece.length_s;
      // A v that the formula puts at or below 0 at the piece's end, with no root before it, is a
      // stop lost to round-off: the block rests there, so that a sliding block always enters a
      // piece with v > 0 (stop_after's v = 0 case is a block that has just started).
      if (stop || velocity_ <= 0.0) {
        end_episode(piece.start_s + tau);
        stopped_here = true;
      }
    }
  }

  // After the last breakpoint the base rests (a = 0, e = -a_y): a sliding block stops after
  // v / a_y, having slid v^2 / (2 a_y) more.
  void finish_on_resting_base(double time_s) {
    if (!sliding_) return;
    const double duration = velocity_ / yield_;
    slide(duration, -yield_, 0.0, true);
    end_episode(time_s + duration);
    record(time_s + duration);
  }

  void record(double time_s) {
    result_.time_s.push_back(time_s);
    result_.relative_velocity_m_s.push_back(velocity_);
    result_.relative_displacement_m.push_back(displacement_);
  }

  NewmarkResult take_result() {
    result_.permanent_displacement_m = displacement_;
    result_.slid = !result_.episodes.empty();
    if (result_.slid) result_.sliding_start_s = result_.episodes.front().start_s;
    return std::move(result_);
  }

 private:
  // The exact integrals of (N1) and (N3) over x seconds of sliding from v with e(0) = e.
  void slide(double x, double e, double slope, bool ends_at_rest) {
    SlidingEpisode& episode = result_.episodes.back();
    const double turning = slope < 0.0 ? -e / slope : -1.0;  // dv/dt = 0: a maximum of v
    if (turning > 0.0 && turning < x) {
      const double peak = velocity_ + 0.5 * e * turning;
      episode.peak_velocity_m_s = std::max(episode.peak_velocity_m_s, peak);
    }
    const double slid = velocity_ * x + e * x * x / 2.0 + slope * x * x * x / 6.0;
    displacement_ += slid;
    episode.displacement_m += slid;
    velocity_ = ends_at_rest ? 0.0 : std::max(0.0, velocity_ + e * x + 0.5 * slope * x * x);
    episode.peak_velocity_m_s = std::max(episode.peak_velocity_m_s, velocity_);
  }

  void begin_episode(double time_s) {
    sliding_ = true;
    velocity_ = 0.0;
    result_.episodes.push_back(SlidingEpisode{time_s, time_s, 0.0, 0.0});
  }

  void end_episode(double time_s) {
    sliding_ = false;
    velocity_ = 0.0;
    result_.episodes.back().end_s = time_s;
  }

  double yield_;  // a_y, m/s^2
  bool sliding_ = false;
  double velocity_ = 0.0;      // v, m/s
  double displacement_ = 0.0;  // u, m
  NewmarkResult result_;
};

void check_input(const AccelerationHistory& history, const SlidingBlock& block) {
  const auto fail = [](const std::string& why) { throw std::invalid_argument("newmark: " + why); };
  if (history.time_s.size() != history.acceleration_m_s2.size()) {
    fail("time_s and acceleration_m_s2 differ in length");
  }
  if (!(block.yield_coefficient > 0.0) || !std::isfinite(block.yield_coefficient)) {
    fail("the yield coefficient k_y must be positive and finite");
  }
  if (!(block.gravity_m_s2 > 0.0) || !std::isfinite(block.gravity_m_s2)) {
    fail("gravity must be positive and finite");
  }
  for (std::size_t i = 0; i < history.time_s.size(); ++i) {
    if (!std::isfinite(history.time_s[i]) || !std::isfinite(history.acceleration_m_s2[i])) {
      fail("time " + std::to_string(i) + " or its acceleration is not finite");
    }
    if (i > 0 && history.time_s[i] < history.time_s[i - 1]) {
      fail("time " + std::to_string(i) + " is before the one preceding it");
    }
  }
}

}  // namespace

AccelerationHistory uniform_history(double time_step_s, const std::vector<double>& acceleration) {
  AccelerationHistory history;
  history.acceleration_m_s2 = acceleration;
  history.time_s.reserve(acceleration.size());
  for (std::size_t i = 0; i < acceleration.size(); ++i) {
    history.time_s.push_back(time_step_s * static_cast<double>(i));
  }
  return history;
}

NewmarkResult integrate_sliding_block(const AccelerationHistory& history, const SlidingBlock& block) {
  check_input(history, block);
  const double yield = block.yield_coefficient * block.gravity_m_s2;
  Integrator integrator(yield);
  const std::vector<double>& t = history.time_s;
  const std::vector<double>& a = history.acceleration_m_s2;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (i > 0 && t[i] > t[i - 1]) {
      const double length = t[i] - t[i - 1];
      const double slope = (a[i] - a[i - 1]) / length;
      integrator.advance(Piece{t[i - 1], length, a[i - 1] - yield, slope});
    }
    integrator.record(t[i]);
  }
  if (!t.empty()) integrator.finish_on_resting_base(t.back());
  return integrator.take_result();
}

}  // namespace slopesph::newmark
