#pragma once
/// @file
/// @brief Reading a text file line by line in bounded memory (one 64 KiB block plus the current line), with
/// the same line breaks as the whole-text readers: LF, CR LF and a lone CR each end a line; a final line
/// without a break is still a line.
#include <cstdint>
#include <fstream>
#include <string>
#include <string_view>

namespace shipnav::io {

class LineReader {
 public:
  /// Throws IoError (io/atomic_file.hpp) when the file cannot be opened.
  explicit LineReader(const std::string& path);
  /// The next line without its break, or false at the end of the file. The view is valid until the next call.
  /// Throws IoError on a read error.
  bool next(std::string_view* line);
  /// 1-based number of the line last returned.
  std::uint64_t line_number() const noexcept { return line_no_; }
  const std::string& path() const noexcept { return path_; }
  /// Bytes consumed so far (for progress reporting).
  std::uint64_t bytes_read() const noexcept { return bytes_; }

 private:
  bool fill();
  std::string path_;
  std::ifstream in_;
  std::string block_;
  std::size_t pos_ = 0;
  std::size_t end_ = 0;
  std::string line_;
  bool eof_ = false;
  bool pending_cr_ = false;  ///< the previous line ended with CR: skip one LF that follows
  std::uint64_t line_no_ = 0;
  std::uint64_t bytes_ = 0;
};

}  // namespace shipnav::io
