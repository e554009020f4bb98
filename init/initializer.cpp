#include "init/initializer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "init/window_select.hpp"
#include "init/xy_config.hpp"
#include "init/xy_objective.hpp"

namespace shipnav::init {

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

StrategyOutcome run_strategy(const BiasInitializer& s, const StrategyContext& ctx) {
  StrategyOutcome o;
  o.name = s.name();
  o.used_difference = s.needs_difference();
  const auto t0 = Clock::now();
  o.estimate = s.estimate(ctx);
  o.seconds = since(t0);
  o.ok = true;
  if (o.used_difference) {
    // Whatever the strategy says: the TG difference cannot observe accel x / y (METHOD.md section 3).
    o.estimate.observable[static_cast<std::size_t>(Axis::kAccelX)] = false;
    o.estimate.observable[static_cast<std::size_t>(Axis::kAccelY)] = false;
  }
  for (std::size_t a = 0; a < kAxes; ++a) {
    if (!std::isfinite(o.estimate.bias[static_cast<Eigen::Index>(a)])) {
      throw std::invalid_argument("strategy '" + o.name + "' returned a non-finite " + axis_name(a) + " bias");
    }
  }
  return o;
}

}  // namespace

filters::BiasSeed prior_seed(const SeedOptions& seed) {
  filters::BiasSeed p;
  p.gyro_bias_radps = seed.prior_gyro_bias_radps;
  p.accel_bias_mps2 = seed.prior_accel_bias_mps2;
  p.covariance.setZero();
  for (int i = 0; i < 3; ++i) {
    p.covariance(i, i) = seed.prior_gyro_sigma_radps[i] * seed.prior_gyro_sigma_radps[i];
    p.covariance(i + 3, i + 3) = seed.prior_accel_sigma_mps2[i] * seed.prior_accel_sigma_mps2[i];
  }
  return p;
}

filters::BiasSeed to_bias_seed(const BiasEstimate& e, const SeedOptions& seed) {
  filters::BiasSeed s = prior_seed(seed);
  for (int i = 0; i < 6; ++i) {
    if (!e.observable[static_cast<std::size_t>(i)]) continue;
    const double floor = i < 3 ? seed.min_gyro_sigma_radps : seed.min_accel_sigma_mps2;
    const double sigma = std::max(std::isfinite(e.sigma[i]) ? e.sigma[i] : 0.0, floor);
    if (i < 3) {
      s.gyro_bias_radps[i] = e.bias[i];
    } else {
      s.accel_bias_mps2[i - 3] = e.bias[i];
    }
    s.covariance(i, i) = sigma * sigma;
  }
  return s;
}

