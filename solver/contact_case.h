// The contact of a wheelset as a case file gives it (the "contact" section, and a wheelset's
// own "contact" keys over it): materials, friction, creep law, and the geometry — the wheel and
// rail profiles and where they stand, or the textbook cone on a knife-edge rail. The tables and
// creep laws are built once per distinct setting and shared by the wheelsets that use it.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "contact/linear_creep.h"
#include "model/vehicle_description.h"
#include "solver/json_fields.h"

namespace railsim::solver {

struct ContactSettings {
  std::string wheel_profile, rail_profile;  ///< resolved paths; "" when not given
  contact::WheelsetTrackGeometry track_geometry;
  /// Half range of the profile table [m]; 0: to the flange tip (build_to_flange_tip).
  double table_y_max = 0.0;
  double table_dy = 0.0001;  ///< step of the table [m]
  /// Standard deviation of the average across contact-point jumps [m]; 0: the rigid jumps
  /// (contact/jump_regularisation.h).
  double jump_smoothing = 0.0;
  double youngs_modulus = 2.1e11, poisson = 0.28, mu = 0.4, kalker_reduction = 1.0;
  std::string creep_model = "fastsim";
  model::RollingRadiusChoice rolling_radius = model::RollingRadiusChoice::kMean;
  bool cone = false;                                   ///< "geometry": {"type": "cone"}
  double conicity = 0.0, b0 = 0.0, cone_y_max = 0.05;  ///< λ [-], b0 [m], half range [m]
  contact::LinearCreepCoefficients coefficients;       ///< "linear_fixed" [N, N, N·m, N·m²]
  bool has_coefficients = false;
};

/// Reads the keys of `section` into `settings`. `base`: the case's "contact" section, whose
/// required keys (nominal_radius, mu) must be there; otherwise a wheelset's overrides.
void read_contact(const JsonSection& section, bool base, ContactSettings& settings);

/// The track's gauge deviations the contact must take (model/track_irregularity.h, component
/// gauge, + wider): their least and largest value [m], and the case's "track" section, blamed
/// for a gauge the contact geometry cannot take. min = max = 0: one gauge.
struct GaugeVariation {
  double min = 0.0, max = 0.0;
  const JsonSection* track = nullptr;
  bool varies() const { return min != 0.0 || max != 0.0; }
};

/// Builds the contact of one wheelset, sharing tables and creep laws with the wheelsets built
/// before. A missing profile or coefficient is blamed on the case's `contact` section.
class ContactBuilder {
 public:
  /// `build_tables` false: settings are checked, no table or creep law is made. A varying
  /// `gauge`: profile contacts also get tables at several gauges covering it
  /// (contact/gauge_geometry_tables.h, step contact::kGaugeTableSpacing); a cone is refused.
  explicit ContactBuilder(bool build_tables = true, GaugeVariation gauge = {})
      : build_tables_(build_tables), gauge_(gauge) {}
  model::WheelsetContact build(const ContactSettings& settings, const JsonSection& contact);

 private:
  /// The profile table of `settings` (cached by its key).
  std::shared_ptr<const contact::ContactGeometryTable> profile_table(
      const ContactSettings& settings);
  /// The profile tables of `settings` at the gauges of gauge_ (cached).
  std::shared_ptr<const contact::GaugeGeometryTables> gauge_tables(const ContactSettings& settings);

  std::map<std::string, std::shared_ptr<const contact::ContactGeometryTable>> tables_;
  std::map<std::string, std::shared_ptr<const contact::GaugeGeometryTables>> gauge_tables_;
  std::map<std::string, std::shared_ptr<const contact::CreepForceModel>> creep_;
  bool build_tables_ = true;
  GaugeVariation gauge_;
};

}  // namespace railsim::solver
