#include "io/nmea_stream.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "io/atomic_file.hpp"
#include "io/utc_time.hpp"

namespace shipnav::io {
namespace {

constexpr unsigned bit(NmeaSentenceType t) { return 1u << static_cast<unsigned>(t); }
constexpr unsigned kGgaBit = bit(NmeaSentenceType::kGga);

bool is_blank(std::string_view line) noexcept {
  for (char c : line) {
    if (c != ' ' && c != '\t' && c != '\r' && c != '\n') return false;
  }
  return true;
}

/// GGA field 6 -> GnssQuality. NOTE: 9 is not in NMEA 0183 4.1; receivers that use it (NovAtel) mean SBAS,
/// i.e. a differential solution.
GnssQuality quality_from_gga(int q) noexcept {
  if (q >= 0 && q <= 8) return static_cast<GnssQuality>(q);
  return GnssQuality::kDifferential;
}

/// Horizontal velocity from SOG / COG. NOTE: RMC / VTG carry no vertical speed; v_d is set to 0 and the velocity
/// sigmas stay unknown (< 0).
bool apply_velocity(GnssFix& fix, const std::optional<double>& sog, const std::optional<double>& cog) {
  if (!sog) return false;
  if (!cog && *sog != 0.0) return false;  // receivers blank the COG when stopped; otherwise it is unknown
  const double c = cog.value_or(0.0);
  fix.has_velocity = true;
  fix.has_vertical_velocity = false;  // SOG / COG only
  fix.v_n_mps = Eigen::Vector3d(*sog * std::cos(c), *sog * std::sin(c), 0.0);
  return true;
}

void apply_gst(GnssFix& fix, const ParsedGst& g) {
  fix.sigma_pos_ned_m = Eigen::Vector3d(g.sigma_lat_m.value_or(-1.0), g.sigma_lon_m.value_or(-1.0),
                                        g.sigma_alt_m.value_or(-1.0));
}

bool is_gnss_talker(std::string_view t) noexcept {
  return t == "GP" || t == "GN" || t == "GL" || t == "GA" || t == "GB" || t == "BD" || t == "GQ" || t == "GI";
}

}  // namespace

void NmeaSamples::clear() noexcept {
  gnss.clear();
  heading.clear();
  speed_log.clear();
  rate_of_turn.clear();
  attitude.clear();
}

std::string nmea_excerpt(std::string_view line, std::size_t max_chars) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string out;
  out.reserve(std::min(line.size(), max_chars) + 8);
  for (char c : line) {
    if (out.size() >= max_chars) {
      out += "...";
      break;
    }
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u <= 0x7E) {
      out += c;
    } else {
      out += "\\x";
      out += kHex[u >> 4];
      out += kHex[u & 0xF];
    }
  }
  return out;
}

std::string NmeaStreamReport::format(const NmeaIssue& issue) const {
  std::string s = source;
  if (issue.where.sentence == 0) {
    s += ':';
    s += std::to_string(issue.where.line);
  } else {
    s += ": datagram ";
    s += std::to_string(issue.where.line);
    s += " sentence ";
    s += std::to_string(issue.where.sentence);
  }
  s += ": ";
  s += to_string(issue.reason);
  if (issue.field > 0) {
    s += " (field ";
    s += std::to_string(issue.field);
    s += ')';
  }
  s += ": ";
  s += issue.excerpt;
  return s;
}

std::string NmeaStreamReport::summary() const {
  std::string s = source + ": " + std::to_string(lines) + " lines";
  if (blank_lines > 0) s += " (+" + std::to_string(blank_lines) + " blank)";
  if (datagrams > 0) s += " in " + std::to_string(datagrams) + " datagrams";
  s += ", " + std::to_string(accepted) + " accepted, " + std::to_string(rejected) + " rejected";
  if (rejected > 0) {
    s += " (";
    bool first = true;
    for (std::size_t i = 0; i < rejected_by_reason.size(); ++i) {
      if (rejected_by_reason[i] == 0) continue;
      if (!first) s += ", ";
      first = false;
      s += to_string(static_cast<NmeaReject>(i));
      s += ' ';
      s += std::to_string(rejected_by_reason[i]);
    }
    s += ')';
  }
  if (pending() > 0) s += ", " + std::to_string(pending()) + " pending";
  return s;
}