InitResult run_initialization(const InitConfig& config, const filters::EkfConfig& ekf, const InitWindow& data,
                              const StrategyRegistry& registry, const InitRunOptions& options) {
  const auto t_total = Clock::now();
  config.validate();
  if (const std::string msg = ekf.validate(); !msg.empty()) throw std::invalid_argument("filter: " + msg);
  InitResult res;
  res.strategy = config.strategy;

  // Strategies first: an unknown name or a bad parameter is reported before any data is processed.
  const std::unique_ptr<BiasInitializer> selected =
      registry.create_strategy(config.strategy, StrategyParams(config.params, "init.params"));
  std::vector<std::string> names;
  if (options.compare_all) names = config.compare.empty() ? registry.strategy_names() : config.compare;
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  struct Compared {
    std::string name;
    std::unique_ptr<BiasInitializer> strategy;
    std::string error;
  };
  std::vector<Compared> compared;
  bool need_difference = selected->needs_difference();
  for (const std::string& n : names) {
    Compared c;
    c.name = n;
    try {
      // init.params belong to the selected strategy; the others run with their defaults.
      c.strategy = registry.create_strategy(
          n, n == config.strategy ? StrategyParams(config.params, "init.params") : StrategyParams({}, "init.params"));
      need_difference = need_difference || c.strategy->needs_difference();
    } catch (const std::invalid_argument& e) {
      if (!registry.has_strategy(n)) throw;  // a misspelt init.compare entry is a config error
      c.error = e.what();
    }
    compared.push_back(std::move(c));
  }

  auto t_stage = Clock::now();
  const SelectedWindow sel = select_window(config.window, data);
  res.window_start_ns = sel.window.start_ns;
  res.window_end_ns = sel.window.end_ns;
  res.window_length_s = sel.length_s;
  res.warnings.insert(res.warnings.end(), sel.warnings.begin(), sel.warnings.end());
  res.timings.push_back({"window selection", since(t_stage)});

  const filters::BiasSeed prior = prior_seed(config.seed);
  StrategyContext ctx;
  ctx.window = &sel.window;
  ctx.ekf = &ekf;
  ctx.prior = prior;
  if (need_difference) {
    auto p = std::make_shared<DifferencePipelineResult>(
        run_difference_pipeline(config, ekf, options.navigator, sel.window, prior));
    for (const StageTiming& t : p->timings) res.timings.push_back({"pipeline: " + t.stage, t.seconds});
    res.warnings.insert(res.warnings.end(), p->warnings.begin(), p->warnings.end());
    res.pipeline = p;
    ctx.window = &p->window;
    ctx.difference = &p->series;
  }

  try {
    res.selected = run_strategy(*selected, ctx);
  } catch (const std::exception& e) {
    throw std::invalid_argument("init.strategy '" + config.strategy + "' failed: " + e.what());
  }
  res.timings.push_back({"strategy " + config.strategy, res.selected.seconds});
  if (res.selected.used_difference) res.warnings.push_back(kAccelXyNotObservable);
  for (const std::string& w : res.selected.estimate.warnings) res.warnings.push_back(config.strategy + ": " + w);

  for (Compared& c : compared) {
    StrategyOutcome o;
    o.name = c.name;
    if (c.name == config.strategy) {
      o = res.selected;
    } else if (c.strategy) {
      try {
        o = run_strategy(*c.strategy, ctx);
      } catch (const std::exception& e) {
        o.ok = false;
        o.used_difference = c.strategy->needs_difference();
        o.error = e.what();
      }
      res.timings.push_back({"strategy " + c.name, o.seconds});
    } else {
      o.error = c.error;
    }
    res.compared.push_back(std::move(o));
  }

  res.final_estimate = res.selected.estimate;
  if (!config.xy.method.empty()) {
    t_stage = Clock::now();
    res.xy_method = config.xy.method;
    const std::unique_ptr<XyRefiner> refiner =
        registry.create_refiner(config.xy.method, StrategyParams(config.xy.params, "init.xy"));
    RefineContext rc;
    rc.window = ctx.window;
    rc.ekf = &ekf;
    rc.navigator = options.navigator;
    rc.strategy_estimate = res.selected.estimate;
    res.xy = refiner->refine(rc);
    const XyRefinement& xy = *res.xy;
    if (xy.observable) {
      const int n = xy.refined_z ? 3 : 2;
      for (int i = 0; i < n; ++i) {
        res.final_estimate.bias[3 + i] = xy.accel_bias_mps2[i];
        res.final_estimate.sigma[3 + i] = std::sqrt(std::max(0.0, xy.covariance(i, i)));
        res.final_estimate.observable[static_cast<std::size_t>(3 + i)] = true;
      }
    } else {
      res.warnings.push_back("X/Y refinement (" + config.xy.method + ") kept the prior: " + xy.message);
    }
    res.timings.push_back({"X/Y refinement " + config.xy.method, since(t_stage)});
    for (const std::string& name : options.xy_compare) {
      if (name == config.xy.method) continue;
      t_stage = Clock::now();
      res.xy_compared.emplace_back(
          name, registry.create_refiner(name, StrategyParams(config.xy.params, "init.xy"))->refine(rc));
      res.timings.push_back({"X/Y refinement " + name + " (compared)", since(t_stage)});
    }
    if (options.xy_landscape_points > 0) {
      t_stage = Clock::now();
      const XyRefineConfig xc = xy_config_from_params(StrategyParams(config.xy.params, "init.xy"));
      const XyObjective objective(rc, xc);
      std::vector<const XyRefinement*> paths{&*res.xy};
      for (const auto& c : res.xy_compared) paths.push_back(&c.second);
      Eigen::Vector2d lo, hi;
      xy_landscape_box(paths, {objective.prior_accel_bias().head<2>()}, xc, 0.02, &lo, &hi);
      res.xy_landscape = compute_xy_landscape(objective, lo, hi, options.xy_landscape_points, res.xy->accel_bias_mps2.z());
      res.timings.push_back({"X/Y landscape", since(t_stage)});
    }
  } else if (!options.xy_compare.empty() || options.xy_landscape_points > 0) {
    throw std::invalid_argument("init: an X/Y comparison or landscape needs init.xy.method");
  }
  res.seed = to_bias_seed(res.final_estimate, config.seed);
  res.timings.push_back({"total", since(t_total)});
  return res;
}

}  // namespace shipnav::init
