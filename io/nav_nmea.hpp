#pragma once
/// @file
/// @brief The navigation solution as NMEA 0183 output sentences of an integrated navigation system (talker
/// "IN", ECOSYSTEM.md section 2c): INGGA, INRMC, INVTG, INZDA, INHDT, INTHS, INROT and the proprietary PASHR
/// attitude sentence. Built on io/nmea_emit.hpp (framing, checksum, number formats, 82-character limit).
///
/// Validity, from the solution's mode (filters::FilterMode) and `valid` flag:
///
/// | sentence | GNSS-aided                         | coasting (heading-only / free inertial) | invalid / uninitialised |
/// |----------|------------------------------------|-----------------------------------------|-------------------------|
/// | GGA      | quality of the last fused fix      | quality 6 (estimated), sats/HDOP empty  | quality 0, fields empty |
/// | RMC      | status A, mode A/D (from quality)  | status V, mode E                        | status V, mode N, empty |
/// | VTG      | mode A/D                           | mode E                                  | mode N, empty           |
/// | ZDA      | time (always, from t_ns)           | time                                    | time                    |
/// | HDT      | heading                            | heading                                 | empty                   |
/// | THS      | heading, mode A                    | heading, mode E                         | empty, mode V           |
/// | ROT      | rate, status A                     | rate, status A                          | empty, status V         |
/// | PASHR    | GNSS quality 1/2, aiding 1/2       | GNSS quality 0, aiding 0                | not emitted             |
///
/// NOTE: "coasting" for RMC/VTG/THS/GGA means any mode other than kGnssAided: in kHeadingCoasting the heading
/// is still measured by the gyrocompass, but the issue (and ECOSYSTEM.md) ask for E while coasting without GNSS,
/// so that a display shows the whole solution as dead reckoning; the heading itself stays in HDT/THS.
///
/// Positions, velocities and attitude are those of the solution (the IMU); no lever arm to another reference
/// point is applied.
///
/// Field formats (each sentence fits 82 characters at any representable value, tested at the extremes):
///   GGA altitude / geoid separation 3 decimals [m] (2, then 1 when the sentence would exceed 82 characters),
///   SOG 3 decimals [kn] (km/h in VTG), COG / heading 2 decimals [deg], ROT 1 decimal [deg/min], PASHR time
///   hhmmss.sss, angles 2 decimals [deg], heave 2 decimals [m], sigmas 3 decimals [deg] (clamped to 99.999).
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "filters/nav_solution.hpp"
#include "nav/samples.hpp"

namespace shipnav::io {

/// The output sentences of the navigation solution.
enum class NavSentence : std::uint8_t { kGga, kRmc, kVtg, kZda, kHdt, kThs, kRot, kPashr, kCount };
inline constexpr std::size_t kNavSentenceCount = static_cast<std::size_t>(NavSentence::kCount);
/// "GGA", "RMC", "VTG", "ZDA", "HDT", "THS", "ROT", "PASHR".
const char* to_string(NavSentence s) noexcept;

/// What the solution does not carry but some sentences report. Everything is optional; absent values give the
/// documented fallbacks (empty fields where the field may be empty).
struct NavNmeaAux {
  /// Quality of the last fused GNSS fix (GGA field 6 and the RMC/VTG mode while GNSS-aided). Absent while
  /// GNSS-aided: autonomous (1). NOTE: filters::HealthReport does not record the fix quality, so the caller
  /// (which pushes the fixes) passes it.
  std::optional<GnssQuality> last_fix_quality;
  std::optional<int> num_satellites;        ///< of the last fused fix (GGA, 0..99), written only while GNSS-aided
  std::optional<double> hdop;               ///< of the last fused fix (GGA), written only while GNSS-aided
  /// Geoid height above the ellipsoid [m] (e.g. from the input GGA). Absent: the GGA altitude field carries the
  /// ellipsoidal height and the geoid-separation field is empty (Debian has no geoid grid).
  std::optional<double> geoid_separation_m;
  /// Latest IMU angular rate omega_ib_b [rad/s] (raw, the solution's gyro bias is subtracted here). Absent:
  /// the rate of turn comes from the heading difference of consecutive solutions (NavNmeaEncoder).
  std::optional<Eigen::Vector3d> omega_ib_b_radps;
  /// Heave [m], positive up (PASHR field 6). The solution has no heave filter; absent: empty field.
  std::optional<double> heave_up_m;
};

struct NavNmeaOptions {
  std::string talker = "IN";  ///< integrated navigation (IEC 61162-1); any 2-character talker
  /// Below this horizontal speed the course over ground is written empty (its direction is noise) [m/s].
  double min_speed_for_course_mps = 0.05;
  /// Longest gap between two solutions over which the rate of turn is differentiated from the heading [s].
  double max_heading_difference_gap_s = 2.0;
};

/// Rate of change of the heading (yaw) [rad/s], + = bow turns to starboard (clockwise seen from above, the
/// sign of ROT). From the body rate relative to the navigation frame,
///   omega_nb_b = (omega_ib_b - b_g) - C_bn (omega_ie_n + omega_en_n)       (Groves 2nd ed. eq. 5.37 terms)
/// and the z-y-x Euler-angle rates psi_dot = (sin(phi) w_y + cos(phi) w_z) / cos(theta). nullopt when the
/// result is not finite (pitch at +-90 deg, a pole).
std::optional<double> heading_rate_from_body_rates(const filters::NavSolution& sol,
                                                   const Eigen::Vector3d& omega_ib_b_radps);

/// One sentence for one solution, or nullopt when the sentence has nothing to say (PASHR of an invalid
/// solution). `rate_of_turn_radps` feeds ROT (absent: empty field, status V). Throws NmeaError only for invalid
/// options (a bad talker); every solution value (NaN, beyond range) gives empty fields instead.
std::optional<std::string> emit_nav_sentence(NavSentence type, const filters::NavSolution& sol,
                                             const NavNmeaAux& aux, const std::optional<double>& rate_of_turn_radps,
                                             const NavNmeaOptions& options = {});

/// Stateful front end: remembers the previous solution so the rate of turn can be differentiated from the
/// heading when no body rate is given. Feed every solution in time order with update(), then ask for sentences.
class NavNmeaEncoder {
 public:
  /// Throws NmeaError for an invalid talker, std::invalid_argument for a negative option.
  explicit NavNmeaEncoder(NavNmeaOptions options = {});

  /// Takes the current solution. The rate of turn is heading_rate_from_body_rates() when aux has a body rate,
  /// else the wrapped heading difference to the previous valid solution divided by the time step (when it is
  /// at most max_heading_difference_gap_s old), else unknown.
  void update(const filters::NavSolution& sol, const NavNmeaAux& aux = {});

  /// The sentence for the current solution (nullopt before the first update() or when the sentence has nothing
  /// to say).
  std::optional<std::string> sentence(NavSentence type) const;

  const filters::NavSolution& solution() const noexcept { return sol_; }
  std::optional<double> rate_of_turn_radps() const noexcept { return rot_radps_; }
  const NavNmeaOptions& options() const noexcept { return opt_; }

 private:
  NavNmeaOptions opt_;
  filters::NavSolution sol_;
  NavNmeaAux aux_;
  bool have_ = false;
  std::optional<double> rot_radps_;
  std::optional<TimeNs> prev_valid_t_ns_;
  double prev_yaw_rad_ = 0.0;
};

}  // namespace shipnav::io