void NmeaStreamDecoder::Origin::persist() {
  if (excerpt.empty()) excerpt = nmea_excerpt(line);
  line = {};
}

NmeaStreamDecoder::NmeaStreamDecoder(std::string source_name, NmeaStreamOptions options)
    : opt_(std::move(options)) {
  report_.source = std::move(source_name);
  if (opt_.initial_date) {
    const NmeaDate& d = *opt_.initial_date;
    if (d.year < 1970 || d.year > 2261 || d.day < 1 || d.day > days_in_month(d.year, d.month)) {
      throw std::invalid_argument("NmeaStreamDecoder " + report_.source + ": initial_date " + std::to_string(d.year) +
                                  "-" + std::to_string(d.month) + "-" + std::to_string(d.day) +
                                  " is not a date in 1970..2261");
    }
    base_days_ = days_from_civil(d.year, d.month, d.day);
  }
}

NmeaSamples NmeaStreamDecoder::take_samples() {
  NmeaSamples s = std::move(out_);
  out_.clear();
  last_fix_index_.reset();
  return s;
}

// ---- accounting ---------------------------------------------------------------------------------------------

void NmeaStreamDecoder::accept(const Origin& o) {
  ++report_.accepted;
  ++report_.accepted_by_type[static_cast<std::size_t>(o.type)];
}

void NmeaStreamDecoder::reject(const Origin& o, NmeaReject reason, int field) {
  ++report_.rejected;
  ++report_.rejected_by_reason[static_cast<std::size_t>(reason)];
  if (report_.issues.size() < opt_.max_issues) {
    report_.issues.push_back({o.where, reason, field, o.excerpt.empty() ? nmea_excerpt(o.line) : o.excerpt});
  } else {
    ++report_.issues_not_listed;
  }
}

void NmeaStreamDecoder::reject_line(std::string_view line, NmeaLocation where, NmeaReject reason, int field) {
  Origin o;
  o.where = where;
  o.line = line;
  reject(o, reason, field);
}

// ---- feeding ------------------------------------------------------------------------------------------------

void NmeaStreamDecoder::feed_line(std::string_view line, std::uint64_t line_no,
                                  std::optional<TimeNs> receive_time_ns) {
  if (is_blank(line)) {
    ++report_.blank_lines;
    return;
  }
  handle_sentence(line, NmeaLocation{line_no, 0}, receive_time_ns);
}

void NmeaStreamDecoder::feed_text(std::string_view text) {
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = pos;
    while (end < text.size() && text[end] != '\n' && text[end] != '\r') ++end;
    const std::string_view line = text.substr(pos, end - pos);
    ++text_lines_;
    feed_line(line, text_lines_);
    if (end < text.size() && text[end] == '\r' && end + 1 < text.size() && text[end + 1] == '\n') ++end;
    pos = end + 1;
  }
}

bool split_nmea_datagram(std::string_view dg, std::vector<std::string_view>* lines) {
  lines->clear();
  const bool has_header_shape = dg.size() >= 6 && dg[5] == '\0';
  if (has_header_shape) {
    if (dg.substr(0, 5) != "UdPbC") return false;  // RaUdP (binary file), RrUdP (retransmission), ...
    dg.remove_prefix(6);
  } else if (dg.substr(0, 5) == "UdPbC") {
    return false;  // header without its NUL terminator
  }
  std::size_t pos = 0;
  while (pos < dg.size()) {
    std::size_t end = pos;
    while (end < dg.size() && dg[end] != '\n' && dg[end] != '\r') ++end;
    const std::string_view line = dg.substr(pos, end - pos);
    if (!is_blank(line)) lines->push_back(line);
    pos = end + 1;
  }
  return true;
}

