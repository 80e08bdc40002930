#include "benchmarks/work_precision_suite.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "benchmarks/decay_run.h"
#include "contact/data_path.h"
#include "solver/methods.h"

namespace railsim::benchmarks {
namespace {

const std::vector<std::string>& compared_channels() {
  static const std::vector<std::string> names = {"body.y",  "body.yaw", "body.roll", "ws1.y",
                                                 "ws2.y",   "ws3.y",    "ws4.y",     "ws1.yaw",
                                                 "ws2.yaw", "ws3.yaw",  "ws4.yaw"};
  return names;
}

struct Record {
  bool complete = false;
  std::string reason;
  std::vector<std::vector<double>> values;  ///< per compared channel, per sample
  solver::RunReport report;
};

Record record(const solver::CaseOverrides& overrides) {
  const auto case_file = solver::load_case(contact::data_path("cases/decay_3mm.json"), overrides);
  solver::Simulation simulation(case_file);
  std::vector<std::size_t> index;
  for (const auto& name : compared_channels()) {
    const auto& names = simulation.channel_names();
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) throw std::invalid_argument("work-precision: no channel " + name);
    index.push_back(static_cast<std::size_t>(it - names.begin()));
  }
  Record r;
  r.values.resize(index.size());
  r.report = simulation.run([&](double, const std::vector<double>& v) {
    for (std::size_t c = 0; c < index.size(); ++c) r.values[c].push_back(v[index[c]]);
    return true;
  });
  r.complete = r.report.complete;
  r.reason = r.report.reason;
  return r;
}

/// Largest over channels of max |x − x_ref| / max |x_ref|.
double relative_error(const Record& run, const Record& reference) {
  double worst = 0.0;
  for (std::size_t c = 0; c < reference.values.size(); ++c) {
    const auto& ref = reference.values[c];
    const auto& x = run.values[c];
    if (x.size() != ref.size()) return std::numeric_limits<double>::infinity();
    double scale = 0.0, diff = 0.0;
    for (std::size_t i = 0; i < ref.size(); ++i) {
      scale = std::max(scale, std::abs(ref[i]));
      diff = std::max(diff, std::abs(x[i] - ref[i]));
    }
    if (!std::isfinite(diff)) return std::numeric_limits<double>::infinity();
    if (scale > 0.0) worst = std::max(worst, diff / scale);
  }
  return worst;
}

std::string num(double v, int precision, bool scientific) {
  std::ostringstream out;
  if (scientific) out << std::scientific;
  out << std::setprecision(precision) << v;
  return out.str();
}

}  // namespace

SuiteOutput run_work_precision_suite(const WorkPrecisionOptions& options) {
  const MethodSetting reference_setting{"cvode",
                                        {{"rtol", 1e-10}, {"atol", 1e-14}, {"max_step", 0.001}}};
  const Record reference = record(decay_overrides(reference_setting, 0.0, options.duration));
  if (!reference.complete) {
    throw std::runtime_error("work-precision: the reference run failed: " + reference.reason);
  }
  std::vector<MethodSetting> settings = suite_methods();
  settings.insert(settings.begin() + 3,
                  {{"hht", {{"gamma", 0.15}}}, {"hht-paper", {{"gamma", 0.15}}}});
  settings.push_back({"arkode-erk", {}});

  SuiteOutput out;
  out.json = {
      {"suite", "work-precision"},       {"machine", machine_description()},
      {"duration", options.duration},    {"reference", "cvode rtol 1e-10 atol 1e-14 max_step 1 ms"},
      {"channels", compared_channels()}, {"reference_wall_time_s", reference.report.wall_time_s},
      {"rows", nlohmann::json::array()}};
  std::ostringstream md, csv;
  md << "Machine: " << machine_description() << ". Decay case, run.duration = " << options.duration
     << " s. Error: largest over body.y, body.yaw, body.roll, ws1-4.y, ws1-4.yaw of max|x - "
        "x_ref| / max|x_ref|, reference cvode rtol 1e-10; adaptive runs with atol = 1e-3 rtol.\n\n"
        "| method | step / rtol | error | wall [s] | force evals | steps |\n"
        "|---|---|---|---|---|---|\n";
  csv << "method,label,dt,rtol,complete,error,wall_time_s,force_evaluations,steps,reason\n";
  for (const auto& setting : settings) {
    const auto& info = solver::find_method(setting.method);
    const auto& grid = info.adaptive   ? options.rtols
                       : info.implicit ? options.implicit_steps
                                       : options.explicit_steps;
    for (double g : grid) {
      MethodSetting s = setting;
      if (info.adaptive) {
        s.params["rtol"] = g;
        s.params["atol"] = kAbsoluteScale * g;
      }
      const Record run = record(decay_overrides(s, info.adaptive ? 0.0 : g, options.duration));
      const double error =
          run.complete ? relative_error(run, reference) : std::numeric_limits<double>::infinity();
      const auto& st = run.report.statistics;
      const std::string label = setting_label(setting);
      const std::string where =
          info.adaptive ? "rtol " + num(g, 0, true) : num(g * 1e3, 3, false) + " ms";
      md << "| " << label << " | " << where << " | "
         << (run.complete ? num(error, 2, true) : "failed") << " | "
         << num(run.report.wall_time_s, 3, false) << " | " << st.force_evaluations << " | "
         << st.steps << " |\n";
      csv << std::setprecision(8) << setting.method << ',' << label << ','
          << (info.adaptive ? 0.0 : g) << ',' << (info.adaptive ? g : 0.0) << ','
          << (run.complete ? 1 : 0) << ',' << error << ',' << run.report.wall_time_s << ','
          << st.force_evaluations << ',' << st.steps << ",\"" << run.reason << "\"\n";
      nlohmann::json j = {{"method", setting.method},
                          {"label", label},
                          {"dt", info.adaptive ? 0.0 : g},
                          {"rtol", info.adaptive ? g : 0.0},
                          {"complete", run.complete},
                          {"statistics", solver::statistics_json(st)},
                          {"wall_time_s", run.report.wall_time_s}};
      if (run.complete) j["error"] = error;
      if (!run.reason.empty()) j["reason"] = run.reason;
      out.json["rows"].push_back(j);
    }
  }
  out.markdown = md.str();
  out.csv = csv.str();
  return out;
}

}  // namespace railsim::benchmarks
