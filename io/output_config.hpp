#pragma once
/// @file
/// @brief The `output` configuration section: where a run writes its files and what it sends. Plain structs,
/// SI inside; keys in io/config_section_output.cpp. The consumers turn it into their own options:
/// make_nmea_output_options() (io/nmea_output.hpp), make_track_recorder_options() (io/track_recorder.hpp);
/// nav_csv / nav_csv_interval_s are read by the run's navigation CSV writer.
#include <array>
#include <cstdint>
#include <string>

namespace shipnav::io {

/// How NMEA sentences go over UDP.
enum class NmeaUdpFormat : std::uint8_t {
  kPlain,         ///< the sentences as text, several per datagram (OpenCPN, most chart plotters)
  kIec61162_450,  ///< "UdPbC\0" + per sentence a TAG block "\s:<source>,n:<count>*hh\" (IEC 61162-450)
};
/// An IEC 61162-450 source id: 2 letters or digits then 4 digits ("IN0001").
bool valid_61162_source_id(const std::string& id);

/// "plain", "61162-450".
const char* to_string(NmeaUdpFormat f) noexcept;

/// Default UDP destination port of the NMEA output: one above the usual NMEA input port 10110, so that our
/// input and our output on one host do not collide.
inline constexpr int kNmeaOutputDefaultPort = 10111;

/// Output rates [Hz] of the navigation sentences; 0 = off.
struct NmeaRates {
  double gga_hz = 1.0;
  double rmc_hz = 1.0;
  double vtg_hz = 1.0;
  double zda_hz = 1.0;
  double hdt_hz = 10.0;
  double ths_hz = 10.0;
  double rot_hz = 10.0;
  double pashr_hz = 10.0;
  /// In io::NavSentence order (GGA, RMC, VTG, ZDA, HDT, THS, ROT, PASHR).
  std::array<double, 8> as_array() const { return {gga_hz, rmc_hz, vtg_hz, zda_hz, hdt_hz, ths_hz, rot_hz, pashr_hz}; }
};

struct NmeaOutputConfig {
  bool log_enabled = true;           ///< write the sentences to a log file in the output directory
  std::string log_file = "nav.nmea"; ///< file name, relative to OutputConfig::directory unless absolute
  bool udp_enabled = false;
  std::string udp_host = "127.0.0.1";  ///< IPv4 destination (unicast, multicast or broadcast address)
  int udp_port = kNmeaOutputDefaultPort;
  NmeaUdpFormat udp_format = NmeaUdpFormat::kPlain;
  std::string udp_source_id = "IN0001";  ///< IEC 61162-450 source id (2 letters/digits + 4 digits)
  NmeaRates rates;
};

struct OutputConfig {
  std::string directory = "shipnav-out";  ///< created if missing
  bool nav_csv = true;                    ///< navigation CSV (written by the run's CSV writer)
  double nav_csv_interval_s = 1.0;        ///< [s]; 0 = every solution
  bool kml = true;                        ///< KML 2.2 track at the end of the run
  bool gpx = true;                        ///< GPX 1.1 track at the end of the run
  double track_interval_s = 1.0;          ///< track point spacing [s]; 0 = every solution
  NmeaOutputConfig nmea;

  /// Path of a file in the output directory (`name` unchanged when absolute or when directory is empty).
  std::string path(const std::string& name) const;
  /// Path of the NMEA log, or "" when the log is off.
  std::string nmea_log_path() const;
  /// Throws std::invalid_argument naming the field ("output.nmea.udp.port: 0 is out of range [1, 65535]").
  void validate() const;
};

}  // namespace shipnav::io
