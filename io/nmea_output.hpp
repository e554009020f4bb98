#pragma once
/// @file
/// @brief NMEA output of the navigation solution: per-sentence rates on the solution's own time base, and two
/// sinks, UDP (plain NMEA as chart plotters take it, or IEC 61162-450 datagrams) and an append-only log file.
///
/// Scheduling: a sentence with rate r is due once per slot of its period P = 1/r on the solution time axis
/// (slot = floor(t / P), so 1 Hz sentences fall on whole UTC seconds): the first solution in each new slot
/// emits it. This follows the solution timestamps, never the wall clock, so a replay at any speed gives the
/// same output. With solutions slower than r, every solution emits it (one per solution, never more). A time
/// that goes back (re-initialisation) restarts the schedule.
///
/// Log file: opened for appending (O_APPEND), one sentence per line as sent ("$...*hh\r\n"); sentences
/// without a time of their own (HDT, THS, ROT) are prefixed with an IEC 61162-450 TAG block "\c:<unix ms>*hh\"
/// by default, so the log replays through io/nmea_stream. Writes are buffered and flushed when the buffer is
/// large, when flush_interval_s of wall time (steady clock) has passed since the last flush (checked on every
/// push() and poll()), on flush()/close() and in the destructor. A write error (ENOSPC, EIO, EFBIG, ...) is
/// counted and recorded, never thrown: what was written stays in the file, the unwritten data stays buffered
/// and is retried at the next flush, and only when the retry buffer exceeds max_pending_log_bytes are the
/// oldest pending lines dropped (counted). The navigation loop keeps running either way.
///
/// UDP: one datagram per solution with every due sentence (or one per sentence). A failed send is counted
/// and recorded, never thrown.
///
/// NOTE: a caller that may go a long time without solutions (a live stream that stalls) calls poll() from its
/// wait loop so that the one-second flush still holds.
#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "filters/nav_solution.hpp"
#include "io/nav_nmea.hpp"
#include "io/output_config.hpp"
#include "io/udp_source.hpp"

namespace shipnav::io {

struct NmeaOutputOptions {
  /// Output rate per sentence [Hz], indexed by NavSentence (GGA, RMC, VTG, ZDA, HDT, THS, ROT, PASHR);
  /// 0 = off. At most 100 Hz.
  std::array<double, kNavSentenceCount> rate_hz{1.0, 1.0, 1.0, 1.0, 10.0, 10.0, 10.0, 10.0};
  NavNmeaOptions nav;  ///< talker ("IN") and formatting

  /// Log file path; empty = no log file.
  std::string log_path;
  /// Prefix HDT / THS / ROT in the log with a TAG block carrying the solution time (replayable log).
  bool log_tag_untimed = true;
  /// Longest wall-clock interval between log flushes [s] (> 0).
  double flush_interval_s = 1.0;
  /// Buffer size that triggers a flush before the interval is over [bytes].
  std::size_t log_buffer_bytes = 64 * 1024;
  /// Unwritten log data kept for retry after write errors; beyond it the oldest lines are dropped [bytes].
  std::size_t max_pending_log_bytes = 4 * 1024 * 1024;

  bool udp_enabled = false;
  std::string udp_host = "127.0.0.1";  ///< IPv4 address (unicast, multicast or broadcast)
  std::uint16_t udp_port = static_cast<std::uint16_t>(kNmeaOutputDefaultPort);
  NmeaUdpFormat udp_format = NmeaUdpFormat::kPlain;
  /// IEC 61162-450 source identifier (system function ID): 2 letters/digits + 4 digits, e.g. "IN0001".
  std::string udp_source_id = "IN0001";
  bool udp_one_sentence_per_datagram = false;
  /// Multicast only (see UdpSenderOptions).
  int udp_multicast_ttl = 1;

  /// Wall clock used for the flush interval (a seam for tests); empty = std::chrono::steady_clock::now.
  std::function<std::chrono::steady_clock::time_point()> clock;

