#include "io/nav_nmea.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "io/nmea_emit.hpp"
#include "nav/earth.hpp"
#include "nav/rotation.hpp"

namespace shipnav::io {
namespace {

using filters::FilterMode;
using filters::NavSolution;

constexpr double kHalfPi = 1.5707963267948966;
/// Beyond these the values are not a ship's (and would overflow the fields): written empty.
constexpr double kMaxAbsAltitudeM = 99999.0;     // the parser's plausibility limit is 1e5 m
constexpr double kMaxAbsGeoidSeparationM = 999.0;
constexpr double kMaxSpeedMps = 999.0 * 1852.0 / 3600.0;  // 999 kn

bool finite_position(const NavSolution& s) {
  return std::isfinite(s.state.kin.pos.lat_rad) && std::isfinite(s.state.kin.pos.lon_rad) &&
         std::isfinite(s.state.kin.pos.h_m) && std::fabs(s.state.kin.pos.lat_rad) <= kHalfPi + 1e-12;
}

/// Initialised, valid and with a finite position: the sentences carry data.
bool usable(const NavSolution& s) { return s.valid && s.mode != FilterMode::kUninitialized && finite_position(s); }

bool gnss_aided(const NavSolution& s) { return s.mode == FilterMode::kGnssAided; }

/// Heading of the solution [rad] or nullopt (invalid solution, non-finite yaw).
std::optional<double> heading(const NavSolution& s) {
  if (!usable(s) || !std::isfinite(s.rpy.yaw_rad)) return std::nullopt;
  return s.rpy.yaw_rad;
}

/// Latitude clamped to [-90, 90] deg (a pole solution may exceed it by rounding).
double clamped_lat(const NavSolution& s) {
  return std::clamp(s.state.kin.pos.lat_rad, -kHalfPi, kHalfPi);
}

double horizontal_speed(const NavSolution& s) { return std::hypot(s.state.kin.v_n.x(), s.state.kin.v_n.y()); }

std::optional<double> sog(const NavSolution& s) {
  const double v = horizontal_speed(s);
  if (!std::isfinite(v) || v > kMaxSpeedMps) return std::nullopt;
  return v;
}

std::optional<double> cog(const NavSolution& s, const NavNmeaOptions& o) {
  const double v = horizontal_speed(s);
  if (!std::isfinite(v) || v < o.min_speed_for_course_mps || v > kMaxSpeedMps) return std::nullopt;
  return std::atan2(s.state.kin.v_n.y(), s.state.kin.v_n.x());  // NOTE: rad from true north, wrapped on output
}

/// FAA mode of the position / velocity sentences.
FaaMode faa_mode(const NavSolution& s, const NavNmeaAux& aux) {
  if (!usable(s)) return FaaMode::kNotValid;
  if (!gnss_aided(s)) return FaaMode::kEstimated;
  const GnssQuality q = aux.last_fix_quality.value_or(GnssQuality::kAutonomous);
  const FaaMode m = faa_mode_from_quality(q);
  // A fix that was fused is usable; qualities without an A/D mode (E, M, S, N) are not expected here, but an
  // aided solution is still a measured one: autonomous.
  return (m == FaaMode::kAutonomous || m == FaaMode::kDifferential) ? m : FaaMode::kAutonomous;
}

std::string emit_gga_nav(const NavSolution& s, const NavNmeaAux& aux, const NavNmeaOptions& o) {
  const bool ok = usable(s);
  int quality = 0;
  if (ok) {
    if (gnss_aided(s)) {
      quality = gga_quality_code(aux.last_fix_quality.value_or(GnssQuality::kAutonomous));
      // A fused fix of quality 0 or 6..8 is not an aided one: report autonomous.
      if (quality == 0 || (quality >= 6 && quality <= 8)) quality = 1;
    } else {
      quality = 6;  // estimated (dead reckoning)
    }
  }
  const bool aided = ok && gnss_aided(s);
  // NOTE: plain double + flag rather than std::optional (GCC 12 -Wmaybe-uninitialized false positive).
  const bool has_sep = aux.geoid_separation_m.has_value() &&
                       std::fabs(aux.geoid_separation_m.value_or(0.0)) <= kMaxAbsGeoidSeparationM;
  const double sep = has_sep ? aux.geoid_separation_m.value_or(0.0) : 0.0;
  const double alt = s.state.kin.pos.h_m - sep;
  const bool alt_ok = ok && std::fabs(alt) <= kMaxAbsAltitudeM;
  // Altitude precision falls back from mm to cm to dm if the sentence would exceed 82 characters (a 20 km
  // altitude, a 3-digit geoid separation, satellites and HDOP all present).
  for (int decimals = 3;; --decimals) {
    NmeaSentenceBuilder b(o.talker, "GGA");
    b.utc_time_of_day(s.t_ns, 2);
    if (ok) {
      b.latitude(clamped_lat(s)).longitude(s.state.kin.pos.lon_rad);
    } else {
      b.empty().empty().empty().empty();
    }
    b.integer(quality);
    if (aided && aux.num_satellites && *aux.num_satellites >= 0 && *aux.num_satellites <= 99) {
      b.integer(*aux.num_satellites, 2);
    } else {
      b.empty();
    }
    if (aided && aux.hdop && *aux.hdop >= 0.0) {
      b.fixed(std::min(*aux.hdop, 99.9), 1);  // clamped to the field width, as receivers do
    } else {
      b.empty();
    }
    if (alt_ok) {
      b.fixed(alt, decimals).character('M');
      if (has_sep) {
        b.fixed(sep, decimals).character('M');
      } else {
        b.empty().character('M');
      }
    } else {
      b.empty().empty().empty().empty();
    }
    b.empty().empty();  // DGPS age, station: not applicable to an INS output
    if (b.framed_length() <= kNmeaMaxSentenceLength || decimals == 1) return b.finish();
  }
}

std::string emit_rmc_nav(const NavSolution& s, const NavNmeaAux& aux, const NavNmeaOptions& o) {
  RmcData d;
  d.t_ns = s.t_ns;
  d.mode = faa_mode(s, aux);
  if (d.mode != FaaMode::kNotValid) {
    d.lat_rad = clamped_lat(s);
    d.lon_rad = s.state.kin.pos.lon_rad;
    d.sog_mps = sog(s);
    d.cog_rad = cog(s, o);
  }
  return emit_rmc(o.talker, d);
}

std::string emit_vtg_nav(const NavSolution& s, const NavNmeaAux& aux, const NavNmeaOptions& o) {
  VtgData d;
  d.mode = faa_mode(s, aux);
  if (d.mode != FaaMode::kNotValid) {
    d.sog_mps = sog(s);
    d.cog_true_rad = cog(s, o);
  }
  return emit_vtg(o.talker, d);
}

std::string emit_rot_nav(const std::optional<double>& rate_radps, const NavNmeaOptions& o) {
  NmeaSentenceBuilder b(o.talker, "ROT");
  const std::optional<double> dpm = rate_radps ? std::optional<double>(*rate_radps * rot::kRadToDeg * 60.0)
                                               : std::nullopt;
  // NOTE: beyond +-9999.9 deg/min (166 deg/s, no ship turns like that) the field width is exceeded: invalid.
  if (dpm && std::isfinite(*dpm) && std::fabs(*dpm) < 9999.95) {
    b.fixed(*dpm, 1).character('A');
  } else {
    b.empty().character('V');
  }
  return b.finish();
}

/// Degrees, clamped to the 6-character field "99.999" (a sigma that large means "unknown attitude" anyway).
std::optional<double> sigma_deg(double sigma_rad) {
  if (!std::isfinite(sigma_rad) || sigma_rad < 0.0) return std::nullopt;
  return std::min(sigma_rad * rot::kRadToDeg, 99.999);
}

/// PASHR in the Applanix POS MV layout ("$PASHR,hhmmss.sss,HHH.HH,T,RRR.RR,PPP.PP,heave,rr.rrr,pp.ppp,hh.hhh,
/// Q,A"), which the Trimble and NovAtel documents reproduce and pynmea2 decodes (its ASHRATT class, which needs
/// exactly three decimals in the time). Roll + = starboard down (port up), pitch + = bow up, heading true;
/// heave positive up [m]; sigmas 1-sigma [deg].
/// Field 10 (GNSS quality, Applanix): 0 no GNSS, 1 non-RTK GNSS, 2 RTK fixed; here from the last fused fix
/// while GNSS-aided, 0 otherwise. Field 11 (aiding status, Applanix "IMU status"): 0 no aiding, 1 GNSS aiding,
/// 2 GNSS + heading aiding (a gyrocompass heading fused within the last 10 s); coasting gives 0 (Applanix has no
/// code for heading-only aiding; the THS mode E says the same).
std::optional<std::string> emit_pashr_nav(const NavSolution& s, const NavNmeaAux& aux) {
  const auto hdg = heading(s);
  if (!hdg || !std::isfinite(s.rpy.roll_rad) || !std::isfinite(s.rpy.pitch_rad)) return std::nullopt;
  NmeaSentenceBuilder b("PASHR");
  b.utc_time_of_day(s.t_ns, 3);
  b.angle_0_360(*hdg * rot::kRadToDeg, 2).character('T');
  // Roll within [-180, 180], pitch within [-90, 90] by construction of z-y-x angles; clamp rounding overshoot.
  b.fixed(std::clamp(s.rpy.roll_rad * rot::kRadToDeg, -180.0, 180.0), 2);
  b.fixed(std::clamp(s.rpy.pitch_rad * rot::kRadToDeg, -90.0, 90.0), 2);
  if (aux.heave_up_m && std::isfinite(*aux.heave_up_m) && std::fabs(*aux.heave_up_m) < 99.995) {
    b.fixed(*aux.heave_up_m, 2);
  } else {
    b.empty();
  }
  b.fixed_or_empty(sigma_deg(s.sigma_rpy_rad.x()), 3);
  b.fixed_or_empty(sigma_deg(s.sigma_rpy_rad.y()), 3);
  b.fixed_or_empty(sigma_deg(s.sigma_rpy_rad.z()), 3);
  int gnss_quality = 0;
  int aiding = 0;
  if (gnss_aided(s)) {
    const GnssQuality q = aux.last_fix_quality.value_or(GnssQuality::kAutonomous);
    gnss_quality = q == GnssQuality::kRtkFixed ? 2 : 1;
    const TimeNs last_heading = s.health.heading.last_fused_ns;
    const bool heading_recent =
        last_heading != filters::kNever && s.t_ns - last_heading <= 10 * kNsPerSecond && last_heading <= s.t_ns;
    aiding = heading_recent ? 2 : 1;
  }
  b.integer(gnss_quality).integer(aiding);
  return b.finish();
}

}  // namespace

const char* to_string(NavSentence s) noexcept {
  switch (s) {
    case NavSentence::kGga: return "GGA";
    case NavSentence::kRmc: return "RMC";
    case NavSentence::kVtg: return "VTG";
    case NavSentence::kZda: return "ZDA";
    case NavSentence::kHdt: return "HDT";
    case NavSentence::kThs: return "THS";
    case NavSentence::kRot: return "ROT";
    case NavSentence::kPashr: return "PASHR";
    case NavSentence::kCount: break;
  }
  return "?";
}

std::optional<double> heading_rate_from_body_rates(const filters::NavSolution& sol,
                                                   const Eigen::Vector3d& omega_ib_b_radps) {
  const KinematicState& k = sol.state.kin;
  // omega_in_n = omega_ie_n + omega_en_n; the body rate relative to the navigation frame removes it (resolved
  // in the body frame) from the bias-corrected gyro rate (Groves 2nd ed. section 5.4, attitude update).
  const Eigen::Vector3d omega_in_n = wgs84::earth_rate_n(k.pos.lat_rad) + wgs84::transport_rate_n(k.pos.lat_rad, k.pos.h_m, k.v_n);
  const Eigen::Matrix3d C_bn = k.q_nb.normalized().toRotationMatrix().transpose();
  const Eigen::Vector3d omega_nb_b = omega_ib_b_radps - sol.state.gyro_bias_b - C_bn * omega_in_n;
  const double phi = sol.rpy.roll_rad;
  const double theta = sol.rpy.pitch_rad;
  // z-y-x Euler rates: omega_nb_b = [phi' - psi' s_theta; theta' c_phi + psi' s_phi c_theta;
  //                                  -theta' s_phi + psi' c_phi c_theta]  =>  s_phi w_y + c_phi w_z = psi' c_theta.
  const double c_theta = std::cos(theta);
  if (!(std::fabs(c_theta) > 1e-9)) return std::nullopt;
  const double psi_dot = (std::sin(phi) * omega_nb_b.y() + std::cos(phi) * omega_nb_b.z()) / c_theta;
  if (!std::isfinite(psi_dot)) return std::nullopt;
  return psi_dot;
}

std::optional<std::string> emit_nav_sentence(NavSentence type, const filters::NavSolution& sol,
                                             const NavNmeaAux& aux, const std::optional<double>& rate_of_turn_radps,
                                             const NavNmeaOptions& options) {
  switch (type) {
    case NavSentence::kGga: return emit_gga_nav(sol, aux, options);
    case NavSentence::kRmc: return emit_rmc_nav(sol, aux, options);
    case NavSentence::kVtg: return emit_vtg_nav(sol, aux, options);
    case NavSentence::kZda: return emit_zda(options.talker, sol.t_ns);
    case NavSentence::kHdt: return emit_hdt(options.talker, heading(sol));
    case NavSentence::kThs: {
      const auto h = heading(sol);
      const ThsMode mode = !h ? ThsMode::kInvalid : gnss_aided(sol) ? ThsMode::kAutonomous : ThsMode::kEstimated;
      return emit_ths(options.talker, h, mode);
    }
    case NavSentence::kRot:
      return emit_rot_nav(usable(sol) ? rate_of_turn_radps : std::nullopt, options);
    case NavSentence::kPashr: return emit_pashr_nav(sol, aux);
    case NavSentence::kCount: break;
  }
  throw std::invalid_argument("emit_nav_sentence: not a sentence type");
}

NavNmeaEncoder::NavNmeaEncoder(NavNmeaOptions options) : opt_(std::move(options)) {
  if (!(opt_.min_speed_for_course_mps >= 0.0)) {
    throw std::invalid_argument("NavNmeaOptions.min_speed_for_course_mps must be >= 0");
  }
  if (!(opt_.max_heading_difference_gap_s >= 0.0)) {
    throw std::invalid_argument("NavNmeaOptions.max_heading_difference_gap_s must be >= 0");
  }
  NmeaSentenceBuilder probe(opt_.talker, "ZDA");  // throws NmeaError for a bad talker
  (void)probe;
}

void NavNmeaEncoder::update(const filters::NavSolution& sol, const NavNmeaAux& aux) {
  sol_ = sol;
  aux_ = aux;
  have_ = true;
  rot_radps_.reset();
  const auto hdg = heading(sol);
  if (!hdg) {
    prev_valid_t_ns_.reset();
    return;
  }
  if (aux.omega_ib_b_radps && aux.omega_ib_b_radps->allFinite()) {
    rot_radps_ = heading_rate_from_body_rates(sol, *aux.omega_ib_b_radps);
  } else if (prev_valid_t_ns_ && sol.t_ns > *prev_valid_t_ns_ &&
             to_seconds(sol.t_ns - *prev_valid_t_ns_) <= opt_.max_heading_difference_gap_s) {
    // Backward difference of the unwrapped heading: the mean rate over the last output interval.
    rot_radps_ = rot::wrap_pi(*hdg - prev_yaw_rad_) / to_seconds(sol.t_ns - *prev_valid_t_ns_);
  }
  prev_valid_t_ns_ = sol.t_ns;
  prev_yaw_rad_ = *hdg;
}

std::optional<std::string> NavNmeaEncoder::sentence(NavSentence type) const {
  if (!have_) return std::nullopt;
  return emit_nav_sentence(type, sol_, aux_, rot_radps_, opt_);
}

}  // namespace shipnav::io
