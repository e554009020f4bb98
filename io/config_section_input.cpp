// The YAML `input` section (io/input_config.hpp): what `shipnav run` reads.
#include <array>
#include <cmath>
#include <utility>
#include <vector>
#include <string>

#include "io/config_keys.hpp"
#include "io/input_config.hpp"

namespace shipnav::io::schema {

void input_keys(Keys& k) {
  k.text("voyage_dir", "",
         "directory written by `shipnav simulate` (imu.csv, gnss.nmea, heading.nmea, speedlog.nmea, truth.csv)",
         SHIPNAV_CFG(input.voyage_dir));
  k.text("imu_csv", "", "IMU CSV file (header row; see input.imu)", SHIPNAV_CFG(input.imu_csv));
  auto nmea = k.list<NmeaFileInput>("nmea_files", "recorded NMEA 0183 logs, any mix of sentences",
                                    SHIPNAV_CFG(input.nmea_files));
  nmea.text("path", std::nullopt, "path of the log", SHIPNAV_ELEM(NmeaFileInput, path));
  k.enumeration<ChecksumPolicy>("nmea_checksum",
                                {{"required", ChecksumPolicy::kRequired},
                                 {"optional", ChecksumPolicy::kOptional},
                                 {"ignore_mismatch", ChecksumPolicy::kIgnoreMismatch}},
                                ChecksumPolicy::kRequired,
                                "required (IEC 61162-1); optional: a missing checksum is accepted; ignore_mismatch: "
                                "debugging only",
                                SHIPNAV_CFG(input.nmea_checksum));
  k.text("truth_csv", "", "truth trajectory (the simulator's truth.csv): adds error columns and a summary",
         SHIPNAV_CFG(input.truth_csv));

  Keys m = k.sub("imu");
  m.enumeration<bool>("layout", {{"simulator", true}, {"columns", false}}, true,
                      "simulator: the columns `shipnav simulate` writes (detected); columns: the names below",
                      SHIPNAV_CFG(input.imu_csv_options.simulator_layout));
  m.enumeration<ImuKind>("kind", {{"rate", ImuKind::kRate}, {"increment", ImuKind::kIncrement}}, ImuKind::kRate,
                         "columns layout: rates or increments", SHIPNAV_CFG(input.imu_csv_options.kind));
  m.text("time_column", "t_ns", "columns layout: time column", SHIPNAV_CFG(input.imu_csv_options.time_column));
  m.enumeration<ImuTimeUnit>("time_unit",
                             {{"ns", ImuTimeUnit::kNanoseconds}, {"us", ImuTimeUnit::kMicroseconds},
                              {"ms", ImuTimeUnit::kMilliseconds}, {"s", ImuTimeUnit::kSeconds}},
                             ImuTimeUnit::kNanoseconds, "columns layout: unit of the time column",
                             SHIPNAV_CFG(input.imu_csv_options.time_unit));
  m.text("dt_column", "dt_ns", "increments: interval column (empty: from consecutive times)",
         SHIPNAV_CFG(input.imu_csv_options.dt_column));
  static const char* const kAxes[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    const std::string a = kAxes[i];
    const std::size_t idx = static_cast<std::size_t>(i);
    m.text("gyro_" + a + "_column", "gyro_" + a + "_radps", "columns layout: gyro " + a + " column",
                        [idx](Config& c) -> std::string& { return c.input.imu_csv_options.gyro_columns[idx]; });
    m.text("accel_" + a + "_column", "accel_" + a + "_mps2", "columns layout: accelerometer " + a + " column",
           [idx](Config& c) -> std::string& { return c.input.imu_csv_options.accel_columns[idx]; });
  }
  m.enumeration<ImuGyroUnit>("gyro_unit",
                             {{"rad/s", ImuGyroUnit::kRadPerSecond}, {"deg/s", ImuGyroUnit::kDegPerSecond},
                              {"rad", ImuGyroUnit::kRadian}, {"deg", ImuGyroUnit::kDegree}},
                             ImuGyroUnit::kRadPerSecond, "columns layout: gyro unit (rates or increments)",
                             SHIPNAV_CFG(input.imu_csv_options.gyro_unit));
  m.enumeration<ImuAccelUnit>("accel_unit",
                              {{"m/s^2", ImuAccelUnit::kMetrePerSecond2}, {"g", ImuAccelUnit::kStandardGravity},
                               {"m/s", ImuAccelUnit::kMetrePerSecond}},
                              ImuAccelUnit::kMetrePerSecond2, "columns layout: accelerometer unit",
                              SHIPNAV_CFG(input.imu_csv_options.accel_unit));
  // Axis mapping as named permutations / sign patterns (each a complete, valid choice).
  std::vector<std::pair<std::string, std::array<int, 3>>> perms;
  for (const std::array<int, 3>& p : {std::array<int, 3>{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}) {
    static const char kXyz[] = "xyz";
    perms.push_back({std::string{kXyz[p[0]], kXyz[p[1]], kXyz[p[2]]}, p});
  }
  m.enumeration<std::array<int, 3>>("axis_map", perms, std::array<int, 3>{0, 1, 2},
                                    "case axes x, y, z taken from these columns (e.g. yxz swaps x and y)",
                                    SHIPNAV_CFG(input.imu_csv_options.axis_map));
  std::vector<std::pair<std::string, std::array<int, 3>>> signs;
  for (int bits = 0; bits < 8; ++bits) {
    const std::array<int, 3> s3{(bits & 4) ? -1 : 1, (bits & 2) ? -1 : 1, (bits & 1) ? -1 : 1};
    signs.push_back({std::string{s3[0] > 0 ? '+' : '-', s3[1] > 0 ? '+' : '-', s3[2] > 0 ? '+' : '-'}, s3});
  }
  m.enumeration<std::array<int, 3>>("axis_sign", signs, std::array<int, 3>{1, 1, 1},
                                    "sign of each mapped case axis, e.g. +-- for a case mounted upside down",
                                    SHIPNAV_CFG(input.imu_csv_options.axis_sign));
  m.number("mounting_roll_deg", kDeg, closed(-180.0, 180.0), 0.0, "IMU case roll relative to the body frame FRD",
           SHIPNAV_CFG(input.imu_csv_options.mounting.roll_rad));
  m.number("mounting_pitch_deg", kDeg, closed(-90.0, 90.0), 0.0, "IMU case pitch relative to FRD",
           SHIPNAV_CFG(input.imu_csv_options.mounting.pitch_rad));
  m.number("mounting_yaw_deg", kDeg, closed(-180.0, 180.0), 0.0, "IMU case yaw relative to FRD",
           SHIPNAV_CFG(input.imu_csv_options.mounting.yaw_rad));
  KeyInfo& off = m.add("clock_offset_ms", KeyType::kNumber, "UTC = IMU clock + this offset");
  off.unit = kMilliSec;
  off.range = closed(-1e9, 1e9);  // +-11.6 days: the ms <-> ns conversion stays exact
  off.default_value = Value{0.0};
  off.set = [](Config& c, std::size_t, const Value& v) {
    c.input.imu_clock_offset_ns = static_cast<TimeNs>(std::llround(std::get<double>(v) * 1e6));
  };
  off.get = [](const Config& c, std::size_t) -> Value { return static_cast<double>(c.input.imu_clock_offset_ns) / 1e6; };

  Keys u = k.sub("udp");
  u.boolean("enabled", false, "also listen for NMEA datagrams (plain or IEC 61162-450); needs `run --realtime`",
            SHIPNAV_CFG(input.udp.enabled));
  u.text("bind_address", "127.0.0.1", "local IPv4 address (0.0.0.0: every interface)",
         SHIPNAV_CFG(input.udp.bind_address));
  u.integer("port", closed(1, 65535), 10110, "UDP port (10110: the common NMEA-over-UDP port)",
            SHIPNAV_CFG(input.udp.port));
  u.text("multicast_group", "", "IPv4 multicast group to join (e.g. 239.192.0.1 for IEC 61162-450); empty: none",
         SHIPNAV_CFG(input.udp.multicast_group));
  u.number("idle_timeout_s", kSec, open_closed(0.0, 86400.0), 5.0,
           "the run ends when the files are done and no datagram arrived for this long",
           SHIPNAV_CFG(input.udp.idle_timeout_s));
  u.number("hold_s", kSec, closed(0.0, 60.0), 0.2,
           "deliver each sample this long after it is due, so that datagrams of the same instant arrive first",
           SHIPNAV_CFG(input.udp.hold_s));
}

}  // namespace shipnav::io::schema
