// The altitude-drift objective of the X/Y refinement: determinism and thread safety, the residual variants, the
// difference-step study that justifies init.xy.diff_step_mps2, the config round trip and the bad inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <thread>
#include <vector>

#include "init/xy_objective.hpp"
#include "init/xy_support.hpp"
#include "tests/init/xy_fixture.hpp"

namespace shipnav::init {
namespace {

using testing::XyCase;


TEST(XyObjective, DeterministicAndThreadSafe) {
  XyCase& c = testing::short_zigzag_case();
  const XyObjective obj(c.context, testing::test_xy_config());
  const Eigen::Vector3d b = c.truth();
  const XyEvaluation a = obj.evaluate(b);
  XyEvaluation t1, t2;
  std::thread th1([&] { t1 = obj.evaluate(b); });
  std::thread th2([&] { t2 = obj.evaluate(b); });
  th1.join();
  th2.join();
  ASSERT_EQ(a.residuals_m.size(), obj.num_residuals());
  EXPECT_EQ(a.residuals_m, t1.residuals_m);  // bit-identical
  EXPECT_EQ(a.residuals_m, t2.residuals_m);
  EXPECT_EQ(a.missing, 0u);
  // evaluate_many (parallel) == sequential.
  XyRefineConfig seq = testing::test_xy_config();
  seq.parallel = false;
  const XyObjective obj_seq(c.context, seq);
  const std::vector<Eigen::Vector3d> cand{b, b + Eigen::Vector3d(0.01, 0, 0), b - Eigen::Vector3d(0, 0.01, 0)};
  const auto par = obj.evaluate_many(cand);
  const auto sq = obj_seq.evaluate_many(cand);
  for (std::size_t i = 0; i < cand.size(); ++i) EXPECT_EQ(par[i].residuals_m, sq[i].residuals_m) << i;
  // Counted: construction run + 1 + 2 threads + 3.
  EXPECT_EQ(obj.evaluations(), 1 + 1 + 2 + 3);
}

TEST(XyObjective, ResidualVariants) {
  XyCase& c = testing::short_zigzag_case();
  const Eigen::Vector3d b = c.truth();
  for (XyResidual v : {XyResidual::kDifference, XyResidual::kInnovation, XyResidual::kIncrement}) {
    XyRefineConfig cfg = testing::test_xy_config();
    cfg.residual = v;
    const XyObjective obj(c.context, cfg);
    const XyEvaluation e = obj.evaluate(b);
    const double rms = std::sqrt(e.mean_square_m2);
    std::printf("[xy] residual %-10s: %zu epochs, RMS at truth %.4f m, frozen biases %d %d, height aiding %d\n",
                to_string(v), obj.num_residuals(), rms, obj.ekf_config().freeze_gyro_bias,
                obj.ekf_config().freeze_accel_bias, obj.ekf_config().gnss.use_height);
    EXPECT_TRUE(obj.ekf_config().freeze_gyro_bias && obj.ekf_config().freeze_accel_bias);
    EXPECT_EQ(obj.ekf_config().gnss.use_height, v == XyResidual::kInnovation);
    EXPECT_EQ(e.missing, 0u);
    // 10 min at 5 Hz: ~3000 epochs after the alignment; increments need a partner 10 s earlier.
    EXPECT_GT(obj.num_residuals(), v == XyResidual::kIncrement ? 2700u : 2800u);
    if (v == XyResidual::kInnovation) {
      // Height-aided innovations at the truth: GNSS vertical noise (5 cm) + the lever-arm / attitude terms.
      EXPECT_LT(rms, 0.15);
    }
    // A wrong bias raises the cost (the objective sees x / y at all on a manoeuvring voyage).
    const XyEvaluation w = obj.evaluate(b + Eigen::Vector3d(0.05, 0.05, 0.0));
    EXPECT_GT(w.cost, e.cost) << to_string(v);
  }
}

TEST(XyObjective, DifferenceStepStudy) {
  // Justifies diff_step_mps2: the central-difference derivative of every residual w.r.t. x, y (and z) for
  // steps 1e-8 .. 1e-2. Round-off of the EKF re-run shows at small steps, truncation (O(h^2)) at large ones.
  XyCase& c = testing::short_zigzag_case();
  const XyObjective obj(c.context, testing::test_xy_config());
  const double steps[] = {1e-8, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2};
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<Eigen::VectorXd> d;
    for (double h : steps) {
      Eigen::Vector3d p = c.truth(), m = c.truth();
      p[axis] += h;
      m[axis] -= h;
      const auto ev = obj.evaluate_many({p, m});
      Eigen::VectorXd g(static_cast<Eigen::Index>(obj.num_residuals()));
      for (Eigen::Index k = 0; k < g.size(); ++k) {
        g[k] = (ev[0].residuals_m[static_cast<std::size_t>(k)] - ev[1].residuals_m[static_cast<std::size_t>(k)]) / (2 * h);
      }
      d.push_back(g);
    }
    const Eigen::VectorXd& ref = d[4];  // h = 1e-4
    for (std::size_t i = 0; i < d.size(); ++i) {
      std::printf("[xy] step %.0e axis %c: |dr/db| %.6g m/(m/s^2), relative change vs 1e-4: %.2e\n", steps[i],
                  "xyz"[axis], d[i].norm(), (d[i] - ref).norm() / ref.norm());
    }
    if (axis < 2) {
      // x / y: a plateau from 1e-5 to 1e-3 (1e-4 relative: the innovations are linear in x / y there, no
      // truncation); 1e-8 is visibly off (round-off amplified by 1/h): the default 1e-4 sits in the plateau.
      EXPECT_LT((d[3] - ref).norm() / ref.norm(), 1e-4) << axis;
      EXPECT_LT((d[5] - ref).norm() / ref.norm(), 1e-4) << axis;
      EXPECT_GT((d[0] - ref).norm() / ref.norm(), 1e-4) << axis;
    } else {
      // z (~270x the x / y response): with the re-runs' gates open (init.xy.rerun_open_gates) linear from
      // 1e-6 to 1e-3 (those steps agree to 1e-6 relative; measured 4e-7), far outside it at 1e-2. With the
      // filter's gates the derivative already moved by 1 % at 1e-4 (gate decisions). The default
      // diff_step_z_mps2 = 1e-6 sits in the plateau.
      for (int i : {3, 4, 5}) EXPECT_LT((d[static_cast<std::size_t>(i)] - d[2]).norm() / d[2].norm(), 1e-5) << i;
      EXPECT_GT((d[6] - d[2]).norm() / d[2].norm(), 1e-3);
    }
  }
}

TEST(XyObjective, CovarianceHelpersAndGuard) {
  // J'J = diag(4, 1) -> inverse diag(0.25, 1); s^2 = 10 / (12 - 2) = 1.
  const Eigen::MatrixXd jtj = Eigen::Vector2d(4.0, 1.0).asDiagonal();
  const XyCovariance c = xy_scaled_covariance(jtj, false, 10.0, 12);
  ASSERT_TRUE(c.ok);
  EXPECT_NEAR(c.residual_variance_m2, 1.0, 1e-15);
  EXPECT_NEAR(c.condition, 4.0, 1e-12);
  EXPECT_NEAR(c.covariance(0, 0), 0.25, 1e-15);
  XyRefineConfig cfg;
  cfg.guard_max_sigma_mps2 = 0.6;  // sigma x 0.5 passes, sigma y 1.0 fails
  XyRefinement out;
  out.accel_bias_mps2 = Eigen::Vector3d(1, 2, 3);
  xy_apply_guard(c, cfg, Eigen::Vector3d(7, 8, 9), out);
  EXPECT_FALSE(out.observable);
  EXPECT_EQ(out.accel_bias_mps2, Eigen::Vector3d(7, 8, 9));
  EXPECT_NE(out.message.find("guard_max_sigma_mps2"), std::string::npos) << out.message;
  // Singular J'J: not observable.
  const XyCovariance s = xy_scaled_covariance(Eigen::Matrix2d::Zero(), false, 1.0, 12);
  EXPECT_FALSE(s.ok);
}

TEST(XyObjective, BadInputsAreNamed) {
  XyCase& c = testing::short_zigzag_case();
  RefineContext ctx = c.context;
  ctx.window = nullptr;
  EXPECT_THROW(XyObjective(ctx, XyRefineConfig{}), std::invalid_argument);
  XyRefineConfig bad;
  bad.grid_step_mps2 = 0.0;
  try {
    XyObjective o(c.context, bad);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("init.xy.grid_step_mps2"), std::string::npos) << e.what();
  }
  // A window too short for the filter to align.
  InitWindow w = c.window;
  w.start_ns = c.voyage.imu.front().t_ns;
  w.end_ns = w.start_ns + from_seconds(2.0);
  ctx = c.context;
  ctx.window = &w;
  EXPECT_THROW(XyObjective(ctx, XyRefineConfig{}), std::invalid_argument);
}

