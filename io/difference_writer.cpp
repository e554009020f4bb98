#include "io/difference_writer.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "io/atomic_file.hpp"

namespace shipnav::io {

std::string render_difference_csv(const init::DifferenceSeries& series) {
  std::string out = "t_s,d_gyro_x_radps,d_gyro_y_radps,d_gyro_z_radps,d_accel_x_mps2,d_accel_y_mps2,d_accel_z_mps2\n";
  const std::size_t n = series.size();
  for (std::size_t a = 0; a < init::kAxes; ++a) {
    if (series.diff[a].size() != n) {
      throw std::invalid_argument(fmt::format("difference series: axis {} has {} samples, the time column {}",
                                              init::axis_name(a), series.diff[a].size(), n));
    }
  }
  out.reserve(out.size() + n * 100);
  const TimeNs t0 = n > 0 ? series.t_ns.front() : 0;
  for (std::size_t i = 0; i < n; ++i) {
    out += fmt::format("{:.3f}", static_cast<double>(series.t_ns[i] - t0) * 1e-9);
    for (std::size_t a = 0; a < init::kAxes; ++a) {
      out += fmt::format(",{:.9g}", series.diff[a][i]);
    }
    out += '\n';
  }
  return out;
}

void write_difference_csv(const init::DifferenceSeries& series, const std::string& path) {
  AtomicFileWriter w(path);
  w.write(render_difference_csv(series));
  w.commit();
}

}  // namespace shipnav::io
