#include "io/nmea_output.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <utility>

#include "io/atomic_file.hpp"
#include "io/nmea_emit.hpp"
#include "io/utc_time.hpp"

namespace shipnav::io {
namespace {

bool untimed(NavSentence s) { return s == NavSentence::kHdt || s == NavSentence::kThs || s == NavSentence::kRot; }

}  // namespace

NmeaOutputOptions make_nmea_output_options(const OutputConfig& cfg) {
  NmeaOutputOptions o;
  o.rate_hz = cfg.nmea.rates.as_array();
  o.log_path = cfg.nmea_log_path();
  o.udp_enabled = cfg.nmea.udp_enabled;
  o.udp_host = cfg.nmea.udp_host;
  if (cfg.nmea.udp_port < 1 || cfg.nmea.udp_port > 65535) {
    throw std::invalid_argument("output.nmea.udp.port: " + std::to_string(cfg.nmea.udp_port) +
                                " is out of range [1, 65535]");
  }
  o.udp_port = static_cast<std::uint16_t>(cfg.nmea.udp_port);
  o.udp_format = cfg.nmea.udp_format;
  o.udp_source_id = cfg.nmea.udp_source_id;
  return o;
}

void NmeaOutputOptions::validate() const {
  for (std::size_t i = 0; i < kNavSentenceCount; ++i) {
    const double r = rate_hz[i];
    if (!(r >= 0.0 && r <= 100.0)) {
      throw std::invalid_argument(std::string("NmeaOutputOptions.rate_hz[") + to_string(static_cast<NavSentence>(i)) +
                                  "] = " + std::to_string(r) + " is outside [0, 100] Hz");
    }
  }
  if (!(flush_interval_s > 0.0 && flush_interval_s <= 3600.0)) {
    throw std::invalid_argument("NmeaOutputOptions.flush_interval_s must be in (0, 3600] s");
  }
  if (log_buffer_bytes == 0) throw std::invalid_argument("NmeaOutputOptions.log_buffer_bytes must be > 0");
  if (max_pending_log_bytes < log_buffer_bytes) {
    throw std::invalid_argument("NmeaOutputOptions.max_pending_log_bytes must be >= log_buffer_bytes");
  }
  if (udp_enabled) {
    if (udp_port == 0) throw std::invalid_argument("NmeaOutputOptions.udp_port must be in 1..65535");
    if (udp_host.empty()) throw std::invalid_argument("NmeaOutputOptions.udp_host is empty");
    if (udp_format == NmeaUdpFormat::kIec61162_450 && !valid_61162_source_id(udp_source_id)) {
      throw std::invalid_argument("NmeaOutputOptions.udp_source_id '" + udp_source_id +
                                  "' is not an IEC 61162-450 source id (2 letters/digits + 4 digits, e.g. IN0001)");
    }
    if (udp_multicast_ttl < 0 || udp_multicast_ttl > 255) {
      throw std::invalid_argument("NmeaOutputOptions.udp_multicast_ttl must be in 0..255");
    }
  }
}

std::uint64_t NmeaOutputStatus::total_sentences() const {
  std::uint64_t n = 0;
  for (auto c : sentences) n += c;
  return n;
}

NmeaOutput::NmeaOutput(NmeaOutputOptions options) : opt_(std::move(options)), encoder_(opt_.nav) {
  opt_.validate();
  for (std::size_t i = 0; i < kNavSentenceCount; ++i) {
    period_ns_[i] = opt_.rate_hz[i] > 0.0 ? static_cast<TimeNs>(std::llround(1e9 / opt_.rate_hz[i])) : 0;
  }
  last_flush_ = now();
  if (opt_.udp_enabled) {
    UdpSenderOptions u;
    u.destination_address = opt_.udp_host;
    u.destination_port = opt_.udp_port;
    u.multicast_ttl = opt_.udp_multicast_ttl;
    udp_ = std::make_unique<UdpSender>(u);  // throws UdpError for a bad address
    status_.udp.enabled = true;
  }
  if (!opt_.log_path.empty()) {
    int fd = -1;
    do {
      fd = ::open(opt_.log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0666);
    } while (fd < 0 && errno == EINTR);
    if (fd < 0) throw IoError("open", opt_.log_path, errno);
    fd_ = fd;
    status_.log.enabled = true;
  }
}

NmeaOutput::~NmeaOutput() { close(); }

std::chrono::steady_clock::time_point NmeaOutput::now() const {
  return opt_.clock ? opt_.clock() : std::chrono::steady_clock::now();
}

const std::vector<std::string>& NmeaOutput::push(const filters::NavSolution& sol, const NavNmeaAux& aux) {
  out_.clear();
  ++status_.solutions;
  encoder_.update(sol, aux);
  if (last_t_ns_ && sol.t_ns < *last_t_ns_) {
    for (auto& s : last_slot_) s.reset();  // time went back: restart the schedule
  }
  last_t_ns_ = sol.t_ns;
  std::vector<NavSentence> due;
  for (std::size_t i = 0; i < kNavSentenceCount; ++i) {
    if (period_ns_[i] == 0) continue;
    const std::int64_t slot = floor_div(sol.t_ns, period_ns_[i]);
    if (last_slot_[i] && *last_slot_[i] == slot) continue;
    last_slot_[i] = slot;
    const auto type = static_cast<NavSentence>(i);
    std::optional<std::string> text;
    try {
      text = encoder_.sentence(type);
    } catch (const std::exception& e) {  // NmeaError: a formatting bug; counted, never out of the nav loop
      ++status_.format_errors;
      status_.last_format_error = std::string(to_string(type)) + ": " + e.what();
      continue;
    }
    if (!text) continue;
    ++status_.sentences[i];
    out_.push_back(std::move(*text));
    due.push_back(type);
  }
  if (!out_.empty()) {
    for (std::size_t k = 0; k < out_.size(); ++k) {
      if (fd_ >= 0) {
        write_log(opt_.log_tag_untimed && untimed(due[k]) ? nmea_tag_block_unix_ms(sol.t_ns) + out_[k] : out_[k]);
      } else if (status_.log.enabled) {
        ++status_.log.dropped_lines;  // closed
      }
    }
    if (udp_) send_udp(out_);
  }
  poll();
  return out_;
}

void NmeaOutput::write_log(const std::string& line) {
  ++status_.log.sentences;
  pending_ += line;
  pending_line_ends_.push_back(pending_.size());
  // Retry buffer full (writes keep failing): give up the oldest lines.
  if (pending_.size() > opt_.max_pending_log_bytes) {
    std::size_t drop_lines = 0;
    std::size_t drop_bytes = 0;
    while (drop_lines < pending_line_ends_.size() && pending_.size() - drop_bytes > opt_.max_pending_log_bytes) {
      drop_bytes = pending_line_ends_[drop_lines];
      ++drop_lines;
    }
    pending_.erase(0, drop_bytes);
    pending_line_ends_.erase(pending_line_ends_.begin(), pending_line_ends_.begin() + static_cast<long>(drop_lines));
    for (auto& e : pending_line_ends_) e -= drop_bytes;
    status_.log.dropped_bytes += drop_bytes;
    status_.log.dropped_lines += drop_lines;
  }
  if (pending_.size() >= opt_.log_buffer_bytes) flush();
}

void NmeaOutput::record_log_error(const char* op, int err) {
  ++status_.log.errors;
  status_.log.ok = false;
  status_.log.last_errno = err;
  status_.log.last_error = IoError(op, opt_.log_path, err).what();
}

bool NmeaOutput::flush() {
  last_flush_ = now();
  if (fd_ < 0) return pending_.empty();
  std::size_t done = 0;
  while (done < pending_.size()) {
    const ssize_t n = ::write(fd_, pending_.data() + done, pending_.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      record_log_error("write", errno);
      break;
    }
    if (n == 0) {  // not expected for a regular file; treat as an error so the loop cannot spin
      record_log_error("write", EIO);
      break;
    }
    done += static_cast<std::size_t>(n);
    status_.log.bytes += static_cast<std::uint64_t>(n);
    ++status_.log.writes;
    status_.log.ok = true;
  }
  if (done > 0) {
    pending_.erase(0, done);
    std::size_t first_kept = 0;
    while (first_kept < pending_line_ends_.size() && pending_line_ends_[first_kept] <= done) ++first_kept;
    pending_line_ends_.erase(pending_line_ends_.begin(), pending_line_ends_.begin() + static_cast<long>(first_kept));
    for (auto& e : pending_line_ends_) e -= done;
  }
  return pending_.empty();
}

void NmeaOutput::poll() {
  if (fd_ < 0 || pending_.empty()) return;
  const auto interval = std::chrono::duration<double>(opt_.flush_interval_s);
  if (now() - last_flush_ >= interval) flush();
}

void NmeaOutput::close() {
  if (fd_ < 0) return;
  flush();
  if (!pending_.empty()) {  // could not be written even now: given up, and said so
    status_.log.dropped_bytes += pending_.size();
    status_.log.dropped_lines += pending_line_ends_.size();
    pending_.clear();
    pending_line_ends_.clear();
  }
  if (::close(fd_) != 0 && errno != EINTR) record_log_error("close", errno);
  fd_ = -1;
}

void NmeaOutput::send_udp(const std::vector<std::string>& sentences) {
  auto send_one = [&](const std::vector<std::string>& group) {
    std::string datagram;
    if (opt_.udp_format == NmeaUdpFormat::kIec61162_450) {
      datagram = make_61162_450_datagram(group, opt_.udp_source_id, &udp_line_count_);
    } else {
      for (const auto& s : group) datagram += s;
    }
    status_.udp.sentences += group.size();
    try {
      udp_->send(datagram);
      status_.udp.bytes += datagram.size();
      ++status_.udp.writes;
      status_.udp.ok = true;
    } catch (const UdpError& e) {
      ++status_.udp.errors;
      status_.udp.ok = false;
      status_.udp.last_errno = e.error_number();
      status_.udp.last_error = e.what();
      status_.udp.dropped_bytes += datagram.size();
      status_.udp.dropped_lines += group.size();
    }
  };
  if (opt_.udp_one_sentence_per_datagram) {
    for (const auto& s : sentences) send_one({s});
  } else {
    send_one(sentences);
  }
}

}  // namespace shipnav::io
