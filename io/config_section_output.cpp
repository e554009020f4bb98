// Keys of the `output` section (io/output_config.hpp).
#include "io/config_keys.hpp"
#include "io/output_config.hpp"

namespace shipnav::io::schema {

void output_keys(Keys& k) {
  KeyInfo& dir = k.text("directory", "shipnav-out", "directory of the run's files (created if missing)",
                        SHIPNAV_CFG(output.directory));
  dir.check = [](const Value& v) -> std::string {
    return std::get<std::string>(v).empty() ? "must not be empty" : "";
  };
  k.boolean("nav_csv", true, "write the navigation CSV", SHIPNAV_CFG(output.nav_csv));
  k.number("nav_csv_interval_s", kSec, closed(0.0, 3600.0), 1.0, "navigation CSV row spacing; 0 = every solution",
           SHIPNAV_CFG(output.nav_csv_interval_s));
  k.boolean("kml", true, "write the KML 2.2 track (GNSS outages as separate segments) at the end",
            SHIPNAV_CFG(output.kml));
  k.boolean("gpx", true, "write the GPX 1.1 track (one trkseg per aided / outage stretch) at the end",
            SHIPNAV_CFG(output.gpx));
  k.number("track_interval_s", kSec, closed(0.0, 86400.0), 1.0,
           "KML/GPX track point spacing; 0 = every solution (mode changes are always recorded)",
           SHIPNAV_CFG(output.track_interval_s));

  Keys nmea = k.sub("nmea");
  nmea.boolean("log", true, "write the output sentences to output.nmea.log_file (nav.nmea) in the output directory",
               SHIPNAV_CFG(output.nmea.log_enabled));
  KeyInfo& log_file = nmea.text("log_file", "nav.nmea", "NMEA log file name (appended to), relative to the directory",
                                SHIPNAV_CFG(output.nmea.log_file));
  log_file.check = [](const Value& v) -> std::string {
    const auto& s = std::get<std::string>(v);
    return (s.empty() || s.back() == '/') ? "must be a file name" : "";
  };
  Keys udp = nmea.sub("udp");
  udp.boolean("enabled", false, "send the output sentences over UDP", SHIPNAV_CFG(output.nmea.udp_enabled));
  KeyInfo& host = udp.text("host", "127.0.0.1", "IPv4 destination address (unicast, multicast or broadcast)",
                           SHIPNAV_CFG(output.nmea.udp_host));
  host.check = [](const Value& v) -> std::string {
    // Dotted quad a.b.c.d with each part 0..255 (UdpSender takes IPv4 addresses, not host names).
    const auto& s = std::get<std::string>(v);
    int parts = 0;
    std::size_t i = 0;
    while (i <= s.size()) {
      std::size_t j = i;
      int value = 0;
      while (j < s.size() && s[j] >= '0' && s[j] <= '9' && j - i < 3) value = value * 10 + (s[j++] - '0');
      if (j == i || value > 255 || (j < s.size() && s[j] != '.')) return "'" + s + "' is not an IPv4 address";
      ++parts;
      i = j + 1;
    }
    return parts == 4 ? "" : "'" + s + "' is not an IPv4 address";
  };
  udp.integer("port", closed(1.0, 65535.0), kNmeaOutputDefaultPort, "UDP destination port",
              SHIPNAV_CFG(output.nmea.udp_port));
  udp.enumeration<NmeaUdpFormat>("format", {{"plain", NmeaUdpFormat::kPlain}, {"61162-450", NmeaUdpFormat::kIec61162_450}},
                                 NmeaUdpFormat::kPlain,
                                 "plain NMEA text, or IEC 61162-450 datagrams (UdPbC header + TAG blocks)",
                                 SHIPNAV_CFG(output.nmea.udp_format));
  KeyInfo& src = udp.text("source_id", "IN0001", "IEC 61162-450 source id: 2 letters/digits + 4 digits",
                          SHIPNAV_CFG(output.nmea.udp_source_id));
  src.check = [](const Value& v) -> std::string {
    const auto& s = std::get<std::string>(v);
    bool ok = s.size() == 6;
    for (std::size_t i = 0; ok && i < s.size(); ++i) {
      const bool digit = s[i] >= '0' && s[i] <= '9';
      ok = i < 2 ? (digit || (s[i] >= 'A' && s[i] <= 'Z')) : digit;
    }
    return ok ? "" : "'" + s + "' is not a source id like IN0001";
  };
  Keys rates = nmea.sub("rates");
  const Range r = closed(0.0, 100.0);
  rates.number("gga_hz", kHz, r, 1.0, "INGGA rate (quality 6 while not GNSS-aided); 0 = off",
               SHIPNAV_CFG(output.nmea.rates.gga_hz));
  rates.number("rmc_hz", kHz, r, 1.0, "INRMC rate (mode E while coasting); 0 = off",
               SHIPNAV_CFG(output.nmea.rates.rmc_hz));
  rates.number("vtg_hz", kHz, r, 1.0, "INVTG rate; 0 = off", SHIPNAV_CFG(output.nmea.rates.vtg_hz));
  rates.number("zda_hz", kHz, r, 1.0, "INZDA rate; 0 = off", SHIPNAV_CFG(output.nmea.rates.zda_hz));
  rates.number("hdt_hz", kHz, r, 10.0, "INHDT rate; 0 = off", SHIPNAV_CFG(output.nmea.rates.hdt_hz));
  rates.number("ths_hz", kHz, r, 10.0, "INTHS rate (mode E while coasting); 0 = off",
               SHIPNAV_CFG(output.nmea.rates.ths_hz));
  rates.number("rot_hz", kHz, r, 10.0, "INROT rate (deg/min, + = bow to starboard); 0 = off",
               SHIPNAV_CFG(output.nmea.rates.rot_hz));
  rates.number("pashr_hz", kHz, r, 10.0, "PASHR attitude rate (heading, roll, pitch, sigmas); 0 = off",
               SHIPNAV_CFG(output.nmea.rates.pashr_hz));
}

}  // namespace shipnav::io::schema
