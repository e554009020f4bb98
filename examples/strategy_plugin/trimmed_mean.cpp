// Example third-party bias strategy for shipnav, built as a MODULE against the C plugin API only
// (plugins/shipnav_plugin_api.h): no shipnav library is linked, so it shows the ABI boundary.
//
// Strategy "trimmed_mean": per axis, the mean of the difference after dropping the lowest and highest
// `trim_fraction` of the samples (default 0.1 each side), a robust compromise between mean and median.
// Sigma: the sample standard deviation of the kept values / sqrt(kept count) (white-noise approximation;
// the built-in strategies use batch means, this example keeps it short). accel x / y are reported as not
// observable, as for every IMU - TG difference estimator.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "plugins/shipnav_plugin_api.h"

#ifndef SHIPNAV_EXAMPLE_REPORTED_API_VERSION
#define SHIPNAV_EXAMPLE_REPORTED_API_VERSION SHIPNAV_PLUGIN_API_VERSION  // a test build overrides it
#endif

namespace {

struct TrimmedMean {
  double trim_fraction = 0.1;
};

void put(char* dst, std::size_t size, const std::string& s) {
  if (dst == nullptr || size == 0) return;
  std::snprintf(dst, size, "%s", s.c_str());
}

int create(const ShipnavParam* params, std::size_t n_params, void** instance, char* message, std::size_t size) {
  try {
    auto* t = new TrimmedMean;
    for (std::size_t i = 0; i < n_params; ++i) {
      const std::string key = params[i].key;
      if (key == "trim_fraction") {
        char* end = nullptr;
        const double v = std::strtod(params[i].value, &end);
        if (end == params[i].value || *end != '\0' || !(v >= 0.0 && v < 0.5)) {
          delete t;
          put(message, size, std::string("trim_fraction: '") + params[i].value + "' must be a number in [0, 0.5)");
          return SHIPNAV_ERROR;
        }
        t->trim_fraction = v;
      } else {
        delete t;
        put(message, size, key + " is not a parameter of trimmed_mean (known: trim_fraction)");
        return SHIPNAV_ERROR;
      }
    }
    *instance = t;
    return SHIPNAV_OK;
  } catch (...) {  // nothing may cross the C boundary
    put(message, size, "trimmed_mean: out of memory");
    return SHIPNAV_ERROR;
  }
}

void destroy(void* instance) { delete static_cast<TrimmedMean*>(instance); }

int estimate(const void* instance, const ShipnavDifferenceSeries* s, ShipnavBiasResult* r) {
  try {
    const auto* t = static_cast<const TrimmedMean*>(instance);
    if (s->n == 0) {
      put(r->message, sizeof r->message, "empty difference series");
      return SHIPNAV_ERROR;
    }
    const auto drop = static_cast<std::size_t>(std::floor(t->trim_fraction * static_cast<double>(s->n)));
    if (2 * drop >= s->n) {
      put(r->message, sizeof r->message, "too few samples for the trim fraction");
      return SHIPNAV_ERROR;
    }
    std::vector<double> v;
    for (int a = 0; a < SHIPNAV_AXES; ++a) {
      v.assign(s->diff[a], s->diff[a] + s->n);
      std::sort(v.begin(), v.end());
      const std::size_t m = s->n - 2 * drop;
      double sum = 0.0;
      for (std::size_t i = drop; i < drop + m; ++i) sum += v[i];
      const double mean = sum / static_cast<double>(m);
      double ss = 0.0;
      for (std::size_t i = drop; i < drop + m; ++i) ss += (v[i] - mean) * (v[i] - mean);
      r->bias[a] = mean;
      r->sigma[a] = m > 1 ? std::sqrt(ss / static_cast<double>(m - 1) / static_cast<double>(m)) : 0.0;
    }
    r->observable[3] = 0;
    r->observable[4] = 0;
    put(r->message, sizeof r->message, "accel_x / accel_y are not observable from the TG difference");
    return SHIPNAV_OK;
  } catch (...) {
    put(r->message, sizeof r->message, "trimmed_mean: out of memory");
    return SHIPNAV_ERROR;
  }
}

const ShipnavStrategyVtable kTrimmedMean = {
    sizeof(ShipnavStrategyVtable), "trimmed_mean",
    "example plugin: mean of the difference without the lowest / highest trim_fraction of samples",
    &create, &destroy, &estimate};

}  // namespace

extern "C" {

__attribute__((visibility("default"))) int shipnav_plugin_api_version(void) {
  return SHIPNAV_EXAMPLE_REPORTED_API_VERSION;
}

__attribute__((visibility("default"))) int shipnav_plugin_register(int api_version, const ShipnavRegistrar* reg) {
  if (api_version != SHIPNAV_PLUGIN_API_VERSION) return SHIPNAV_ERROR_VERSION;
  char message[SHIPNAV_MESSAGE_SIZE] = {0};
  return reg->add_strategy(reg->host, &kTrimmedMean, message, sizeof message);
}

}  // extern "C"
