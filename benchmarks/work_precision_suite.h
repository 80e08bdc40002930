// The `work-precision` bench suite: accuracy against cost on the decay case.
// Reference: cvode at rtol 1e-10 (atol 1e-14, max_step = the output interval). Error of a run:
// for each of the car-body and wheelset channels (body.y, body.yaw, body.roll, ws1…4.y,
// ws1…4.yaw), the largest difference from the reference over the output samples divided by
// the channel's largest reference magnitude; the error is the largest of these (relative).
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

struct WorkPrecisionOptions {
  double duration = 2.0;  ///< simulated time [s]
  std::vector<double> implicit_steps = {0.004, 0.002, 0.001, 0.0005, 0.00025};  ///< [s]
  std::vector<double> explicit_steps = {0.0002, 0.0001, 0.00005};               ///< [s]
  std::vector<double> rtols = {1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8};
};

SuiteOutput run_work_precision_suite(const WorkPrecisionOptions& options = {});

}  // namespace railsim::benchmarks