TEST(XyConfig, ParamsRoundTripAndValidation) {
  XyRefineConfig c;
  c.method = XyMethod::kGrid;
  c.joint_z = false;
  c.residual = XyResidual::kIncrement;
  c.lower_mps2 = Eigen::Vector3d(-0.1, -0.2, -0.3);
  c.loss = XyLoss::kCauchy;
  c.loss_scale_m = 0.25;
  c.grid_step_mps2 = 0.005;
  c.threads = 3;
  const XyRefineConfig r = xy_config_from_params(to_params(c));
  EXPECT_EQ(r.method, c.method);
  EXPECT_EQ(r.joint_z, c.joint_z);
  EXPECT_EQ(r.residual, c.residual);
  EXPECT_EQ(r.lower_mps2, c.lower_mps2);
  EXPECT_EQ(r.loss, c.loss);
  EXPECT_EQ(r.loss_scale_m, c.loss_scale_m);
  EXPECT_EQ(r.grid_step_mps2, c.grid_step_mps2);
  EXPECT_EQ(r.threads, c.threads);
  EXPECT_EQ(to_params(c).values().size(), xy_param_keys().size());
  XyRefineConfig b;
  b.lower_mps2.x() = 0.5;
  EXPECT_NE(b.validate().find("init.xy.lower_mps2"), std::string::npos);
  b = XyRefineConfig{};
  b.refine_tolerance_mps2 = 0.1;
  EXPECT_NE(b.validate().find("init.xy.refine_tolerance_mps2"), std::string::npos);
  EXPECT_THROW(xy_config_from_params(StrategyParams({{"lower_mps2", "1,2"}}, "init.xy")), std::invalid_argument);
}

}  // namespace
}  // namespace shipnav::init
