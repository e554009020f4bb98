// End to end over UDP on 127.0.0.1: a sender plays a simulated voyage's GNSS and gyrocompass sentences as
// datagrams (paced at 10x real time) to `shipnav run --realtime` (IMU from the CSV file), which emits its own
// IN sentences to a second local port; the receiver here decodes them and compares with the truth.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "filters/error_state.hpp"
#include "filters/truth_compare.hpp"
#include "io/config.hpp"
#include "io/nmea_emit.hpp"
#include "io/nmea_stream.hpp"
#include "io/udp_source.hpp"
#include "io/voyage_writer.hpp"
#include "nav/simulator.hpp"

extern char** environ;

namespace shipnav {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

TEST(UdpRun, VoyageOverUdpInAndNmeaOverUdpOut) {
  const fs::path dir = fs::temp_directory_path() / ("shipnav_udp_run_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const io::Config cfg = io::load_config_string(
      "", "test", {"simulation.duration_s=90", "simulation.seed=5", "imu.rate_hz=50", "gnss.rate_hz=2"});
  const SimulatedVoyage v = simulate_voyage(cfg.simulation);
  io::write_voyage(v, (dir / "voyage").string());

  // Our receiver first (ephemeral port), then the run, which listens on a port we pick the same way.
  io::UdpSourceOptions rx_opt;
  rx_opt.bind_address = "127.0.0.1";
  rx_opt.port = 0;
  io::UdpSource rx(rx_opt);
  std::uint16_t in_port = 0;
  {
    io::UdpSource probe(rx_opt);  // a free port for the run's input, released right away
    in_port = probe.local_port();
  }
  const double speed = 10.0;
  const std::string bin = std::string(SHIPNAV_BINARY_DIR) + "/app/shipnav";
  std::vector<std::string> args = {bin,
                                   "run",
                                   "--realtime",
                                   "--speed",
                                   "10",
                                   "--out",
                                   (dir / "out").string(),
                                   "--set",
                                   "input.imu_csv=" + (dir / "voyage/imu.csv").string(),
                                   "--set",
                                   "input.udp.enabled=true",
                                   "--set",
                                   "input.udp.port=" + std::to_string(in_port),
                                   "--set",
                                   "input.udp.hold_s=1.5",
                                   "--set",
                                   "input.udp.idle_timeout_s=2",
                                   "--set",
                                   "output.nmea.udp.enabled=true",
                                   "--set",
                                   "output.nmea.udp.port=" + std::to_string(rx.local_port())};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, (dir / "run.out").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, bin.c_str(), &fa, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&fa);
  const auto wall0 = Clock::now();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // let it bind; the 1.5 s hold covers this

  // The sender: every fix as GGA + RMC + ZDA, every heading as a TAG-stamped HDT, paced by sample time.
  struct Item {
    TimeNs t;
    std::vector<std::string> lines;
  };
  std::vector<Item> items;
  for (const GnssFix& f : v.gnss) {
    items.push_back({f.t_ns,
                     {io::emit_gga("GN", io::gga_from_fix(f, cfg.gnss.geoid_separation_m)),
                      io::emit_rmc("GN", io::rmc_from_fix(f)), io::emit_zda("GN", f.t_ns)}});
  }
  for (const HeadingSample& h : v.heading) {
    items.push_back({h.t_ns, {io::nmea_tag_block_unix_ms(h.t_ns) + io::emit_hdt("HE", h.heading_rad)}});
  }
  std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.t < b.t; });
  io::UdpSenderOptions tx_opt;
  tx_opt.destination_address = "127.0.0.1";
  tx_opt.destination_port = in_port;
  io::UdpSender tx(tx_opt);
  io::NmeaStreamDecoder decoder("udp-out");
  const TimeNs t0 = v.imu.front().t_ns;
  std::uint64_t received = 0;
  const auto drain = [&](int timeout_ms) {
    while (auto d = rx.receive(timeout_ms)) {
      decoder.feed_datagram(d->data, d->number, d->receive_time_ns, d->truncated);
      ++received;
      timeout_ms = 0;
    }
  };
  for (const Item& it : items) {
    const auto due = wall0 + std::chrono::duration_cast<Clock::duration>(
                                 std::chrono::duration<double>(1e-9 * static_cast<double>(it.t - t0) / speed));
    while (Clock::now() < due) drain(1);
    std::string datagram;
    for (const auto& l : it.lines) datagram += l;
    tx.send(datagram);
  }
  // The run ends by itself: files done and UDP silent for idle_timeout_s.
  int status = 0;
  for (int i = 0; i < 200; ++i) {
    drain(50);
    if (::waitpid(pid, &status, WNOHANG) == pid) break;
  }
  if (!WIFEXITED(status)) ::kill(pid, SIGKILL);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  drain(100);
  decoder.finish();

  const io::NmeaSamples got = decoder.take_samples();
  EXPECT_GT(received, 100u);
  EXPECT_EQ(decoder.report().rejected, 0u) << decoder.report().summary();
  // INGGA at 1 Hz from alignment (~10 s) to the end (90 s), 10x real time: ~80 fixes.
  ASSERT_GT(got.gnss.size(), 50u);
  EXPECT_GT(got.heading.size(), 500u);  // INHDT at 10 Hz
  // Position at the IMU against the truth after the first 20 s of convergence; RTK-aided, so well under 1 m
  // (GGA itself resolves 2 mm).
  int compared = 0;
  for (const GnssFix& f : got.gnss) {
    if (f.t_ns < t0 + 30 * kNsPerSecond) continue;
    const auto truth = filters::truth_at(v.truth, f.t_ns);
    ASSERT_TRUE(truth.has_value());
    const Eigen::Vector3d d = filters::position_difference_ned(Geodetic{f.lat_rad, f.lon_rad, f.h_m}, truth->pos);
    EXPECT_LT(d.head<2>().norm(), 1.0) << "at +" << 1e-9 * static_cast<double>(f.t_ns - t0) << " s";
    ++compared;
  }
  EXPECT_GT(compared, 40);
}

}  // namespace
}  // namespace shipnav
