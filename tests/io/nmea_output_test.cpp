// io/nmea_output: rates on the solution time axis, the log file (append, flush within the interval of a fake
// wall clock, write errors on /dev/full counted without stopping), UDP output received by an io::UdpSource on
// 127.0.0.1 (plain and IEC 61162-450), and the `output` config section.
#include "io/nmea_output.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <csignal>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/config.hpp"
#include "io/nmea_parse.hpp"
#include "io/nmea_stream.hpp"
#include "io/udp_source.hpp"
#include "nav/rotation.hpp"

namespace shipnav::io {
namespace {

using filters::FilterMode;
using filters::NavSolution;
namespace fs = std::filesystem;
const TimeNs kT0 = 1767225600LL * kNsPerSecond;  // 2026-01-01T00:00:00Z

NavSolution solution(TimeNs t, FilterMode mode = FilterMode::kGnssAided) {
  NavSolution s;
  s.t_ns = t;
  s.valid = true;
  s.mode = mode;
  s.state.kin.t_ns = t;
  s.state.kin.pos = {35.0 * rot::kDegToRad, 139.8 * rot::kDegToRad, 30.0};
  s.state.kin.v_n = Eigen::Vector3d(4.0, 2.0, 0.0);
  s.rpy = {0.02, -0.01, 0.5};
  s.state.kin.q_nb = rot::euler_to_quat(s.rpy);
  s.sigma_rpy_rad = Eigen::Vector3d(1e-4, 1e-4, 1e-3);
  return s;
}

/// A unique scratch directory per test (removed at the end).
struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name) {
    path = fs::temp_directory_path() / ("shipnav_nmea_output_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    out.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end + 1 - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

/// Address of a sentence ("INGGA", "PASHR"), skipping a TAG block.
std::string address_of(const std::string& sentence) {
  const std::size_t d = sentence.find('$');
  return sentence.substr(d + 1, sentence.find(',', d) - d - 1);
}

/// A fake steady clock the test advances by hand.
struct FakeClock {
  std::chrono::steady_clock::time_point t{};
  std::function<std::chrono::steady_clock::time_point()> fn() {
    return [this] { return t; };
  }
};

TEST(NmeaOutput, RatesFollowTheSolutionTimestamps) {
  NmeaOutputOptions o;
  o.rate_hz = {1.0, 2.0, 0.0, 0.5, 10.0, 5.0, 0.0, 20.0};  // GGA RMC VTG ZDA HDT THS ROT PASHR
  NmeaOutput out(o);
  std::map<std::string, int> count;
  // 10 s of solutions at 50 Hz, starting off the second grid (t0 + 0.013 s).
  const TimeNs start = kT0 + 13'000'000;
  for (int i = 0; i < 500; ++i) {
    for (const auto& s : out.push(solution(start + i * 20'000'000LL))) ++count[address_of(s)];
  }
  // Slots floor(t / P) touched by [start, start + 9.98 s]: 1 Hz -> seconds 0..9 = 10; 2 Hz -> 20; 0.5 Hz -> 5;
  // 10 Hz -> 100; 5 Hz -> 50; 20 Hz -> 200 (the 50 Hz solutions visit every slot).
  EXPECT_EQ(count["INGGA"], 10);
  EXPECT_EQ(count["INRMC"], 20);
  EXPECT_EQ(count["INVTG"], 0);
  EXPECT_EQ(count["INZDA"], 5);
  EXPECT_EQ(count["INHDT"], 100);
  EXPECT_EQ(count["INTHS"], 50);
  EXPECT_EQ(count["INROT"], 0);
  EXPECT_EQ(count["PASHR"], 200);
  const auto& st = out.status();
  EXPECT_EQ(st.solutions, 500u);
  EXPECT_EQ(st.sentences[static_cast<std::size_t>(NavSentence::kGga)], 10u);
  EXPECT_EQ(st.sentences[static_cast<std::size_t>(NavSentence::kPashr)], 200u);
  EXPECT_EQ(st.total_sentences(), 385u);
  EXPECT_TRUE(st.healthy());
}

TEST(NmeaOutput, SlowerSolutionsEmitOncePerSolutionAndTimeGoingBackRestarts) {
  NmeaOutputOptions o;
  o.rate_hz = {1.0, 0, 0, 0, 10.0, 0, 0, 0};
  NmeaOutput out(o);
  // Solutions at 2 Hz: HDT (10 Hz) can only come with each solution; GGA once per second.
  int hdt = 0;
  int gga = 0;
  for (int i = 0; i < 20; ++i) {
    for (const auto& s : out.push(solution(kT0 + i * 500'000'000LL))) {
      hdt += address_of(s) == "INHDT";
      gga += address_of(s) == "INGGA";
    }
  }
  EXPECT_EQ(hdt, 20);
  EXPECT_EQ(gga, 10);
  // The same timestamp again emits nothing; a time going back restarts the schedule.
  EXPECT_TRUE(out.push(solution(kT0 + 19 * 500'000'000LL)).empty());
  EXPECT_EQ(out.push(solution(kT0)).size(), 2u);
}

TEST(NmeaOutput, CoastingSolutionsGoOutAsEstimated) {
  NmeaOutputOptions o;
  o.rate_hz = {1.0, 1.0, 0, 0, 0, 1.0, 0, 0};
  NmeaOutput out(o);
  const auto& a = out.push(solution(kT0, FilterMode::kHeadingCoasting));
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(std::get<ParsedGga>(parse_nmea(a[0])->data).quality, 6) << a[0];
  EXPECT_EQ(*std::get<ParsedRmc>(parse_nmea(a[1])->data).mode, 'E') << a[1];
  EXPECT_EQ(std::get<ParsedThs>(parse_nmea(a[2])->data).mode, 'E') << a[2];
}

TEST(NmeaOutput, LogAppendsOneSentencePerLineAndReplaysThroughTheStreamDecoder) {
  TempDir dir("log");
  const fs::path log = dir.path / "nav.nmea";
  {
    std::ofstream pre(log);
    pre << "# previous run\n";  // the log is appended to, never truncated
  }
  NmeaOutputOptions o;
  o.log_path = log.string();
  o.rate_hz = {1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0};
  std::size_t emitted = 0;
  {
    NmeaOutput out(o);
    for (int i = 0; i < 30; ++i) emitted += out.push(solution(kT0 + i * 100'000'000LL)).size();  // 3 s at 10 Hz
    EXPECT_EQ(out.status().log.sentences, emitted);
  }  // destructor flushes and closes
  const auto lines = lines_of(read_file(log));
  ASSERT_EQ(lines.size(), emitted + 1);
  EXPECT_EQ(lines[0], "# previous run\n");
  EXPECT_EQ(emitted, 3u * 8u);
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const auto& l = lines[i];
    ASSERT_GE(l.size(), 3u);
    EXPECT_EQ(l.substr(l.size() - 2), "\r\n") << l;
    const auto m = parse_nmea(l);
    EXPECT_TRUE(m.ok()) << l << ": " << to_string(m.reason());
    const std::string addr = address_of(l);
    const bool untimed = addr == "INHDT" || addr == "INTHS" || addr == "INROT";
    EXPECT_EQ(l[0] == '\\', untimed) << "TAG block expected exactly on the untimed sentences: " << l;
    if (untimed) {
      EXPECT_TRUE(m->tag_unix_time_ns.has_value());
    }
  }
}

TEST(NmeaOutput, LogIsFlushedWithinTheIntervalOfWallTimeWhileOpen) {
  TempDir dir("flush");
  const fs::path log = dir.path / "nav.nmea";
  FakeClock clock;
  NmeaOutputOptions o;
  o.log_path = log.string();
  o.rate_hz = {1.0, 0, 0, 0, 0, 0, 0, 0};
  o.flush_interval_s = 1.0;
  o.clock = clock.fn();
  NmeaOutput out(o);
  out.push(solution(kT0));
  // Nothing on disk yet: buffered, the interval has not passed.
  EXPECT_EQ(read_file(log).size(), 0u);
  EXPECT_GT(out.pending_log_bytes(), 0u);
  clock.t += std::chrono::milliseconds(999);
  out.push(solution(kT0 + kNsPerSecond));
  EXPECT_EQ(read_file(log).size(), 0u);
  clock.t += std::chrono::milliseconds(1);  // 1.000 s since the last flush
  out.push(solution(kT0 + kNsPerSecond + 1));  // same slot: no new sentence, but the flush is due
  EXPECT_EQ(lines_of(read_file(log)).size(), 2u);
  EXPECT_EQ(out.pending_log_bytes(), 0u);
  // Without any new solution, poll() flushes once the interval has passed (a stalled live stream).
  out.push(solution(kT0 + 2 * kNsPerSecond));
  clock.t += std::chrono::milliseconds(500);
  out.poll();
  EXPECT_EQ(lines_of(read_file(log)).size(), 2u);
  clock.t += std::chrono::milliseconds(500);
  out.poll();
  EXPECT_EQ(lines_of(read_file(log)).size(), 3u);
  EXPECT_EQ(out.status().log.errors, 0u);
  EXPECT_TRUE(out.status().log.ok);
}

TEST(NmeaOutput, WriteErrorsAreCountedAndTheOutputKeepsRunning) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  FakeClock clock;
  NmeaOutputOptions o;
  o.log_path = "/dev/full";
  o.rate_hz = {1.0, 1.0, 0, 0, 10.0, 0, 0, 0};
  o.clock = clock.fn();
  o.log_buffer_bytes = 256;
  o.max_pending_log_bytes = 1024;
  NmeaOutput out(o);
  std::size_t emitted = 0;
  for (int i = 0; i < 50; ++i) {
    clock.t += std::chrono::milliseconds(100);
    emitted += out.push(solution(kT0 + i * 100'000'000LL)).size();  // never throws
  }
  const auto& st = out.status();
  EXPECT_EQ(emitted, 5u + 5u + 50u);
  EXPECT_GT(st.log.errors, 0u);
  EXPECT_FALSE(st.log.ok);
  EXPECT_FALSE(st.healthy());
  EXPECT_EQ(st.log.last_errno, ENOSPC);
  EXPECT_NE(st.log.last_error.find("/dev/full"), std::string::npos) << st.log.last_error;
  EXPECT_NE(st.log.last_error.find("No space"), std::string::npos) << st.log.last_error;
  // Retry buffer bounded; what did not fit is counted as dropped, the rest is still pending.
  EXPECT_LE(out.pending_log_bytes(), o.max_pending_log_bytes);
  EXPECT_GT(st.log.dropped_lines, 0u);
  EXPECT_EQ(st.log.sentences, emitted);
  EXPECT_EQ(st.sentences[static_cast<std::size_t>(NavSentence::kHdt)], 50u);
  EXPECT_FALSE(out.flush());
  out.close();
  EXPECT_EQ(out.pending_log_bytes(), 0u);
  EXPECT_EQ(out.status().log.dropped_lines, emitted);  // nothing reached the "disk"
  // After close, pushes still work (the log lines are counted as dropped).
  EXPECT_FALSE(out.push(solution(kT0 + 100 * kNsPerSecond)).empty());
}

TEST(NmeaOutput, WriteErrorKeepsWhatWasWrittenAndRetriesTheRest) {
  // RLIMIT_FSIZE makes write(2) fail with EFBIG beyond a file size (SIGXFSZ ignored): the file system "fills
  // up" after the first lines. The earlier content must stay, the failed data must stay pending, and once
  // writing works again everything arrives, complete and in order.
  TempDir dir("efbig");
  const fs::path log = dir.path / "nav.nmea";
  FakeClock clock;
  NmeaOutputOptions o;
  o.log_path = log.string();
  o.rate_hz = {1.0, 1.0, 0, 0, 0, 0, 0, 0};
  o.clock = clock.fn();
  std::vector<std::string> all;
  NmeaOutput out(o);
  for (const auto& s : out.push(solution(kT0))) all.push_back(s);
  ASSERT_TRUE(out.flush());
  const std::string before = read_file(log);
  ASSERT_EQ(lines_of(before).size(), 2u);

  rlimit old{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = before.size() + 100;  // room for about one more sentence
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  for (int i = 1; i <= 5; ++i) {
    for (const auto& s : out.push(solution(kT0 + i * kNsPerSecond))) all.push_back(s);
  }
  const bool flushed = out.flush();
  const NmeaSinkStatus st = out.status().log;
  const std::size_t pending = out.pending_log_bytes();
  const std::string during = read_file(log);
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &old), 0);
  std::signal(SIGXFSZ, old_handler);

