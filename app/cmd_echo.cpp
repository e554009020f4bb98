// `shipnav echo`: subscribe to the DDS topics of a running engine and print them, as a live table or as JSON
// lines (one object per sample: {"topic", "type", "data"}). The reference for writing a display.
#ifdef SHIPNAV_HAVE_DDS

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/cli.hpp"
#include "app/command.hpp"
#include "io/dds/dds_subscriber.hpp"
#include "io/dds_config.hpp"

namespace shipnav::app {

namespace {

struct EchoArgs {
  int domain = -1;
  std::vector<std::string> topics;
  bool json = false;
  long long count = 0;
  double timeout_s = 0.0;
  std::string transport;
  bool best_effort = false;
  std::string security_dir;
  std::string identity = "display";
};

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

double num(const nlohmann::json& j) { return j.is_number() ? j.get<double>() : std::nan(""); }

/// One table row per sample; NavState in full, the others in brief.
std::string table_row(const io::dds::DdsSample& s) {
  const nlohmann::json& d = s.data;
  const double t_s = static_cast<double>(s.t_ns) * 1e-9;
  switch (s.topic) {
    case io::dds::DdsTopic::kNavState: {
      const double vn = num(d["v_ned_mps"][0]);
      const double ve = num(d["v_ned_mps"][1]);
      double cog = std::atan2(ve, vn) * kRadToDeg;
      if (cog < 0.0) cog += 360.0;
      double hdg = num(d["rpy_rad"][2]) * kRadToDeg;
      if (hdg < 0.0) hdg += 360.0;
      return fmt::format("{:<11} {:>14.3f} {:>12.7f} {:>12.7f} {:>8.2f} {:>6.2f} {:>6.1f} {:>6.1f} {:>6.2f} {:>6.2f} "
                         "{:>7.3f} {:<16} {}",
                         "nav_state", t_s, num(d["lat_rad"]) * kRadToDeg, num(d["lon_rad"]) * kRadToDeg,
                         num(d["h_m"]), std::hypot(vn, ve) / 0.514444, cog, hdg, num(d["rpy_rad"][0]) * kRadToDeg,
                         num(d["rpy_rad"][1]) * kRadToDeg, std::hypot(num(d["sigma_pos_ned_m"][0]),
                                                                      num(d["sigma_pos_ned_m"][1])),
                         d["mode_name"].get<std::string>(), d["valid"].get<bool>() ? "" : "INVALID");
    }
    case io::dds::DdsTopic::kInitReport: {
      std::string b;
      for (const auto& v : d["bias"]) b += fmt::format(" {:.4g}", num(v));
      return fmt::format("{:<11} {:>14.3f} strategy={} bias[SI]:{} flags=0x{:x}", "init_report", t_s,
                         d["strategy"].get<std::string>(), b, d["quality_flags"].get<std::uint32_t>());
    }
    case io::dds::DdsTopic::kHealth:
      return fmt::format("{:<11} {:>14.3f} mode={} alerts={} gnss fused/rejected={}/{} heading={}/{} dropped={}",
                         "health", t_s, d["mode_name"].get<std::string>(), d["alert_names"].get<std::string>(),
                         d["gnss_position"]["fused"].get<std::uint64_t>(),
                         d["gnss_position"]["rejected_gate"].get<std::uint64_t>(),
                         d["heading"]["fused"].get<std::uint64_t>(),
                         d["heading"]["rejected_gate"].get<std::uint64_t>(),
                         d["dropped_samples"].get<std::uint64_t>());
    case io::dds::DdsTopic::kNavSatFix:
      return fmt::format("{:<11} {:>14.3f} {:>12.7f} {:>12.7f} {:>8.2f} status={}", "navsatfix", t_s,
                         num(d["latitude"]), num(d["longitude"]), num(d["altitude"]),
                         d["status"]["status"].get<int>());
    case io::dds::DdsTopic::kImu:
      return fmt::format("{:<11} {:>14.3f} q_enu_flu=({:.4f} {:.4f} {:.4f} {:.4f}) w_flu=({:.4f} {:.4f} {:.4f})",
                         "imu", t_s, num(d["orientation"]["w"]), num(d["orientation"]["x"]),
                         num(d["orientation"]["y"]), num(d["orientation"]["z"]), num(d["angular_velocity"]["x"]),
                         num(d["angular_velocity"]["y"]), num(d["angular_velocity"]["z"]));
    case io::dds::DdsTopic::kOdometry: {
      const auto& p = d["pose"]["pose"]["position"];
      return fmt::format("{:<11} {:>14.3f} enu=({:.2f} {:.2f} {:.2f}) v_flu=({:.2f} {:.2f} {:.2f})", "odometry", t_s,
                         num(p["x"]), num(p["y"]), num(p["z"]), num(d["twist"]["twist"]["linear"]["x"]),
                         num(d["twist"]["twist"]["linear"]["y"]), num(d["twist"]["twist"]["linear"]["z"]));
    }
  }
  return {};
}

int run_echo(const ConfigArgs& cfg_args, const EchoArgs& a, std::ostream& out, std::ostream& err) {
  io::Config cfg = cfg_args.resolve();
  io::DdsConfig dds = cfg.dds;
  if (a.domain >= 0) dds.domain_id = a.domain;
  if (!a.transport.empty()) {
    if (a.transport == "shm") dds.transport = io::DdsTransport::kShm;
    else if (a.transport == "udp") dds.transport = io::DdsTransport::kUdp;
    else if (a.transport == "shm_udp") dds.transport = io::DdsTransport::kShmUdp;
    else throw std::invalid_argument("--transport: expected shm, udp or shm_udp, got '" + a.transport + "'");
  }
  if (!a.security_dir.empty()) dds.security = io::security_from_directory(a.security_dir, a.identity);
  // The subscriber subscribes to what the command line asks, whatever the sink-side switches say.
  io::dds::DdsReaderOptions opts;
  for (const std::string& t : a.topics) {
    std::optional<io::dds::DdsTopic> topic = io::dds::topic_from_key(t);
    for (io::dds::DdsTopic c : io::dds::kAllDdsTopics) {
      if (!topic && io::dds::topic_config(dds, c).name == t) topic = c;
    }
    if (!topic) {
      throw std::invalid_argument("--topic: unknown topic '" + t +
                                  "' (nav_state, init_report, health, navsatfix, imu, odometry or a DDS name)");
    }
    opts.topics.push_back(*topic);
  }
  if (opts.topics.empty()) {
    dds.shipnav_topics = true;
    dds.ros2_topics = true;
  }
  if (a.best_effort) opts.reliability = io::DdsReliability::kBestEffort;

  std::mutex m;
  std::condition_variable done;
  long long n = 0;
  bool header_printed = false;
  io::dds::DdsSubscriber sub(dds, opts, [&](const io::dds::DdsSample& s) {
    std::lock_guard<std::mutex> lock(m);
    if (a.count > 0 && n >= a.count) return;
    if (a.json) {
      const nlohmann::json line = {{"topic", s.topic_name}, {"type", s.type_name}, {"data", s.data}};
      out << line.dump() << '\n';
    } else {
      if (!header_printed) {
        out << fmt::format("{:<11} {:>14} {:>12} {:>12} {:>8} {:>6} {:>6} {:>6} {:>6} {:>6} {:>7} {}\n", "topic",
                           "t [s]", "lat [deg]", "lon [deg]", "h [m]", "SOG kn", "COG", "HDG", "roll", "pitch",
                           "sig_h m", "mode");
        header_printed = true;
      }
      out << table_row(s) << '\n';
    }
    out.flush();
    ++n;
    if (a.count > 0 && n >= a.count) done.notify_all();
  });
  std::unique_lock<std::mutex> lock(m);
  const auto pred = [&] { return a.count > 0 && n >= a.count; };
  if (a.timeout_s > 0.0) {
    done.wait_for(lock, std::chrono::duration<double>(a.timeout_s), pred);
  } else {
    done.wait(lock, pred);
  }
  if (a.count > 0 && n < a.count) {
    fmt::print(err, "shipnav echo: received {} of {} samples before the {} s timeout\n", n, a.count, a.timeout_s);
    return kExitRuntime;
  }
  return kExitOk;
}

}  // namespace

void register_echo_command(CLI::App& app, CommandTable& table) {
  CLI::App* sub = app.add_subcommand("echo", "subscribe to the DDS topics and print them (live table or JSON lines)");
  auto cfg_args = add_config_options(sub);
  auto a = std::make_shared<EchoArgs>();
  sub->add_option("--domain", a->domain, "DDS domain id (default: dds.domain_id of the config)")
      ->check(CLI::Range(0, 232));
  sub->add_option("--topic", a->topics,
                  "topic(s): nav_state, init_report, health, navsatfix, imu, odometry or a DDS topic name "
                  "(default: all)");
  sub->add_flag("--json", a->json, "print one JSON object per sample: {\"topic\", \"type\", \"data\"}");
  sub->add_option("--count", a->count, "exit after this many samples (exit 1 if the timeout comes first)")
      ->check(CLI::Range(0LL, 1000000000LL));
  sub->add_option("--timeout-s", a->timeout_s, "stop after this many seconds (default: no limit)")
      ->check(CLI::Range(0.0, 1e9));
  sub->add_option("--transport", a->transport, "shm, udp or shm_udp (default: dds.transport of the config)");
  sub->add_flag("--best-effort", a->best_effort, "best-effort readers (default: the writer's reliability)");
  sub->add_option("--security-dir", a->security_dir,
                  "DDS Security on, with the files of scripts/dds_certs.sh in this directory");
  sub->add_option("--identity", a->identity, "identity (sub-directory of --security-dir), default 'display'");
  table.add(sub, [cfg_args, a](std::ostream& out, std::ostream& err) { return run_echo(*cfg_args, *a, out, err); });
}

}  // namespace shipnav::app

#endif  // SHIPNAV_HAVE_DDS