  /// Throws std::invalid_argument naming the field (rates outside [0, 100] Hz, port 0, bad source id,
  /// non-positive flush interval, ...).
  void validate() const;
};

/// Counters and error state of one sink.
struct NmeaSinkStatus {
  bool enabled = false;
  std::uint64_t sentences = 0;     ///< sentences handed to the sink
  std::uint64_t bytes = 0;         ///< bytes written to the file / sent
  std::uint64_t writes = 0;        ///< successful write(2) calls / datagrams sent
  std::uint64_t errors = 0;        ///< failed write(2) calls / sends
  std::uint64_t dropped_bytes = 0; ///< log: pending data given up (retry buffer full); UDP: bytes not sent
  std::uint64_t dropped_lines = 0; ///< log: lines given up; UDP: sentences not sent
  int last_errno = 0;
  std::string last_error;          ///< "write 'path': No space left on device"; empty when none yet
  /// True when the most recent write / send succeeded (or none failed yet).
  bool ok = true;
};

struct NmeaOutputStatus {
  std::uint64_t solutions = 0;                                 ///< push() calls
  std::array<std::uint64_t, kNavSentenceCount> sentences{};    ///< emitted, per NavSentence
  std::uint64_t format_errors = 0;  ///< sentences that could not be formed (NmeaError; should stay 0)
  std::string last_format_error;
  NmeaSinkStatus log;
  NmeaSinkStatus udp;
  std::uint64_t total_sentences() const;
  /// No sink has an error outstanding (log.ok && udp.ok) and no sentence failed to form.
  bool healthy() const { return log.ok && udp.ok && format_errors == 0; }
};

/// The options of the `output` config section (log path inside cfg.directory, UDP, rates); everything else
/// keeps its default.
NmeaOutputOptions make_nmea_output_options(const OutputConfig& cfg);

class NmeaOutput {
 public:
  /// Validates the options, opens the log file (appending; IoError if it cannot be opened) and the UDP
  /// socket (UdpError for an invalid address). These are start-up errors; after construction nothing throws.
  explicit NmeaOutput(NmeaOutputOptions options);
  /// Flushes and closes (errors are recorded, not thrown).
  ~NmeaOutput();
  NmeaOutput(const NmeaOutput&) = delete;
  NmeaOutput& operator=(const NmeaOutput&) = delete;

  /// Takes one solution (in time order); emits the due sentences to the sinks and returns them (valid until
  /// the next push). Never throws for I/O problems: they are in status().
  const std::vector<std::string>& push(const filters::NavSolution& sol, const NavNmeaAux& aux = {});
  /// Flushes the log if flush_interval_s of wall time has passed since the last flush.
  void poll();
  /// Writes everything buffered now. Returns false if some data could not be written (see status()).
  bool flush();
  /// Flushes and closes the log file; later pushes still go to UDP, log lines are then counted as dropped.
  void close();

  const NmeaOutputStatus& status() const noexcept { return status_; }
  /// Bytes buffered for the log and not yet written.
  std::size_t pending_log_bytes() const noexcept { return pending_.size(); }
  const NmeaOutputOptions& options() const noexcept { return opt_; }
  /// The encoder (last solution, rate of turn).
  const NavNmeaEncoder& encoder() const noexcept { return encoder_; }

 private:
  std::chrono::steady_clock::time_point now() const;
  void write_log(const std::string& line);
  void send_udp(const std::vector<std::string>& sentences);
  void record_log_error(const char* op, int err);

  NmeaOutputOptions opt_;
  NavNmeaEncoder encoder_;
  std::array<TimeNs, kNavSentenceCount> period_ns_{};
  std::array<std::optional<std::int64_t>, kNavSentenceCount> last_slot_{};
  std::optional<TimeNs> last_t_ns_;
  std::vector<std::string> out_;
  NmeaOutputStatus status_;
  // log
  int fd_ = -1;
  std::string pending_;
  std::vector<std::size_t> pending_line_ends_;  // offsets just past each buffered line (for dropping oldest)
  std::chrono::steady_clock::time_point last_flush_;
  // udp
  std::unique_ptr<UdpSender> udp_;
  std::uint64_t udp_line_count_ = 1;
};

}  // namespace shipnav::io
