#include "io/line_reader.hpp"

#include <cerrno>

#include "io/atomic_file.hpp"

namespace shipnav::io {

namespace {
constexpr std::size_t kBlockBytes = 64 * 1024;
}

LineReader::LineReader(const std::string& path) : path_(path), in_(path, std::ios::binary) {
  if (!in_) throw IoError("open for reading", path, errno);
  block_.resize(kBlockBytes);
}

bool LineReader::fill() {
  if (eof_) return false;
  in_.read(block_.data(), static_cast<std::streamsize>(block_.size()));
  const std::streamsize got = in_.gcount();
  if (in_.bad()) throw IoError("read", path_, errno);
  if (got <= 0) {
    eof_ = true;
    return false;
  }
  pos_ = 0;
  end_ = static_cast<std::size_t>(got);
  bytes_ += static_cast<std::uint64_t>(got);
  return true;
}

bool LineReader::next(std::string_view* line) {
  line_.clear();
  bool have_any = false;
  for (;;) {
    if (pos_ >= end_ && !fill()) {
      if (!have_any) return false;  // nothing after the last break
      break;
    }
    if (pending_cr_) {
      pending_cr_ = false;
      if (block_[pos_] == '\n') {
        ++pos_;
        continue;
      }
    }
    std::size_t i = pos_;
    while (i < end_ && block_[i] != '\n' && block_[i] != '\r') ++i;
    line_.append(block_.data() + pos_, i - pos_);
    have_any = true;
    if (i < end_) {
      pending_cr_ = block_[i] == '\r';
      pos_ = i + 1;
      break;
    }
    pos_ = end_;
  }
  ++line_no_;
  *line = line_;
  return true;
}

}  // namespace shipnav::io
