// Publish-to-receive latency of NavState through DdsSink -> DdsSubscriber at 200 Hz, over shared memory and
// over UDP on 127.0.0.1, with DDS Security off and on. Publisher and subscriber are two participants of this
// process with Fast DDS intraprocess delivery OFF, so every sample crosses the transport. Latency = reception
// (subscriber callback, steady clock) minus the call to DdsSink::publish(), so it includes the sink's queue
// hop and the publisher thread. Each benchmark sends kSamples samples at 200 Hz (50 s for 10,000).
// Counters: p50_us, p99_us, max_us, received, lost. Domains 140-143. Security uses a CA generated with
// scripts/dds_certs.sh into a temporary directory.
//   SHIPNAV_DDS_BENCH_SAMPLES=N overrides the sample count (>= 10,000 for the reported numbers).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "filters/nav_solution.hpp"
#include "io/dds/dds_sink.hpp"
#include "io/dds/dds_subscriber.hpp"

namespace {

using namespace shipnav;
using Clock = std::chrono::steady_clock;

std::size_t sample_count() {
  const char* env = std::getenv("SHIPNAV_DDS_BENCH_SAMPLES");
  const long n = env ? std::atol(env) : 0;
  return n > 0 ? static_cast<std::size_t>(n) : 10000;
}

/// The certificates, made once per process next to this source's scripts/ (found through __FILE__).
const std::string& cert_dir() {
  static const std::string dir = [] {
    const std::filesystem::path src(__FILE__);
    const std::string script = (src.parent_path().parent_path() / "scripts" / "dds_certs.sh").string();
    const std::string d = (std::filesystem::temp_directory_path() / ("shipnav_dds_bench_" + std::to_string(::getpid()))).string();
    if (std::system(("bash " + script + " " + d + " >/dev/null 2>&1").c_str()) != 0) return std::string();
    return d;
  }();
  return dir;
}

void dds_latency(benchmark::State& state, io::DdsTransport transport, bool secure, int domain) {
  io::dds::set_intraprocess_delivery(false);
  io::DdsConfig pub_cfg;
  pub_cfg.enabled = true;
  pub_cfg.domain_id = domain;
  pub_cfg.transport = transport;
  pub_cfg.ros2_topics = false;
  pub_cfg.nav_state.history_depth = 100;
  io::DdsConfig sub_cfg = pub_cfg;
  if (secure) {
    if (cert_dir().empty()) {
      state.SkipWithError("scripts/dds_certs.sh failed");
      return;
    }
    pub_cfg.security = io::security_from_directory(cert_dir(), "engine");
    sub_cfg.security = io::security_from_directory(cert_dir(), "display");
  }
  const std::size_t n = sample_count();
  std::vector<Clock::time_point> sent(n), got(n);
  std::vector<std::atomic<bool>> arrived(n);
  for (auto& a : arrived) a = false;
  std::atomic<std::size_t> received{0};

  io::dds::DdsSink sink(pub_cfg);
  io::dds::DdsReaderOptions o;
  o.topics = {io::dds::DdsTopic::kNavState};
  o.decode_json = false;
  o.history_depth = 100;
  io::dds::DdsSubscriber sub(sub_cfg, o, [&](const io::dds::DdsSample& s) {
    const auto now = Clock::now();
    if (s.seq < n && !arrived[s.seq]) {
      got[s.seq] = now;
      arrived[s.seq] = true;
      ++received;
    }
  });
  if (!sink.wait_for_readers(io::dds::DdsTopic::kNavState, 1, 30.0)) {
    state.SkipWithError("reader did not match");
    return;
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  filters::NavSolution sol;
  sol.valid = true;
  for (auto _ : state) {
    auto next = Clock::now();
    for (std::size_t i = 0; i < n; ++i) {
      std::this_thread::sleep_until(next);
      sol.t_ns = static_cast<TimeNs>(i) * 5'000'000;
      sent[i] = Clock::now();
      sink.publish(sol);
      next += std::chrono::microseconds(5000);  // 200 Hz
    }
    sink.flush(5.0);
    const auto end = Clock::now() + std::chrono::seconds(2);
    while (received < n && Clock::now() < end) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::vector<double> lat_us;
  lat_us.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (arrived[i]) lat_us.push_back(std::chrono::duration<double, std::micro>(got[i] - sent[i]).count());
  }
  if (lat_us.empty()) {
    state.SkipWithError("nothing received");
    return;
  }
  std::sort(lat_us.begin(), lat_us.end());
  auto pct = [&](double p) { return lat_us[std::min(lat_us.size() - 1, static_cast<std::size_t>(p * static_cast<double>(lat_us.size())))]; };
  state.counters["p50_us"] = pct(0.50);
  state.counters["p99_us"] = pct(0.99);
  state.counters["max_us"] = lat_us.back();
  state.counters["received"] = static_cast<double>(lat_us.size());
  state.counters["lost"] = static_cast<double>(n - lat_us.size());
}

void BM_DdsLatencyShm(benchmark::State& s) { dds_latency(s, io::DdsTransport::kShm, false, 140); }
void BM_DdsLatencyUdp(benchmark::State& s) { dds_latency(s, io::DdsTransport::kUdp, false, 141); }
void BM_DdsLatencyShmSecure(benchmark::State& s) { dds_latency(s, io::DdsTransport::kShm, true, 142); }
void BM_DdsLatencyUdpSecure(benchmark::State& s) { dds_latency(s, io::DdsTransport::kUdp, true, 143); }

BENCHMARK(BM_DdsLatencyShm)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);
BENCHMARK(BM_DdsLatencyUdp)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);
BENCHMARK(BM_DdsLatencyShmSecure)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);
BENCHMARK(BM_DdsLatencyUdpSecure)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);

}  // namespace