void NmeaStreamDecoder::feed_datagram(std::string_view datagram, std::uint64_t datagram_no,
                                      std::optional<TimeNs> receive_time_ns, bool truncated) {
  ++report_.datagrams;
  std::vector<std::string_view> lines;
  if (truncated || !split_nmea_datagram(datagram, &lines)) {
    ++report_.lines;
    reject_line(datagram, NmeaLocation{datagram_no, 1}, NmeaReject::kBadDatagram, 0);
    return;
  }
  if (lines.empty()) ++report_.blank_lines;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    handle_sentence(lines[i], NmeaLocation{datagram_no, static_cast<std::uint32_t>(i + 1)}, receive_time_ns);
  }
}

// ---- time ---------------------------------------------------------------------------------------------------

bool NmeaStreamDecoder::virtual_time(TimeNs tod, TimeNs* vt) {
  if (!clock_valid_) {
    clock_valid_ = true;
    clock_vtime_ = tod;  // the first timed sentence defines virtual day 0
    *vt = tod;
    return true;
  }
  const std::int64_t cur_day = floor_div(clock_vtime_, kNsPerDay);
  const TimeNs last_tod = clock_vtime_ - cur_day * kNsPerDay;
  std::int64_t day = cur_day;
  // A time of day more than 12 h before the latest one is on the next day; more than 12 h after it, on the
  // previous day (a late sentence from before midnight).
  if (tod < last_tod - kNsPerDay / 2) {
    ++day;
  } else if (tod > last_tod + kNsPerDay / 2) {
    --day;
  }
  // NOTE: the day count is bounded (274 years of midnights) so that no arithmetic on it can overflow, whatever
  // the input.
  if (day > kMaxVirtualDays || day < -kMaxVirtualDays) return false;
  *vt = day * kNsPerDay + tod;
  if (*vt > clock_vtime_) clock_vtime_ = *vt;
  return true;
}

void NmeaStreamDecoder::pin_date(const NmeaDate& date, TimeNs vtime, const Origin& /*origin*/) {
  const std::int64_t vday = floor_div(vtime, kNsPerDay);
  const std::int64_t base = days_from_civil(date.year, date.month, date.day) - vday;
  if (base_days_ && *base_days_ == base) return;
  if (base_days_) ++report_.date_changes;
  base_days_ = base;
  while (!undated_.empty()) {
    Item item = std::move(undated_.front());
    undated_.pop_front();
    commit(std::move(item));
  }
}

void NmeaStreamDecoder::pin_from_tag(TimeNs unix_ns, TimeNs vtime) {
  if (base_days_) return;
  const std::int64_t vday = floor_div(vtime, kNsPerDay);
  const TimeNs tod = vtime - vday * kNsPerDay;
  // The TAG block time is the logging / transmission time, close to the sentence's own time: take the day
  // that puts the time of day nearest to it.
  const std::int64_t real_day = floor_div(unix_ns - tod + kNsPerDay / 2, kNsPerDay);
  const CivilDate d = civil_from_days(real_day);
  pin_date(NmeaDate{static_cast<int>(d.year), d.month, d.day}, vtime, Origin{});
}

bool NmeaStreamDecoder::untimed_time(const NmeaSentence& s, std::optional<TimeNs> receive_time_ns,
                                     bool* absolute, TimeNs* t) {
  if (opt_.use_tag_block_time && s.tag.unix_time_ns) {
    *absolute = true;
    *t = *s.tag.unix_time_ns;
    return true;
  }
  if (opt_.use_receive_time && receive_time_ns) {
    *absolute = true;
    *t = *receive_time_ns;
    return true;
  }
  if (opt_.use_latest_time_of_day && clock_valid_) {
    *absolute = false;
    *t = clock_vtime_;
    return true;
  }
  return false;
}

// ---- emitting -----------------------------------------------------------------------------------------------

void NmeaStreamDecoder::emit(Item&& item) {
  if (!base_days_ && (!item.absolute || !undated_.empty())) {
    for (Origin& o : item.origins) o.persist();
    undated_.push_back(std::move(item));
    if (undated_.size() > opt_.max_undated_samples) {
      for (const Origin& o : undated_.front().origins) reject(o, NmeaReject::kNoDate);
      undated_.pop_front();
    }
    return;
  }
  commit(std::move(item));
}

