// The `speed` bench suite: cost of the 3 km track case (cases/track_3km.json) per method —
// wall time, steps, force and Jacobian evaluations and real-time factor (wall / simulated).
// Fixed-step methods run at their largest stable step on the decay case (from the stability
// suite when it ran in the same process, else found here by bisection to 10 %), capped at
// dt_cap; when that step fails on the track (curves load the flanges), at half of it, once.
// Adaptive methods run at rtol 1e-6. The whole track is run (duration 0: the case's 149.5 s);
// a shorter `duration` [s] runs its first part only.
#pragma once

#include "benchmarks/oscillator_suite.h"

namespace railsim::benchmarks {

struct SpeedOptions {
  double duration = 0.0;  ///< simulated time [s]; 0: the whole case
  double dt_cap = 0.005;  ///< largest fixed step used [s]
  double rtol = 1e-6;
};

SuiteOutput run_speed_suite(const SpeedOptions& options = {});

}  // namespace railsim::benchmarks