  EXPECT_FALSE(flushed);
  EXPECT_GT(st.errors, 0u);
  EXPECT_EQ(st.last_errno, EFBIG);
  EXPECT_FALSE(st.ok);
  EXPECT_EQ(during.size(), before.size() + 100);        // written up to the limit ...
  EXPECT_EQ(during.substr(0, before.size()), before);   // ... after the untouched earlier content
  EXPECT_GT(pending, 0u);
  EXPECT_EQ(st.dropped_lines, 0u);

  ASSERT_TRUE(out.flush());  // the disk has room again
  EXPECT_TRUE(out.status().log.ok);
  std::string expected;
  for (const auto& s : all) expected += s;
  EXPECT_EQ(read_file(log), expected);  // nothing lost, nothing doubled
}

TEST(NmeaOutput, OpeningAnUnwritableLogFailsAtStartUp) {
  NmeaOutputOptions o;
  o.log_path = "/nonexistent-dir-shipnav/nav.nmea";
  EXPECT_THROW(NmeaOutput{o}, IoError);
}

TEST(NmeaOutput, OptionsAreValidated) {
  {
    NmeaOutputOptions o;
    o.rate_hz[3] = 101.0;
    try {
      o.validate();
      ADD_FAILURE() << "101 Hz accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("rate_hz[ZDA]"), std::string::npos) << e.what();
    }
  }
  {
    NmeaOutputOptions o;
    o.rate_hz[0] = -1.0;
    EXPECT_THROW(o.validate(), std::invalid_argument);
  }
  {
    NmeaOutputOptions o;
    o.udp_enabled = true;
    o.udp_port = 0;
    EXPECT_THROW(o.validate(), std::invalid_argument);
    o.udp_port = 10111;
    o.udp_format = NmeaUdpFormat::kIec61162_450;
    o.udp_source_id = "INS1";
    EXPECT_THROW(o.validate(), std::invalid_argument);
    o.udp_source_id = "IN0001";
    EXPECT_NO_THROW(o.validate());
    o.flush_interval_s = 0.0;
    EXPECT_THROW(o.validate(), std::invalid_argument);
  }
}