void NmeaStreamDecoder::commit(Item&& item) {
  TimeNs t = item.t;
  if (!item.absolute) {
    // (virtual day + base) is a real day number; multiply after adding so that only the real time can overflow.
    const std::int64_t day = floor_div(item.t, kNsPerDay) + *base_days_;
    TimeNs day_ns = 0;
    if (__builtin_mul_overflow(day, kNsPerDay, &day_ns) ||
        __builtin_add_overflow(day_ns, floor_mod(item.t, kNsPerDay), &t)) {
      for (const Origin& o : item.origins) reject(o, NmeaReject::kOutOfRange);
      return;
    }
  }
  auto& last = last_t_[static_cast<std::size_t>(item.kind)];
  if (last && t < *last) {
    for (const Origin& o : item.origins) reject(o, NmeaReject::kTimeWentBack);
    return;
  }
  last = t;
  switch (item.kind) {
    case Kind::kGnss: {
      auto& s = std::get<GnssFix>(item.sample);
      s.t_ns = t;
      out_.gnss.push_back(s);
      last_fix_index_ = out_.gnss.size() - 1;
      last_fix_vtime_ = item.t;
      break;
    }
    case Kind::kHeading: {
      auto& s = std::get<HeadingSample>(item.sample);
      s.t_ns = t;
      out_.heading.push_back(s);
      break;
    }
    case Kind::kSpeed: {
      auto& s = std::get<SpeedLogSample>(item.sample);
      s.t_ns = t;
      out_.speed_log.push_back(s);
      break;
    }
    case Kind::kRot: {
      auto& s = std::get<RateOfTurnSample>(item.sample);
      s.t_ns = t;
      out_.rate_of_turn.push_back(s);
      break;
    }
    case Kind::kAttitude: {
      auto& s = std::get<AttitudeSample>(item.sample);
      s.t_ns = t;
      out_.attitude.push_back(s);
      break;
    }
    case Kind::kCount: break;
  }
  for (const Origin& o : item.origins) accept(o);
}

// ---- GNSS epochs --------------------------------------------------------------------------------------------

void NmeaStreamDecoder::add_to_epoch(NmeaSentenceType type, TimeNs vtime, NmeaData&& data, Origin&& origin,
                                     bool accounted) {
  auto drop = [&](NmeaReject reason) {
    if (!accounted) reject(origin, reason);
  };
  if (epoch_.active && vtime != epoch_.vtime) {
    if (vtime < epoch_.vtime) {
      drop(NmeaReject::kTimeWentBack);
      return;
    }
    flush_epoch();
  }
  if (!epoch_.active) {
    if (have_last_epoch_ && vtime <= last_epoch_vtime_) {
      if (vtime < last_epoch_vtime_) {
        drop(NmeaReject::kTimeWentBack);
      } else if ((last_epoch_mask_ & bit(type)) != 0) {
        drop(NmeaReject::kDuplicateEpoch);
      } else {
        // A sentence of an epoch already emitted (early flush): the next epochs wait for this type too, and
        // this one still completes the fix while the decoder holds it (not yet taken by take_samples()).
        last_epoch_mask_ |= bit(type);
        GnssFix* fix = held_last_epoch_fix();
        if (fix == nullptr) {
          drop(NmeaReject::kLateForEpoch);
          return;
        }
        if (type == NmeaSentenceType::kGst) {
          apply_gst(*fix, std::get<ParsedGst>(data));
        } else if (type == NmeaSentenceType::kRmc) {
          const auto& r = std::get<ParsedRmc>(data);
          if (!fix->has_velocity && r.valid) apply_velocity(*fix, r.sog_mps, r.cog_rad);
        } else if (type == NmeaSentenceType::kVtg) {
          const auto& v = std::get<ParsedVtg>(data);
          if (!fix->has_velocity && v.valid) apply_velocity(*fix, v.sog_mps, v.cog_true_rad);
        }
        if (!accounted) accept(origin);
      }
      return;
    }
    epoch_ = Epoch{};
    epoch_.active = true;
    epoch_.vtime = vtime;
  }
  if ((epoch_.mask & bit(type)) != 0) {
    drop(NmeaReject::kDuplicateEpoch);
    return;
  }
  origin.persist();
  switch (type) {
    case NmeaSentenceType::kGga:
      epoch_.gga = std::get<ParsedGga>(std::move(data));
      epoch_.gga_origin = std::move(origin);
      break;
    case NmeaSentenceType::kRmc:
      epoch_.rmc = std::get<ParsedRmc>(std::move(data));
      epoch_.rmc_origin = std::move(origin);
      epoch_.rmc_accounted = accounted;
      break;
    case NmeaSentenceType::kVtg:
      epoch_.vtg = std::get<ParsedVtg>(std::move(data));
      epoch_.vtg_origin = std::move(origin);
      break;
    case NmeaSentenceType::kGst:
      epoch_.gst = std::get<ParsedGst>(std::move(data));
      epoch_.gst_origin = std::move(origin);
      break;
    default: return;
  }
  epoch_.mask |= bit(type);
  if (opt_.early_epoch_flush && (last_epoch_mask_ & kGgaBit) != 0 && (epoch_.mask & kGgaBit) != 0 &&
      (epoch_.mask & last_epoch_mask_) == last_epoch_mask_) {
    flush_epoch();
  }
}

