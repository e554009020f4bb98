#pragma once
/// @file
/// @brief The YAML `input` section: the recorded files (and the live UDP port) `shipnav run` reads. Paths are
/// relative to the current directory.
#include <string>
#include <vector>

#include "io/imu_csv_reader.hpp"
#include "io/nmea_parse.hpp"

namespace shipnav::io {

struct NmeaFileInput {
  std::string path;
};

struct UdpInputConfig {
  bool enabled = false;
  std::string bind_address = "127.0.0.1";  ///< "0.0.0.0" to listen on every interface
  int port = 10110;                        ///< plain NMEA (OpenCPN) default; IEC 61162-450 datagrams also accepted
  std::string multicast_group;             ///< empty: unicast / broadcast
  double idle_timeout_s = 5.0;             ///< the run ends when every file is done and UDP was silent this long
  /// A sample is delivered this long (wall time) after its due time, so that datagrams stamped at the same
  /// instant, which travel through the network, are merged before it [s].
  double hold_s = 0.2;
};

struct InputConfig {
  /// A directory written by `shipnav simulate` (imu.csv, gnss.nmea, heading.nmea, speedlog.nmea and
  /// truth.csv when present); the explicit paths below are added to what it provides.
  std::string voyage_dir;
  std::string imu_csv;                    ///< IMU CSV file ("" none)
  ImuCsvOptions imu_csv_options;          ///< layout, units, axis mapping, mounting
  TimeNs imu_clock_offset_ns = 0;         ///< utc = imu clock + offset
  std::vector<NmeaFileInput> nmea_files;  ///< recorded NMEA logs (any mix of sentences)
  ChecksumPolicy nmea_checksum = ChecksumPolicy::kRequired;
  std::string truth_csv;                  ///< truth trajectory (the simulator's truth.csv) for error columns
  UdpInputConfig udp;
};

}  // namespace shipnav::io