/// Receives every datagram that arrives within `timeout_ms` of the last one.
std::vector<UdpDatagram> drain(UdpSource& src, std::size_t expected, int timeout_ms = 2000) {
  std::vector<UdpDatagram> got;
  while (got.size() < expected) {
    auto d = src.receive(timeout_ms);
    if (!d) break;
    got.push_back(std::move(*d));
  }
  return got;
}

TEST(NmeaOutputUdp, PlainSentencesArriveOnLoopback) {
  UdpSourceOptions so;
  so.bind_address = "127.0.0.1";
  so.port = 0;  // ephemeral
  UdpSource src(so);
  NmeaOutputOptions o;
  o.udp_enabled = true;
  o.udp_host = "127.0.0.1";
  o.udp_port = src.local_port();
  o.rate_hz = {1.0, 1.0, 1.0, 1.0, 10.0, 10.0, 10.0, 10.0};
  NmeaOutput out(o);
  std::vector<std::string> sent;
  // A body rate with every solution, so that even the first ROT has a rate (without one, the first ROT of a
  // run is "$INROT,,V", which the decoder counts as missing_field).
  NavNmeaAux aux;
  aux.omega_ib_b_radps = Eigen::Vector3d(0.0, 0.0, 0.01);
  for (int i = 0; i < 20; ++i) {  // 2 s at 10 Hz: 20 datagrams (one per solution)
    for (const auto& s : out.push(solution(kT0 + i * 100'000'000LL), aux)) sent.push_back(s);
  }
  EXPECT_EQ(out.status().udp.writes, 20u);
  EXPECT_EQ(out.status().udp.errors, 0u);
  const auto got = drain(src, 20);
  ASSERT_EQ(got.size(), 20u);
  std::string all;
  for (const auto& d : got) all += d.data;
  std::string expected;
  for (const auto& s : sent) expected += s;
  EXPECT_EQ(all, expected);  // loopback keeps order and content
  // And our own stream decoder takes them as they come.
  NmeaStreamDecoder dec("udp");
  for (const auto& d : got) dec.feed_datagram(d.data, d.number, d.receive_time_ns);
  dec.finish();
  EXPECT_EQ(dec.report().rejected, 0u) << dec.report().summary();
  EXPECT_EQ(dec.samples().gnss.size(), 2u);      // GGA + RMC + VTG + ZDA epochs at 0 s and 1 s
  EXPECT_EQ(dec.samples().heading.size(), 40u);  // HDT + THS at 10 Hz
  EXPECT_EQ(dec.samples().attitude.size(), 20u); // PASHR at 10 Hz
  EXPECT_EQ(dec.samples().rate_of_turn.size(), 20u);
}