GnssFix* NmeaStreamDecoder::held_last_epoch_fix() {
  if (!have_last_epoch_) return nullptr;
  for (auto it = undated_.rbegin(); it != undated_.rend(); ++it) {
    if (it->kind == Kind::kGnss && !it->absolute && it->t == last_epoch_vtime_) return &std::get<GnssFix>(it->sample);
  }
  if (last_fix_index_ && last_fix_vtime_ == last_epoch_vtime_ && *last_fix_index_ < out_.gnss.size()) {
    return &out_.gnss[*last_fix_index_];
  }
  return nullptr;
}

void NmeaStreamDecoder::flush_epoch() {
  if (!epoch_.active) return;
  Epoch e = std::move(epoch_);
  epoch_ = Epoch{};
  have_last_epoch_ = true;
  last_epoch_vtime_ = e.vtime;
  last_epoch_mask_ = e.mask;

  bool fix_ok = false;
  if (e.gga) {
    const int q = e.gga->quality;
    if (q == 0) {
      reject(e.gga_origin, NmeaReject::kNoFix, 6);
    } else if ((opt_.accepted_gga_qualities & (1u << q)) == 0) {
      reject(e.gga_origin, NmeaReject::kExcludedByOptions, 6);
    } else if (!e.gga->altitude_msl_m) {
      reject(e.gga_origin, NmeaReject::kMissingField, 9);
    } else {
      fix_ok = true;
    }
  }
  if (!fix_ok) {
    if (e.rmc && !e.rmc_accounted) reject(e.rmc_origin, NmeaReject::kEpochWithoutPosition);
    if (e.vtg) reject(e.vtg_origin, NmeaReject::kEpochWithoutPosition);
    if (e.gst) reject(e.gst_origin, NmeaReject::kEpochWithoutPosition);
    return;
  }
  const ParsedGga& g = *e.gga;
  GnssFix fix;
  fix.lat_rad = g.lat_rad;
  fix.lon_rad = g.lon_rad;
  fix.h_m = *g.altitude_msl_m + g.geoid_separation_m.value_or(opt_.missing_geoid_separation_m);
  fix.quality = quality_from_gga(g.quality);
  fix.num_satellites = g.num_satellites.value_or(0);
  fix.hdop = g.hdop.value_or(0.0);
  if (!(e.rmc && e.rmc->valid && apply_velocity(fix, e.rmc->sog_mps, e.rmc->cog_rad)) && e.vtg && e.vtg->valid) {
    apply_velocity(fix, e.vtg->sog_mps, e.vtg->cog_true_rad);
  }
  if (e.gst) apply_gst(fix, *e.gst);
  Item item;
  item.kind = Kind::kGnss;
  item.absolute = false;
  item.t = e.vtime;
  item.sample = fix;
  item.origins.push_back(std::move(e.gga_origin));
  if (e.rmc && !e.rmc_accounted) item.origins.push_back(std::move(e.rmc_origin));
  if (e.vtg) item.origins.push_back(std::move(e.vtg_origin));
  if (e.gst) item.origins.push_back(std::move(e.gst_origin));
  emit(std::move(item));
}

