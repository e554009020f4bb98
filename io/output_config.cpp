#include "io/output_config.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace shipnav::io {
namespace {

void check_range(const char* key, double v, double lo, double hi, const char* unit) {
  if (!(v >= lo && v <= hi)) {
    throw std::invalid_argument(std::string(key) + ": " + std::to_string(v) + " is out of range [" +
                                std::to_string(lo) + ", " + std::to_string(hi) + "] " + unit);
  }
}

}  // namespace

bool valid_61162_source_id(const std::string& id) {
  if (id.size() != 6) return false;
  for (std::size_t i = 0; i < id.size(); ++i) {
    const char c = id[i];
    const bool digit = c >= '0' && c <= '9';
    const bool upper = c >= 'A' && c <= 'Z';
    if (i < 2 ? !(digit || upper) : !digit) return false;
  }
  return true;
}

const char* to_string(NmeaUdpFormat f) noexcept {
  switch (f) {
    case NmeaUdpFormat::kPlain: return "plain";
    case NmeaUdpFormat::kIec61162_450: return "61162-450";
  }
  return "?";
}

std::string OutputConfig::path(const std::string& name) const {
  if (directory.empty() || (!name.empty() && name.front() == '/')) return name;
  return directory.back() == '/' ? directory + name : directory + "/" + name;
}

std::string OutputConfig::nmea_log_path() const { return nmea.log_enabled ? path(nmea.log_file) : std::string(); }

void OutputConfig::validate() const {
  check_range("output.nav_csv_interval_s", nav_csv_interval_s, 0.0, 3600.0, "s");
  check_range("output.track_interval_s", track_interval_s, 0.0, 86400.0, "s");
  const auto r = nmea.rates;
  check_range("output.nmea.rates.gga_hz", r.gga_hz, 0.0, 100.0, "Hz");
  check_range("output.nmea.rates.rmc_hz", r.rmc_hz, 0.0, 100.0, "Hz");
  check_range("output.nmea.rates.vtg_hz", r.vtg_hz, 0.0, 100.0, "Hz");
  check_range("output.nmea.rates.zda_hz", r.zda_hz, 0.0, 100.0, "Hz");
  check_range("output.nmea.rates.hdt_hz", r.hdt_hz, 0.0, 100.0, "Hz");
  check_range("output.nmea.rates.ths_hz", r.ths_hz, 0.0, 100.0, "Hz");
  check_range("output.nmea.rates.rot_hz", r.rot_hz, 0.0, 100.0, "Hz");
  check_range("output.nmea.rates.pashr_hz", r.pashr_hz, 0.0, 100.0, "Hz");
  if (nmea.udp_port < 1 || nmea.udp_port > 65535) {
    throw std::invalid_argument("output.nmea.udp.port: " + std::to_string(nmea.udp_port) +
                                " is out of range [1, 65535]");
  }
  if ((nav_csv || kml || gpx || nmea.log_enabled) && directory.empty()) {
    throw std::invalid_argument("output.directory: empty, but files are to be written");
  }
  if (nmea.log_enabled && (nmea.log_file.empty() || nmea.log_file.back() == '/')) {
    throw std::invalid_argument("output.nmea.log_file: '" + nmea.log_file + "' is not a file name");
  }
  if (nmea.udp_enabled && nmea.udp_host.empty()) throw std::invalid_argument("output.nmea.udp.host: empty");
  if (nmea.udp_enabled && nmea.udp_format == NmeaUdpFormat::kIec61162_450 && !valid_61162_source_id(nmea.udp_source_id)) {
    throw std::invalid_argument("output.nmea.udp.source_id: '" + nmea.udp_source_id +
                                "' is not an IEC 61162-450 source id (2 letters/digits + 4 digits, e.g. IN0001)");
  }
}

}  // namespace shipnav::io