TEST(NmeaOutputUdp, Iec61162_450DatagramsCarryTheSourceAndLineCount) {
  UdpSourceOptions so;
  so.bind_address = "127.0.0.1";
  so.port = 0;
  UdpSource src(so);
  NmeaOutputOptions o;
  o.udp_enabled = true;
  o.udp_port = src.local_port();
  o.udp_format = NmeaUdpFormat::kIec61162_450;
  o.udp_source_id = "IN0042";
  o.udp_one_sentence_per_datagram = true;
  o.rate_hz = {1.0, 0, 0, 0, 1.0, 0, 0, 0};
  NmeaOutput out(o);
  out.push(solution(kT0));
  out.push(solution(kT0 + kNsPerSecond));
  const auto got = drain(src, 4);
  ASSERT_EQ(got.size(), 4u);
  for (std::size_t i = 0; i < got.size(); ++i) {
    const std::string& d = got[i].data;
    ASSERT_GE(d.size(), 6u);
    EXPECT_EQ(d.substr(0, 6), std::string("UdPbC\0", 6));
    const std::string line = d.substr(6);
    const auto m = parse_nmea(line);
    ASSERT_TRUE(m.ok()) << line << ": " << to_string(m.reason());
    EXPECT_EQ(m->tag_source, "IN0042");
    EXPECT_NE(line.find(",n:" + std::to_string(i + 1) + "*"), std::string::npos) << line;
  }
}

