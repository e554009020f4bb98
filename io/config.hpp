#pragma once
/// @file
/// @brief The YAML configuration of shipnav: typed structs in SI units, loaded from YAML keys in human units
/// (unit in the key name, converted once on load), validated with key paths, printed back as the resolved
/// configuration. The keys themselves (path, type, unit, range, default, doc) are one table, see
/// io/config_schema.hpp; the reference is docs/CONFIG.md.
///
/// Typical use:
/// @code
///   shipnav::io::Config cfg = shipnav::io::load_config_file("configs/sim_short.yaml", {"simulation.seed=7"});
///   shipnav::SimulatedVoyage v = shipnav::simulate_voyage(cfg.simulation);
/// @endcode
#include <stdexcept>
#include <string>
#include <vector>

#include "io/filter_settings.hpp"
#include "init/init_config.hpp"
#include "io/input_config.hpp"
#include "io/dds_config.hpp"
#include "io/output_config.hpp"
#include "init/xy_config.hpp"
#include "nav/simulator.hpp"

namespace shipnav::io {

/// The resolved configuration (SI units throughout).
///
/// The sensor blocks (imu, gnss, gyrocompass, speed_log) describe the sensors; they use the nav/ spec structs
/// so that filters/ (which may not depend on io/) can take its noise model from the same structs. The
/// turn-on biases in `imu.errors` are always zero: a sensor spec has no known bias; the bias injected into a
/// simulation is `simulation.imu.errors.gyro_bias_radps / accel_bias_mps2` (YAML `simulation.injected_bias`).
///
/// `simulation` is assembled on load from the sensor blocks plus the YAML `simulation` section, and is ready
/// for simulate_voyage(). Code that edits a sensor block afterwards calls assemble_simulation().
///
/// NOTE: a default-constructed Config holds the nav/ struct defaults (e.g. no IMU noise, no voyage legs), not
/// the product defaults; those come from default_config() (= an empty YAML document).
struct Config {
  int schema_version = 1;
  ImuSimConfig imu;               ///< YAML `imu`
  GnssSimConfig gnss;             ///< YAML `gnss`
  HeadingSimConfig gyrocompass;   ///< YAML `gyrocompass`
  SpeedLogSimConfig speed_log;    ///< YAML `speed_log`
  SimulatorConfig simulation;     ///< YAML `simulation` + copies of the sensor blocks
  FilterSettings filter;          ///< YAML `filter` (+ the sensor-derived members, see assemble_filter)
  init::InitConfig init;          ///< YAML `init` (init/init_config.hpp)
  init::XyRefineConfig init_xy;   ///< YAML `init.xy` (init/xy_config.hpp)
  InputConfig input;              ///< YAML `input` (io/input_config.hpp)
  OutputConfig output;            ///< YAML `output` (io/output_config.hpp)
  DdsConfig dds;                  ///< YAML `dds` (io/dds_config.hpp)
};

/// One problem found in a configuration.
struct ConfigIssue {
  std::string path;      ///< dotted key path, e.g. "gnss.outages[1].end_s"; empty for whole-file problems
  std::string message;   ///< e.g. "0 is out of range [0.1, 20] Hz"
  std::string where;     ///< "file.yaml:12:5", "--set imu.rate_hz=0", or empty (a default / derived value)
  /// "path: message (where)", or "where: message" when there is no path.
  std::string to_string() const;
};

/// Thrown for every configuration problem. what() lists all issues of the file, one per line, each starting
/// with its key path (see ConfigIssue::to_string()).
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(std::vector<ConfigIssue> issues);
  const std::vector<ConfigIssue>& issues() const noexcept { return issues_; }

 private:
  std::vector<ConfigIssue> issues_;
};

/// Loads and validates a YAML file. `overrides` are "dotted.key=value" strings (value parsed as YAML: a
/// scalar, a flow sequence or a flow mapping) applied on top of the file and validated like file keys.
/// Throws ConfigError (missing or unreadable file, malformed YAML with line/column, every invalid key).
Config load_config_file(const std::string& path, const std::vector<std::string>& overrides = {});

/// As load_config_file, from YAML text; `source_name` is used in messages ("<string>" by default).
/// An empty text gives the defaults.
Config load_config_string(const std::string& yaml, const std::string& source_name = "<string>",
                          const std::vector<std::string>& overrides = {});

/// The product defaults (what an empty file gives): the paper's IMU (METHOD.md T1 noise, Sim A biases),
/// RTK GNSS, gyrocompass HDT, 30 min voyage from Tokyo Bay.
Config default_config();

/// Options of to_yaml().
struct YamlOptions {
  bool comments = false;  ///< append "# [unit] doc; range" to every key and a doc line above every section
};

/// The resolved configuration as YAML in human units, every key (for `shipnav check-config` and for
/// recording next to outputs). load_config_string(to_yaml(c)) reproduces c exactly (doubles are printed as
/// the shortest decimal that converts back to the same SI value). The white-noise pairs are printed in their
/// density form (gyro_arw_dpsh, accel_vrw_mpsph).
std::string to_yaml(const Config& cfg, const YamlOptions& options = {});

/// Copies the sensor blocks into cfg.simulation (imu, gnss, heading, speed_log), keeping the injected
/// biases already in cfg.simulation.imu.errors.
void assemble_simulation(Config& cfg);

}  // namespace shipnav::io