void NmeaStreamDecoder::finish() {
  flush_epoch();
  while (!undated_.empty()) {
    for (const Origin& o : undated_.front().origins) reject(o, NmeaReject::kNoDate);
    undated_.pop_front();
  }
}

// ---- one sentence -------------------------------------------------------------------------------------------

void NmeaStreamDecoder::handle_sentence(std::string_view line, NmeaLocation where,
                                        std::optional<TimeNs> receive_time_ns) {
  ++report_.lines;
  const NmeaFailure f = tokenize_nmea(line, opt_.parse, &sentence_);
  if (f.reason != NmeaReject::kNone) {
    reject_line(line, where, f.reason, f.field);
    return;
  }
  const NmeaSentence& s = sentence_;
  const auto type = nmea_sentence_type(s);
  if (!type) {
    reject_line(line, where, NmeaReject::kUnsupportedSentence, 0);
    return;
  }
  auto decoded = decode_nmea(s, opt_.parse);
  if (!decoded.ok()) {
    NmeaFailure fail = decoded.failure();
    // Receivers without a fix send GGA / RMC with an empty time: report that as what it is.
    if (fail.reason == NmeaReject::kMissingField && fail.field == 1) {
      if (*type == NmeaSentenceType::kGga && s.field(6) == "0") fail = {NmeaReject::kNoFix, 6};
      if (*type == NmeaSentenceType::kRmc && s.field(2) == "V") fail = {NmeaReject::kNoFix, 2};
    }
    reject_line(line, where, fail.reason, fail.field);
    return;
  }
  NmeaData& data = decoded.value();
  Origin origin;
  origin.where = where;
  origin.type = *type;
  origin.line = line;

  auto untimed_item = [&](Kind kind, Item* item) {
    item->kind = kind;
    if (!untimed_time(s, receive_time_ns, &item->absolute, &item->t)) {
      reject(origin, NmeaReject::kNoTimeReference);
      return false;
    }
    item->origins.push_back(origin);
    return true;
  };
  auto speed_item = [&](double lon, const std::optional<double>& trans, bool ground, bool valid) {
    Item item;
    if (!untimed_item(Kind::kSpeed, &item)) return;
    SpeedLogSample sl;
    sl.v_longitudinal_mps = lon;
    // NOTE: a missing transverse component (VHW never has one) is reported as 0; SpeedLogSample has no
    // "transverse unknown" flag.
    sl.v_transverse_mps = trans.value_or(0.0);
    sl.ground_referenced = ground;
    sl.valid = valid;
    item.sample = sl;
    emit(std::move(item));
  };

  switch (*type) {
    case NmeaSentenceType::kGga: {
      const auto& g = std::get<ParsedGga>(data);
      TimeNs vt = 0;
      if (!virtual_time(g.time_of_day_ns, &vt)) {
        reject(origin, NmeaReject::kOutOfRange, 1);
        break;
      }
      if (s.tag.unix_time_ns) pin_from_tag(*s.tag.unix_time_ns, vt);
      add_to_epoch(*type, vt, std::move(data), std::move(origin), false);
      break;
    }
    case NmeaSentenceType::kRmc: {
      const auto& r = std::get<ParsedRmc>(data);
      TimeNs vt = 0;
      if (!virtual_time(r.time_of_day_ns, &vt)) {
        reject(origin, NmeaReject::kOutOfRange, 1);
        break;
      }
      bool accounted = false;
      if (r.date) {
        pin_date(*r.date, vt, origin);
        accept(origin);
        accounted = true;
      } else if (s.tag.unix_time_ns) {
        pin_from_tag(*s.tag.unix_time_ns, vt);
      }
      add_to_epoch(*type, vt, std::move(data), std::move(origin), accounted);
      break;
    }
    case NmeaSentenceType::kGst: {
      TimeNs vt = 0;
      if (!virtual_time(std::get<ParsedGst>(data).time_of_day_ns, &vt)) {
        reject(origin, NmeaReject::kOutOfRange, 1);
        break;
      }
      if (s.tag.unix_time_ns) pin_from_tag(*s.tag.unix_time_ns, vt);
      add_to_epoch(*type, vt, std::move(data), std::move(origin), false);
      break;
    }
    case NmeaSentenceType::kVtg: {
      // No time field: it belongs to the epoch in progress, else to the last one emitted.
      if (epoch_.active) {
        add_to_epoch(*type, epoch_.vtime, std::move(data), std::move(origin), false);
      } else if (have_last_epoch_) {
        add_to_epoch(*type, last_epoch_vtime_, std::move(data), std::move(origin), false);
      } else {
        reject(origin, NmeaReject::kEpochWithoutPosition);
      }
      break;
    }
    case NmeaSentenceType::kZda: {
      const auto& z = std::get<ParsedZda>(data);
      TimeNs vt = 0;
      if (!virtual_time(z.time_of_day_ns, &vt)) {
        reject(origin, NmeaReject::kOutOfRange, 1);
        break;
      }
      pin_date(z.date, vt, origin);
      accept(origin);
      break;
    }
    case NmeaSentenceType::kHdt:
    case NmeaSentenceType::kThs: {
      HeadingSample h;
      h.source = *type == NmeaSentenceType::kHdt ? HeadingSource::kGyrocompassHdt : HeadingSource::kGyrocompassThs;
      std::optional<double> heading;
      if (*type == NmeaSentenceType::kHdt) {
        heading = std::get<ParsedHdt>(data).heading_rad;
        h.valid = true;
      } else {
        const auto& t = std::get<ParsedThs>(data);
        heading = t.heading_rad;
        h.valid = t.mode == 'A' || (t.mode == 'E' && opt_.ths_estimated_valid);
        if (t.mode == 'S') h.source = HeadingSource::kSimulated;
      }
      if (is_gnss_talker(s.talker) && h.source != HeadingSource::kSimulated) h.source = HeadingSource::kDualAntenna;
      if (!heading) {
        reject(origin, NmeaReject::kMissingField, 1);
        break;
      }
      h.heading_rad = *heading;
      Item item;
      if (!untimed_item(Kind::kHeading, &item)) break;
      item.sample = h;
      emit(std::move(item));
      break;
    }
    case NmeaSentenceType::kRot: {
      const auto& r = std::get<ParsedRot>(data);
      if (!r.rate_radps) {
        reject(origin, NmeaReject::kMissingField, 1);
        break;
      }
      Item item;
      if (!untimed_item(Kind::kRot, &item)) break;
      item.sample = RateOfTurnSample{0, *r.rate_radps, r.valid};
      emit(std::move(item));
      break;
    }
    case NmeaSentenceType::kVbw: {
      const auto& v = std::get<ParsedVbw>(data);
      const bool has_g = v.ground_longitudinal_mps.has_value();
      const bool has_w = v.water_longitudinal_mps.has_value();
      const SpeedLogReference ref = opt_.speed_log_reference;
      bool use_g = false;
      bool use_w = false;
      switch (ref) {
        case SpeedLogReference::kPreferGround:
          use_g = has_g && (v.ground_valid || !(has_w && v.water_valid));
          use_w = !use_g && has_w;
          break;
        case SpeedLogReference::kPreferWater:
          use_w = has_w && (v.water_valid || !(has_g && v.ground_valid));
          use_g = !use_w && has_g;
          break;
        case SpeedLogReference::kGroundOnly: use_g = has_g; break;
        case SpeedLogReference::kWaterOnly: use_w = has_w; break;
        case SpeedLogReference::kBoth:
          use_g = has_g;
          use_w = has_w;
          break;
      }
      if (!use_g && !use_w) {
        const bool excluded = (ref == SpeedLogReference::kGroundOnly && has_w) ||
                              (ref == SpeedLogReference::kWaterOnly && has_g);
        reject(origin, excluded ? NmeaReject::kExcludedByOptions : NmeaReject::kMissingField,
               excluded ? 0 : (ref == SpeedLogReference::kWaterOnly ? 1 : 4));
        break;
      }
      if (use_g && use_w) {
        // One line, two samples: account for the line once (with the second sample).
        Item first;
        if (!untimed_item(Kind::kSpeed, &first)) break;
        first.origins.clear();
        SpeedLogSample sl;
        sl.v_longitudinal_mps = *v.ground_longitudinal_mps;
        sl.v_transverse_mps = v.ground_transverse_mps.value_or(0.0);
        sl.ground_referenced = true;
        sl.valid = v.ground_valid;
        first.sample = sl;
        emit(std::move(first));
        speed_item(*v.water_longitudinal_mps, v.water_transverse_mps, false, v.water_valid);
        break;
      }
      if (use_g) {
        speed_item(*v.ground_longitudinal_mps, v.ground_transverse_mps, true, v.ground_valid);
      } else {
        speed_item(*v.water_longitudinal_mps, v.water_transverse_mps, false, v.water_valid);
      }
      break;
    }
    case NmeaSentenceType::kVhw: {
      const auto& v = std::get<ParsedVhw>(data);
      if (opt_.speed_log_reference == SpeedLogReference::kGroundOnly) {
        reject(origin, NmeaReject::kExcludedByOptions);
        break;
      }
      if (!v.water_speed_mps) {
        reject(origin, NmeaReject::kMissingField, 5);
        break;
      }
      speed_item(*v.water_speed_mps, std::nullopt, false, true);
      break;
    }
    case NmeaSentenceType::kPashr: {
      const auto& p = std::get<ParsedPashr>(data);
      TimeNs vt = 0;
      if (!virtual_time(p.time_of_day_ns, &vt)) {
        reject(origin, NmeaReject::kOutOfRange, 1);
        break;
      }
      if (s.tag.unix_time_ns) pin_from_tag(*s.tag.unix_time_ns, vt);
      AttitudeSample a;
      a.roll_rad = p.roll_rad;
      a.pitch_rad = p.pitch_rad;
      a.heading_rad = p.heading_rad;
      a.heading_true = p.heading_true;
      a.has_heave = p.heave_m.has_value();
      a.heave_m = p.heave_m.value_or(0.0);
      a.sigma_roll_rad = p.sigma_roll_rad.value_or(-1.0);
      a.sigma_pitch_rad = p.sigma_pitch_rad.value_or(-1.0);
      a.sigma_heading_rad = p.sigma_heading_rad.value_or(-1.0);
      a.gnss_quality = p.gnss_quality.value_or(-1);
      a.ins_status = p.ins_status.value_or(-1);
      Item item;
      item.kind = Kind::kAttitude;
      item.absolute = false;
      item.t = vt;
      item.sample = a;
      item.origins.push_back(std::move(origin));
      emit(std::move(item));
      break;
    }
    case NmeaSentenceType::kCount: break;
  }
}

// ---- whole streams ------------------------------------------------------------------------------------------

std::string read_text_file(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) throw IoError("open", path, errno);
  std::string content;
  char buf[1 << 16];
  while (true) {
    const std::size_t n = std::fread(buf, 1, sizeof buf, f);
    content.append(buf, n);
    if (n < sizeof buf) {
      const bool failed = std::ferror(f) != 0;
      const int err = errno;
      std::fclose(f);
      if (failed) throw IoError("read", path, err);
      break;
    }
  }
  return content;
}

NmeaDecodeResult decode_nmea_text(std::string_view text, const std::string& source,
                                  const NmeaStreamOptions& options) {
  NmeaStreamDecoder d(source, options);
  d.feed_text(text);
  d.finish();
  NmeaDecodeResult r;
  r.samples = d.take_samples();
  r.report = d.report();
  return r;
}

NmeaDecodeResult decode_nmea_file(const std::string& path, const NmeaStreamOptions& options) {
  return decode_nmea_text(read_text_file(path), path, options);
}

}  // namespace shipnav::io