TEST(NmeaOutputUdp, SendErrorsAreCountedNotThrown) {
  // A datagram larger than the UDP maximum cannot be sent: force it with many sentences in one datagram? The
  // sentences are short, so instead send to a broadcast address without SO_BROADCAST, which the kernel refuses
  // (EACCES) without any packet leaving the host.
  NmeaOutputOptions o;
  o.udp_enabled = true;
  o.udp_host = "255.255.255.255";
  o.udp_port = 10111;
  o.rate_hz = {1.0, 0, 0, 0, 0, 0, 0, 0};
  NmeaOutput out(o);
  EXPECT_NO_THROW(out.push(solution(kT0)));
  EXPECT_EQ(out.status().udp.errors, 1u);
  EXPECT_FALSE(out.status().udp.ok);
  // EACCES (no SO_BROADCAST) normally; ENETUNREACH inside a network namespace with only loopback (CI).
  EXPECT_TRUE(out.status().udp.last_errno == EACCES || out.status().udp.last_errno == ENETUNREACH)
      << out.status().udp.last_errno;
  EXPECT_EQ(out.status().udp.dropped_lines, 1u);
  EXPECT_EQ(out.status().sentences[0], 1u);
}

// ---- config section -------------------------------------------------------------------------------------------

TEST(OutputConfig, DefaultsAndKeys) {
  const Config d = load_config_string("");
  EXPECT_EQ(d.output.directory, "shipnav-out");
  EXPECT_TRUE(d.output.nav_csv);
  EXPECT_DOUBLE_EQ(d.output.nav_csv_interval_s, 1.0);
  EXPECT_TRUE(d.output.kml);
  EXPECT_TRUE(d.output.gpx);
  EXPECT_TRUE(d.output.nmea.log_enabled);
  EXPECT_EQ(d.output.nmea_log_path(), "shipnav-out/nav.nmea");
  EXPECT_FALSE(d.output.nmea.udp_enabled);
  EXPECT_EQ(d.output.nmea.udp_host, "127.0.0.1");
  EXPECT_EQ(d.output.nmea.udp_port, 10111);
  EXPECT_EQ(d.output.nmea.udp_format, NmeaUdpFormat::kPlain);
  EXPECT_DOUBLE_EQ(d.output.nmea.rates.gga_hz, 1.0);
  EXPECT_DOUBLE_EQ(d.output.nmea.rates.pashr_hz, 10.0);
  EXPECT_NO_THROW(d.output.validate());

  const Config c = load_config_string(R"(
output:
  directory: /tmp/run1
  nav_csv: false
  nav_csv_interval_s: 0.5
  kml: false
  track_interval_s: 5
  nmea:
    log: true
    log_file: out.nmea
    udp: {enabled: true, host: 127.0.0.1, port: 20001, format: 61162-450, source_id: IN0007}
    rates: {gga_hz: 2, rot_hz: 0, pashr_hz: 50}
)");
  EXPECT_EQ(c.output.directory, "/tmp/run1");
  EXPECT_FALSE(c.output.nav_csv);
  EXPECT_DOUBLE_EQ(c.output.nav_csv_interval_s, 0.5);
  EXPECT_FALSE(c.output.kml);
  EXPECT_TRUE(c.output.gpx);
  EXPECT_DOUBLE_EQ(c.output.track_interval_s, 5.0);
  EXPECT_EQ(c.output.nmea_log_path(), "/tmp/run1/out.nmea");
  EXPECT_TRUE(c.output.nmea.udp_enabled);
  EXPECT_EQ(c.output.nmea.udp_port, 20001);
  EXPECT_EQ(c.output.nmea.udp_format, NmeaUdpFormat::kIec61162_450);
  EXPECT_EQ(c.output.nmea.udp_source_id, "IN0007");
  const NmeaOutputOptions o = make_nmea_output_options(c.output);
  EXPECT_EQ(o.rate_hz[static_cast<std::size_t>(NavSentence::kGga)], 2.0);
  EXPECT_EQ(o.rate_hz[static_cast<std::size_t>(NavSentence::kRot)], 0.0);
  EXPECT_EQ(o.rate_hz[static_cast<std::size_t>(NavSentence::kPashr)], 50.0);
  EXPECT_EQ(o.rate_hz[static_cast<std::size_t>(NavSentence::kHdt)], 10.0);
  EXPECT_EQ(o.udp_port, 20001);
  EXPECT_EQ(o.log_path, "/tmp/run1/out.nmea");
  EXPECT_NO_THROW(o.validate());
  // The resolved configuration prints the section.
  const std::string yaml = to_yaml(c);
  EXPECT_NE(yaml.find("IN0007"), std::string::npos);
  EXPECT_NE(yaml.find("pashr_hz: 50"), std::string::npos);
  EXPECT_NE(yaml.find("format: 61162-450"), std::string::npos);
  // Log off.
  EXPECT_EQ(load_config_string("output: {nmea: {log: false}}").output.nmea_log_path(), "");
}

