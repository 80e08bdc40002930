// The `work-precision` bench suite: accuracy against cost on two stretches of motion, the
// decay case (its first `duration` s) and a stretch of the 3 km track (from `track_start`, for
// `track_duration`: straight, the first transition and the start of the arc).
// Reference: cvode at rtol 1e-10 (atol 1e-14, max_step = the output interval). Error of a run:
// for each of the car-body and wheelset channels (body.y, body.yaw, body.roll, ws1…4.y,
// ws1…4.yaw), the largest difference from the reference over the output samples divided by
// the channel's largest reference magnitude; the error is the largest of these (relative).
// Channels whose reference stays below kNegligible are left out (the symmetric decay case
// has no body yaw: its reference is round-off, ~1e-9 rad, and any ratio to it is noise).
// One table and one figure (error against wall time, log-log) per stretch.
// Runs: every fixed-step method over a grid of steps (explicit ones over smaller steps), the
// adaptive ones over a range of rtol, each with atol = kAbsoluteScale · rtol (a fixed atol, such
// as the default 1e-8, would cap their accuracy: an error floor near 4e-3 at any rtol). Cost:
// wall time and force evaluations.
#pragma once

#include <vector>

#include "benchmarks/oscillator_suite.h"

namespace railsim::benchmarks {

/// Displacement scale of the decay case's motion [m, rad; m/s, rad/s for the rates]: the
/// adaptive runs use atol = kAbsoluteScale · rtol.
constexpr double kAbsoluteScale = 1e-3;
/// Reference magnitude below which a channel does not move [m, rad].
constexpr double kNegligible = 1e-6;

struct WorkPrecisionOptions {
  double duration = 2.0;        ///< decay stretch: simulated time [s]
  double track_start = 190.0;   ///< track stretch: start distance [m]
  double track_duration = 8.0;  ///< track stretch: simulated time [s] (160 m at 20 m/s)
  std::vector<double> implicit_steps = {0.004, 0.002, 0.001, 0.0005, 0.00025};  ///< [s]
  std::vector<double> explicit_steps = {0.0002, 0.0001, 0.00005};               ///< [s]
  std::vector<double> rtols = {1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8};
};

SuiteOutput run_work_precision_suite(const WorkPrecisionOptions& options = {});

}  // namespace railsim::benchmarks