void expect_config_error(const std::string& yaml, const std::string& key) {
  try {
    (void)load_config_string(yaml);
    ADD_FAILURE() << "accepted: " << yaml;
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
  }
}

TEST(OutputConfig, BadValuesNameTheKey) {
  expect_config_error("output: {nmea: {rates: {hdt_hz: 101}}}", "output.nmea.rates.hdt_hz");
  expect_config_error("output: {nmea: {rates: {gga_hz: -1}}}", "output.nmea.rates.gga_hz");
  expect_config_error("output: {nmea: {udp: {port: 0}}}", "output.nmea.udp.port");
  expect_config_error("output: {nmea: {udp: {port: 65536}}}", "output.nmea.udp.port");
  expect_config_error("output: {nmea: {udp: {format: binary}}}", "output.nmea.udp.format");
  expect_config_error("output: {nmea: {udp: {host: 300.1.1.1}}}", "output.nmea.udp.host");
  expect_config_error("output: {nmea: {udp: {host: localhost}}}", "output.nmea.udp.host");
  expect_config_error("output: {nmea: {udp: {source_id: INS}}}", "output.nmea.udp.source_id");
  expect_config_error("output: {nav_csv_interval_s: -1}", "output.nav_csv_interval_s");
  expect_config_error("output: {directory: ''}", "output.directory");
  expect_config_error("output: {nmea: {log_file: 'dir/'}}", "output.nmea.log_file");
  expect_config_error("output: {kml: maybe}", "output.kml");
  OutputConfig c;
  c.nmea.udp_port = 70000;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  EXPECT_THROW((void)make_nmea_output_options(c), std::invalid_argument);
}

}  // namespace
}  // namespace shipnav::io
