// Speed-made-good of a terrain unit (docs/MODEL.md S3-S6).

#include "terramob/products/speed_made_good.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "support/bundled_data.hpp"
#include "terramob/core/error.hpp"
#include "terramob/io/terrain_db_reader.hpp"
#include "terramob/io/vehicle_reader.hpp"
#include "terramob/products/aerodynamic_drag.hpp"
#include "terramob/products/go_nogo.hpp"
#include "terramob/products/operating_point.hpp"

namespace terramob {
namespace {

using ::testing::HasSubstr;

const std::string kSource = TERRAMOB_SOURCE_DIR;

VehicleParams FedAlpha() { return ReadVehicleFile(kSource + "/vehicles/fed_alpha.ini"); }
const TerrainDatabase& Db() { return testing::BundledTerrainDb(); }

const std::vector<std::string>& kKrcSoils = testing::KrcSoilIds();

// Relative tolerance of speeds from the operating point (g to 1e-6 W).
constexpr double kSpeedRelTol = 1e-6;

double Alpha(double slope_pct) { return std::atan(slope_pct / 100.0); }

TEST(SpeedMadeGood, ConstantPowerOnAHardSurfaceSolvesTheClosedForm) {
  // F_av = P / v_t, no drag: P (1 - i) = W (sin a + f_rr cos a) v with the
  // T6 slip law mu W cos a (1 - exp(-i / i0)) = W (sin a + f_rr cos a).
  VehicleParams v = FedAlpha();
  const double power = 100e3, mu = 0.95, i0 = 0.05, f_rr = 0.015, w = v.weight_N;
  const std::vector<double> slopes = {0.0, 5.0, 10.0, 20.0, 35.0};
  // Table nodes at the operating forces of the slopes tested (so that the
  // linear interpolation adds nothing there) and about them.
  std::vector<double> speeds = {0.5, 100.0};
  for (double s : slopes) {
    const double f = w * (std::sin(Alpha(s)) + f_rr * std::cos(Alpha(s)));
    speeds.push_back(power / f);
    speeds.push_back(0.9 * power / f);
    speeds.push_back(1.1 * power / f);
  }
  std::sort(speeds.begin(), speeds.end());
  PowertrainParams p;
  for (double vt : speeds) {
    p.table_speed_m_per_s.push_back(vt);
    p.table_force_N.push_back(power / vt);
  }
  v.powertrain = p;
  const SpeedVehicle sv(v);
  const VehicleModel model(v, Db().Find("krc_asphalt"));
  for (double s : slopes) {
    const double a = Alpha(s);
    const double need = std::tan(a) + f_rr;
    const double slip = -i0 * std::log(1.0 - need / mu);
    const double expected = power * (1.0 - slip) / (w * (std::sin(a) + f_rr * std::cos(a)));
    const SpeedResult r = ComputeSpeedMadeGood(model, sv, s);
    EXPECT_FALSE(r.nogo) << s;
    EXPECT_EQ(r.limited_by, SpeedLimit::kPowertrain) << s;
    EXPECT_NEAR(r.slip, slip, 1e-7) << s;
    // F_req is met to kOperatingPointTol W: that relative error in the speed.
    const double tol = 2.0 * kOperatingPointTol * w / (w * (std::sin(a) + f_rr * std::cos(a)));
    EXPECT_NEAR(r.speed_m_per_s, expected, tol * expected) << s;
    EXPECT_NEAR(r.wheel_power_W, power, tol * power) << s;
  }
}

TEST(SpeedMadeGood, NonIncreasingUphillAndZeroExactlyWhereNoGoOnEachKrcSoil) {
  const VehicleParams v = FedAlpha();
  const SpeedVehicle sv(v);
  for (const std::string& soil : kKrcSoils) {
    const VehicleModel model(v, Db().Find(soil));
    const SlopeHoldLevel level = SolveGoNoGoLevel(model);
    double previous = std::numeric_limits<double>::infinity();
    bool seen_nogo = false;
    for (double s = 0.0; s <= 60.0; s += 2.5) {
      const SpeedResult r = ComputeSpeedMadeGood(model, sv, s);
      const GoNoGoResult g = EvaluateGoNoGo(model, level, s);
      EXPECT_LE(r.speed_m_per_s, previous * (1.0 + kSpeedRelTol)) << soil << " " << s;
      previous = r.speed_m_per_s;
      // 0 exactly when NoGo; NoGo by traction exactly where gonogo's
      // equilibrium verdict is NOGO (the powertrain and braking verdicts do
      // not arise uphill for the FED-Alpha).
      EXPECT_EQ(r.speed_m_per_s > 0.0, !r.nogo) << soil << " " << s;
      EXPECT_EQ(r.nogo, !g.go_equilibrium) << soil << " " << s;
      if (r.nogo) {
        EXPECT_STREQ(ToString(r.limited_by), g.reason) << soil << " " << s;
      }
      if (seen_nogo) {
        EXPECT_TRUE(r.nogo) << soil << " " << s;
      }
      seen_nogo = seen_nogo || r.nogo;
    }
  }
}

TEST(SpeedMadeGood, LimitedByMaxSpeedOrPowertrainOnAsphaltAndByTractionNearTheGradeability) {
  const VehicleParams v = FedAlpha();
  const SpeedVehicle sv(v);
  const VehicleModel model(v, Db().Find("krc_asphalt"));
  const SpeedResult flat = ComputeSpeedMadeGood(model, sv, 0.0);
  EXPECT_TRUE(flat.limited_by == SpeedLimit::kMaxSpeed ||
              flat.limited_by == SpeedLimit::kPowertrain);
  EXPECT_EQ(ComputeSpeedMadeGood(model, sv, 10.0).limited_by, SpeedLimit::kPowertrain);
  // Near the gradeability on a KRC soil the traction reserve at the slip
  // limit is the drag of a slow speed: traction binds.
  const VehicleModel soil(v, Db().Find("krc_cgs_dry_2018_06_05"));
  double go = 0.0, nogo = 100.0;
  while (nogo - go > 1e-7) {
    const double mid = 0.5 * (go + nogo);
    (ComputeSpeedMadeGood(soil, sv, mid).nogo ? nogo : go) = mid;
  }
  // The edge is gonogo's equilibrium gradeability.
  const SlopeHoldLevel level = SolveGoNoGoLevel(soil);
  EXPECT_TRUE(EvaluateGoNoGo(soil, level, go - 1e-4).go_equilibrium);
  EXPECT_FALSE(EvaluateGoNoGo(soil, level, nogo + 1e-4).go_equilibrium);
  const SpeedResult near = ComputeSpeedMadeGood(soil, sv, go);
  EXPECT_FALSE(near.nogo);
  EXPECT_EQ(near.limited_by, SpeedLimit::kTraction);
  EXPECT_GT(near.speed_m_per_s, 0.0);
  EXPECT_NEAR(near.slip, kGoNoGoSlip, 1e-3);
  EXPECT_EQ(ComputeSpeedMadeGood(soil, sv, go - 5.0).limited_by, SpeedLimit::kPowertrain);
  const SpeedResult beyond = ComputeSpeedMadeGood(soil, sv, nogo);
  EXPECT_TRUE(beyond.nogo);
  EXPECT_EQ(beyond.speed_m_per_s, 0.0);
  EXPECT_EQ(beyond.limited_by, SpeedLimit::kTraction);
}

TEST(SpeedMadeGood, DownhillBeyondTheBrakingTractionIsNoGoBraking) {
  // Hard surface, wheels at the skid limit: braking force
  // mu W cos a (1 - exp(-1 / i0)) + f_rr W cos a against W sin|a|:
  // NoGo when tan|a| > mu (1 - exp(-1/i0)) + f_rr.
  const VehicleParams v = FedAlpha();
  const SpeedVehicle sv(v);
  const VehicleModel model(v, Db().Find("krc_gravel"));
  const double limit_pct = 100.0 * (0.37 * (1.0 - std::exp(-1.0 / 0.05)) + 0.015);
  const SpeedResult holds = ComputeSpeedMadeGood(model, sv, -(limit_pct - 0.01));
  EXPECT_FALSE(holds.nogo);
  EXPECT_LT(holds.slip, 0.0);
  EXPECT_LT(holds.wheel_force_N, 0.0);
  EXPECT_GT(holds.speed_m_per_s, 0.0);
  const SpeedResult slides = ComputeSpeedMadeGood(model, sv, -(limit_pct + 0.01));
  EXPECT_TRUE(slides.nogo);
  EXPECT_EQ(slides.limited_by, SpeedLimit::kBraking);
  EXPECT_EQ(slides.speed_m_per_s, 0.0);
  EXPECT_EQ(ComputeSpeedMadeGood(model, sv, limit_pct + 0.01, TravelDirection::kDown).limited_by,
            SpeedLimit::kBraking);
}

TEST(SpeedMadeGood, RideAndUnitLimitsBindWhenLower) {
  VehicleParams v = FedAlpha();
  v.ride = RideParams{{0.01, 0.05}, {80.0 / 3.6, 20.0 / 3.6}};
  const SpeedVehicle sv(v);
  const VehicleModel model(v, Db().Find("krc_cgs_dry_2018_06_05"));
  const SpeedResult free = ComputeSpeedMadeGood(model, sv, 5.0);
  ASSERT_FALSE(free.nogo);
  // Ride at 3 cm RMS: 50 km/h by interpolation, below the free speed?
  const UnitSpeedLimits rough = sv.Limits(0.03, std::nullopt);
  EXPECT_NEAR(rough.ride_speed_m_per_s, 50.0 / 3.6, 1e-12);
  EXPECT_NEAR(sv.Limits(0.2, std::nullopt).ride_speed_m_per_s, 20.0 / 3.6, 1e-12);  // flat beyond
  const double lower = 0.5 * free.speed_m_per_s;
  const SpeedResult ride = ComputeSpeedMadeGood(model, sv, 5.0, UnitSpeedLimits{lower, 1e9});
  EXPECT_EQ(ride.speed_m_per_s, lower);
  EXPECT_EQ(ride.limited_by, SpeedLimit::kRide);
  const SpeedResult unit =
      ComputeSpeedMadeGood(model, sv, 5.0, UnitSpeedLimits{lower, 0.8 * lower});
  EXPECT_EQ(unit.speed_m_per_s, 0.8 * lower);
  EXPECT_EQ(unit.limited_by, SpeedLimit::kUnitLimit);
  // A limit above the free speed does not bind.
  const SpeedResult high =
      ComputeSpeedMadeGood(model, sv, 5.0, UnitSpeedLimits{2 * free.speed_m_per_s, 1e9});
  EXPECT_NEAR(high.speed_m_per_s, free.speed_m_per_s, kSpeedRelTol * free.speed_m_per_s);
  EXPECT_EQ(high.limited_by, free.limited_by);
}

TEST(SpeedMadeGood, BothWaysIsTheHarmonicMeanBetweenUpAndDown) {
  const VehicleParams v = FedAlpha();
  const SpeedVehicle sv(v);
  for (const char* soil : {"krc_cgs_dry_2018_06_05", "krc_asphalt", "krc_fgs_wet_2018_06_29"}) {
    const VehicleModel model(v, Db().Find(soil));
    for (double s : {0.0, 8.0, 20.0, 35.0}) {
      const SpeedResult up = ComputeSpeedMadeGood(model, sv, s, TravelDirection::kUp);
      const SpeedResult down = ComputeSpeedMadeGood(model, sv, s, TravelDirection::kDown);
      const SpeedResult both = ComputeSpeedMadeGood(model, sv, s, TravelDirection::kBoth);
      const double a = up.speed_m_per_s, b = down.speed_m_per_s;
      if (a > 0.0 && b > 0.0) {
        EXPECT_NEAR(both.speed_m_per_s, 2.0 * a * b / (a + b), 1e-12 * (a + b)) << soil << s;
      } else {
        EXPECT_EQ(both.speed_m_per_s, 0.0) << soil << s;
        EXPECT_TRUE(both.nogo) << soil << s;
      }
      EXPECT_LE(std::min(a, b), both.speed_m_per_s * (1 + 1e-12)) << soil << s;
      EXPECT_LE(both.speed_m_per_s, std::max(a, b) * (1 + 1e-12)) << soil << s;
      EXPECT_EQ(both.limited_by,
                (up.nogo || (!down.nogo && a <= b)) ? up.limited_by : down.limited_by);
    }
  }
}

TEST(SpeedMadeGood, WithDragTheSpeedIsTheFixedPointOfTheEnvelope) {
  // Powertrain-limited with drag: at v_smg the envelope at v_t gives F_req.
  const VehicleParams v = FedAlpha();
  ASSERT_GT(v.powertrain->drag_area_m2, 0.0);
  const SpeedVehicle sv(v);
  const VehicleModel model(v, Db().Find("krc_fgs_dry_2018_06_29"));
  const SpeedResult r = ComputeSpeedMadeGood(model, sv, 15.0);
  ASSERT_EQ(r.limited_by, SpeedLimit::kPowertrain);
  const OperatingPoint op =
      SolveOperatingPoint(model, Alpha(15.0), AerodynamicDrag_N(2.28, r.speed_m_per_s),
                          v.powertrain->drag_height_m, kGoNoGoSlip);
  ASSERT_TRUE(op.ok());
  EXPECT_NEAR(op.slip, r.slip, 1e-6);
  const double vt = r.speed_m_per_s / (1.0 - op.slip);
  // To the operating-point tolerance (a cold solve here, a warm one there).
  EXPECT_GE(sv.envelope().Force(vt), op.wheel_force_N - 2 * kOperatingPointTol * v.weight_N);
  // A little faster is not feasible.
  const double faster = r.speed_m_per_s + 10 * kSpeedTol;
  const OperatingPoint op2 =
      SolveOperatingPoint(model, Alpha(15.0), AerodynamicDrag_N(2.28, faster),
                          v.powertrain->drag_height_m, kGoNoGoSlip);
  EXPECT_LT(sv.envelope().Force(faster / (1.0 - op2.slip)), op2.wheel_force_N);
  // Without drag the same unit is faster.
  VehicleParams no_drag = v;
  no_drag.powertrain->drag_area_m2 = 0.0;
  const SpeedResult still = ComputeSpeedMadeGood(
      VehicleModel(no_drag, Db().Find("krc_fgs_dry_2018_06_29")), SpeedVehicle(no_drag), 15.0);
  EXPECT_GT(still.speed_m_per_s, r.speed_m_per_s);
}

// T(v) of speed_made_good.hpp from a cold operating point at ground speed v:
// v is feasible exactly when v <= T(v).
double TopGroundSpeedAt(const VehicleModel& model, const SpeedVehicle& sv, double slope_pct,
                        double v) {
  const OperatingPoint op =
      SolveOperatingPoint(model, Alpha(slope_pct), AerodynamicDrag_N(sv.drag_area_m2(), v),
                          sv.drag_height_m(), kGoNoGoSlip);
  if (!op.ok()) return 0.0;
  const double wheel_speed = sv.envelope().TopSpeedFor(op.wheel_force_N);
  return wheel_speed < 0.0 ? 0.0 : (1.0 - op.slip) * wheel_speed;
}

TEST(SpeedMadeGood, TheSpeedIsFeasibleAndTwoTolerancesFasterIsNotOnEveryKrcSoil) {
  // The search ends within kSpeedTol below the largest feasible speed v^,
  // whatever ends it (the envelope, the traction edge of the drag, a gear):
  // v_smg itself is feasible, v_smg + 2 kSpeedTol is not (uphill and
  // downhill, powertrain- and traction-limited units; one tolerance of the
  // operating point's own rounding is allowed in the comparisons).
  const VehicleParams v = FedAlpha();
  const SpeedVehicle sv(v);
  // The walking-speed start at the default tolerance and at the loosest
  // accepted (MODEL.md S5, "The walking-speed point as a start").
  SpeedOptions loosest;
  loosest.start_tolerance = kMaxWalkingStartTol;
  int powertrain = 0, traction = 0;
  for (const std::string& soil : kKrcSoils) {
    const VehicleModel model(v, Db().Find(soil));
    for (double s = -30.0; s <= 60.0; s += 7.5) {
      for (const SpeedOptions& options : {SpeedOptions{}, loosest}) {
        const SpeedResult r = ComputeSpeedMadeGood(model, sv, s, {}, options);
        if (r.nogo || r.limited_by == SpeedLimit::kMaxSpeed) continue;
        powertrain += r.limited_by == SpeedLimit::kPowertrain;
        traction += r.limited_by == SpeedLimit::kTraction;
        const double slack = 1e-6 * r.speed_m_per_s;
        EXPECT_LE(r.speed_m_per_s, TopGroundSpeedAt(model, sv, s, r.speed_m_per_s) + slack)
            << soil << " " << s;
        const double faster = r.speed_m_per_s + 2.0 * kSpeedTol;
        EXPECT_GT(faster, TopGroundSpeedAt(model, sv, s, faster) + slack) << soil << " " << s;
      }
    }
  }
  EXPECT_GT(powertrain, 40);
  // Traction-limited units lie within about 0.01 % of the gradeability:
  // the steepest GO slope of a soil has one.
  const VehicleModel model(v, Db().Find("krc_fgs_wet_2018_06_05"));
  double go = 0.0, nogo = 100.0;
  while (nogo - go > 1e-7) {
    const double mid = 0.5 * (go + nogo);
    (ComputeSpeedMadeGood(model, sv, mid).nogo ? nogo : go) = mid;
  }
  const SpeedResult edge = ComputeSpeedMadeGood(model, sv, go);
  ASSERT_EQ(edge.limited_by, SpeedLimit::kTraction);
  EXPECT_LE(edge.speed_m_per_s, TopGroundSpeedAt(model, sv, go, edge.speed_m_per_s));
  // Beyond the drag that the operating point's tolerance hides (g to
  // kOperatingPointTol W) no slip carries the drag.
  const double hidden =
      4.0 * kOperatingPointTol * v.weight_N / (kAirDensity_kg_per_m3 * sv.drag_area_m2());
  const double beyond =
      std::sqrt(edge.speed_m_per_s * edge.speed_m_per_s + hidden) + 2.0 * kSpeedTol;
  EXPECT_EQ(TopGroundSpeedAt(model, sv, go, beyond), 0.0);
  EXPECT_LT(edge.solves, 40);
}

// The shared Go/NoGo state's wheels warm-start the walking-speed point's
// first solve (MODEL.md S5, "The walking-speed point as a start"): against
// the same state without its wheels (a cold first solve), less wheel work
// for the same speeds.
TEST(SpeedMadeGood, TheSharedStatesWheelsWarmStartTheWalkingSpeedPoint) {
  const VehicleParams v = FedAlpha();
  const SpeedVehicle sv(v);
  long work_warm = 0, work_cold = 0;
  int cases = 0;
  for (const std::string& soil : kKrcSoils) {
    const VehicleModel model(v, Db().Find(soil));
    const SlopeHoldLevel level = SolveGoNoGoLevel(model);
    for (double s = -20.0; s <= 40.0; s += 10.0) {
      VehicleState slope;
      EvaluateGoNoGo(model, level, s, &slope);
      if (slope.status != VehicleStatus::kOk || slope.drawbar_N < 0.0) continue;
      VehicleState without_wheels = slope;
      without_wheels.axles.clear();
      const SpeedResult warm = ComputeSpeedMadeGood(model, sv, s, {}, {}, &slope);
      const SpeedResult cold = ComputeSpeedMadeGood(model, sv, s, {}, {}, &without_wheels);
      EXPECT_EQ(warm.limited_by, cold.limited_by) << soil << " " << s;
      EXPECT_NEAR(warm.speed_m_per_s, cold.speed_m_per_s, kSpeedTol) << soil << " " << s;
      EXPECT_GT(warm.wheel_work, 0) << soil << " " << s;
      work_warm += warm.wheel_work;
      work_cold += cold.wheel_work;
      ++cases;
    }
  }
  EXPECT_GT(cases, 20);
  EXPECT_LT(work_warm, work_cold) << work_warm << " vs " << work_cold;
}

TEST(SpeedMadeGood, SharingTheGoNoGoStateGivesTheSameSpeedWithFewerSolves) {
  const VehicleParams v = FedAlpha();
  const SpeedVehicle sv(v);
  int nogo_free = 0, fewer = 0, solves_shared = 0, solves_alone = 0;
  for (const std::string& soil : kKrcSoils) {
    const VehicleModel model(v, Db().Find(soil));
    const SlopeHoldLevel level = SolveGoNoGoLevel(model);
    for (double s = -20.0; s <= 60.0; s += 5.0) {
      VehicleState slope;
      const GoNoGoResult g = EvaluateGoNoGo(model, level, s, &slope);
      const SpeedResult alone = ComputeSpeedMadeGood(model, sv, s);
      const SpeedResult shared = ComputeSpeedMadeGood(model, sv, s, {}, {}, &slope);
      EXPECT_EQ(shared.nogo, alone.nogo) << soil << " " << s;
      EXPECT_EQ(shared.limited_by, alone.limited_by) << soil << " " << s;
      EXPECT_NEAR(shared.speed_m_per_s, alone.speed_m_per_s, kSpeedTol) << soil << " " << s;
      fewer += shared.solves < alone.solves;
      solves_shared += shared.solves;
      solves_alone += alone.solves;
      if (!g.go_equilibrium) {
        // The traction NoGo is the Go/NoGo verdict itself: no solve.
        EXPECT_EQ(shared.solves, 0) << soil << " " << s;
        EXPECT_EQ(shared.slip, kGoNoGoSlip);
        ++nogo_free;
      }
    }
    // A state of another slope or slip is not used: the result is the plain one.
    VehicleState other;
    EvaluateGoNoGo(model, level, 12.0, &other);
    const SpeedResult plain = ComputeSpeedMadeGood(model, sv, 10.0);
    const SpeedResult ignored = ComputeSpeedMadeGood(model, sv, 10.0, {}, {}, &other);
    EXPECT_EQ(ignored.speed_m_per_s, plain.speed_m_per_s);
    EXPECT_EQ(ignored.solves, plain.solves);
    SpeedOptions other_slip;
    other_slip.slip_limit = 0.8;
    EvaluateGoNoGo(model, level, 10.0, &other);
    EXPECT_EQ(ComputeSpeedMadeGood(model, sv, 10.0, {}, other_slip, &other).speed_m_per_s,
              ComputeSpeedMadeGood(model, sv, 10.0, {}, other_slip).speed_m_per_s);
  }
  EXPECT_GT(nogo_free, 10);
  EXPECT_GT(fewer, 50);
  EXPECT_LT(solves_shared, 0.95 * solves_alone);
}

// MODEL.md S5, "The walking-speed point as a start": with drag the
// walking-speed point is solved to SpeedOptions::start_tolerance. Against
// the full tolerance: the same verdicts and limits, speeds within kSpeedTol,
// fewer solves in all (this fails if the start is solved to the full
// tolerance again).
TEST(SpeedMadeGood, TheWalkingSpeedStartTakesFewerSolvesForTheSameSpeeds) {
  const VehicleParams v = FedAlpha();
  const SpeedVehicle sv(v);
  SpeedOptions full;
  full.start_tolerance = kOperatingPointTol;
  int solves_full = 0, solves_start = 0, moving = 0;
  for (const std::string& soil : kKrcSoils) {
    const VehicleModel model(v, Db().Find(soil));
    for (double s = -20.0; s <= 60.0; s += 10.0) {
      const SpeedResult a = ComputeSpeedMadeGood(model, sv, s, {}, full);
      const SpeedResult b = ComputeSpeedMadeGood(model, sv, s);
      EXPECT_EQ(b.nogo, a.nogo) << soil << " " << s;
      EXPECT_EQ(b.limited_by, a.limited_by) << soil << " " << s;
      EXPECT_NEAR(b.speed_m_per_s, a.speed_m_per_s, kSpeedTol) << soil << " " << s;
      solves_full += a.solves;
      solves_start += b.solves;
      moving += !a.nogo;
    }
  }
  EXPECT_GT(moving, 30);
  EXPECT_LT(solves_start, 0.95 * solves_full);
}

// SolveOperatingPoint's tolerance: the point found meets it (the pull left
// over at its slip, solved again, is within tolerance W) in fewer solves
// than the full tolerance takes, with the same status.
TEST(OperatingPoint, ALooserToleranceIsMetWithFewerSolves) {
  const VehicleParams v = FedAlpha();
  const SpeedVehicle sv(v);
  int solves_full = 0, solves_loose = 0;
  for (const std::string& soil : kKrcSoils) {
    const VehicleModel model(v, Db().Find(soil));
    for (double s : {0.0, 10.0, 20.0}) {
      const OperatingPoint full =
          SolveOperatingPoint(model, Alpha(s), 0.0, sv.drag_height_m(), kGoNoGoSlip);
      const OperatingPoint loose =
          SolveOperatingPoint(model, Alpha(s), 0.0, sv.drag_height_m(), kGoNoGoSlip, nullptr,
                              nullptr, nullptr, kWalkingStartTol);
      ASSERT_EQ(loose.status, full.status) << soil << " " << s;
      if (!full.ok()) continue;
      // Solved again from another start: the pull left over moves only by
      // g's own round-off (about 1e-3 N), far inside 1e-5 W.
      VehicleState state;
      model.SolveWithPathForce(loose.slip, Alpha(s), 0.0, sv.drag_height_m(), &state);
      EXPECT_LE(std::fabs(state.drawbar_N), kWalkingStartTol * v.weight_N) << soil << " " << s;
      solves_full += full.solves;
      solves_loose += loose.solves;
    }
  }
  EXPECT_LT(solves_loose, solves_full);
}

// A soil of the wide design (tests/data/ranges_wide.csv) from a points row
// in file units: kN/m^(n+1), kN/m^(n+2), kN/m^3, kN/m^4, kPa, deg, cm.
TerrainParams WideDesignSoil(const char* id, double n, double kc, double kphi, double k0, double Au,
                             double c_kPa, double phi_deg, double K_cm) {
  TerrainParams t;
  t.id = id;
  t.n = n;
  t.kc = kc * 1e3;
  t.kphi = kphi * 1e3;
  t.k0 = k0 * 1e3;
  t.Au = Au * 1e3;
  t.cohesion_Pa = c_kPa * 1e3;
  t.friction_angle_rad = phi_deg * std::acos(-1.0) / 180.0;
  t.shear_modulus_K_m = K_cm * 1e-2;
  return t;
}

// The traction verdict does not move with the tolerance: just beyond the
// slope where the walking-speed point runs out of traction on CGS dry, with
// g(limit) between -1e-3 W and -1e-8 W, a point solved to 1e-3 W is still
// traction-limited.
TEST(OperatingPoint, TheTractionVerdictKeepsTheFullTolerance) {
  const VehicleParams v = FedAlpha();
  const SpeedVehicle sv(v);
  const VehicleModel model(v, Db().Find("krc_cgs_dry_2018_06_05"));
  const double h_a = sv.drag_height_m();
  auto traction = [&](double slope_pct, double tolerance) {
    return SolveOperatingPoint(model, Alpha(slope_pct), 0.0, h_a, kGoNoGoSlip, nullptr, nullptr,
                               nullptr, tolerance)
               .status == OperatingPointStatus::kTraction;
  };
  double ok = 20.0, limited = 60.0;
  ASSERT_FALSE(traction(ok, kOperatingPointTol));
  ASSERT_TRUE(traction(limited, kOperatingPointTol));
  while (limited - ok > 1e-9) {
    const double mid = 0.5 * (ok + limited);
    (traction(mid, kOperatingPointTol) ? limited : ok) = mid;
  }
  VehicleState at_limit;
  model.SolveWithPathForce(kGoNoGoSlip, Alpha(limited), 0.0, h_a, &at_limit);
  ASSERT_LT(at_limit.drawbar_N, -kOperatingPointTol * v.weight_N);
  ASSERT_GT(at_limit.drawbar_N, -kMaxWalkingStartTol * v.weight_N);
  EXPECT_TRUE(traction(limited, kMaxWalkingStartTol));
  EXPECT_FALSE(traction(ok, kMaxWalkingStartTol));
}

// The braking side of the bracket steps down from zero slip (-0.05, -0.15,
// ... to the skid limit) instead of jumping to the skid limit: on this
// terrain (point 598 of the 20,000-point wide Sobol design of
// scripts/compare-outputs.sh, 25 % uphill, where the zero-slip thrust
// exceeds the grade) the vehicle is immobilised at the skid limit but
// drives itself at a slightly negative slip, and Go/NoGo says GO; jumping
// to the skid made the walking-speed point, and so the speed, NoGo
// immobilised (858 points of that design, with the halving below).
TEST(OperatingPoint, TheBrakingBracketStepsDownFromZeroSlip) {
  const TerrainParams t = WideDesignSoil("wide_598", 0.9033285875980575, 16.65055816924357,
                                         260.9372489205785, 76567.30401084574, 227226.8550797006,
                                         1.041375173990668, 39.58361037435449, 0.5876142266165924);
  const VehicleParams v = FedAlpha();
  const SpeedVehicle sv(v);
  const VehicleModel model(v, t);
  const double slope_pct = 25.138862232864014;
  const double alpha = Alpha(slope_pct), h_a = sv.drag_height_m();
  VehicleState skid;
  model.SolveWithPathForce(kSkidSlip, alpha, 0.0, h_a, &skid);
  ASSERT_NE(skid.status, VehicleStatus::kOk);  // what the jump to the skid limit met
  VehicleState at;                             // the state of the last solve: the root's
  const OperatingPoint op = SolveOperatingPoint(model, alpha, 0.0, h_a, kGoNoGoSlip, &at);
  ASSERT_TRUE(op.ok());
  EXPECT_LT(op.slip, 0.0);
  EXPECT_GT(op.slip, -0.15);
  EXPECT_EQ(at.slip, op.slip);
  EXPECT_LE(std::fabs(at.drawbar_N), kOperatingPointTol * v.weight_N);
  const GoNoGoResult go = EvaluateGoNoGo(model, slope_pct, kGoNoGoSlip);
  EXPECT_TRUE(go.go_equilibrium);
  const SpeedResult r = ComputeSpeedMadeGood(model, sv, slope_pct);
  EXPECT_FALSE(r.nogo);
  EXPECT_EQ(r.limited_by, SpeedLimit::kPowertrain);
}

// When a braking step lands where the vehicle is not mobile, the step is
// halved toward the last mobile state for a mobile one with g <= 0. On this
// terrain (point 296 of the same design, 6.2 % downhill) the state at
// -0.15 is immobilised but the root, near -0.11, is mobile; Go/NoGo says GO.
TEST(OperatingPoint, TheBrakingBracketHalvesTowardAMobileStateBelowTheRoot) {
  const TerrainParams t = WideDesignSoil("wide_296", 1.0902403562047955, 26.602738603137144,
                                         249.67189588236755, 8734.991868174857, 109339.60531036022,
                                         1.18341462179816, 29.1823637613976, 0.3783022347944699);
  const VehicleParams v = FedAlpha();
  const SpeedVehicle sv(v);
  const VehicleModel model(v, t);
  const double slope_pct = -6.235412152419769;
  const double alpha = Alpha(slope_pct), h_a = sv.drag_height_m();
  VehicleState second_step;
  model.SolveWithPathForce(-0.15, alpha, 0.0, h_a, &second_step);
  ASSERT_NE(second_step.status, VehicleStatus::kOk);
  VehicleState at;  // the state of the last solve: the root's
  const OperatingPoint op = SolveOperatingPoint(model, alpha, 0.0, h_a, kGoNoGoSlip, &at);
  ASSERT_TRUE(op.ok());
  EXPECT_EQ(op.vehicle_status, VehicleStatus::kOk);
  EXPECT_LT(op.slip, -0.05);
  EXPECT_GT(op.slip, -0.15);
  EXPECT_EQ(at.status, VehicleStatus::kOk);
  EXPECT_LE(std::fabs(at.drawbar_N), kOperatingPointTol * v.weight_N);
  EXPECT_TRUE(EvaluateGoNoGo(model, slope_pct, kGoNoGoSlip).go_equilibrium);
  EXPECT_FALSE(ComputeSpeedMadeGood(model, sv, slope_pct).nogo);
}

// A warm operating point whose secant steps find no bracket (here: no
// dg/di from the nearby point; in a search, g's own round-off near the
// root, about 1e-3 N, can stall them) brackets its root by the same steps
// down from its start. On this terrain (point 344 of the 20,000-point wide
// Sobol design of scripts/compare-outputs.sh, 23 % downhill at 86 km/h) the
// vehicle is immobilised at the skid slip, so a bracket jumping there made
// the point not mobile although its root lies at slip -0.1986 (a trial of
// the speed search near 86 km/h met it).
TEST(OperatingPoint, AStalledWarmStartBracketsTheRootBelowItsStart) {
  const TerrainParams t = WideDesignSoil("wide_344", 0.9537208100423245, 71.24424262314157,
                                         177.39576735097043, 230557.67395625036, 621775.4775356005,
                                         6.396920214029037, 36.40540997221598, 0.9808605263964836);
  const VehicleParams v = FedAlpha();
  const SpeedVehicle sv(v);
  const VehicleModel model(v, t);
  const double alpha = Alpha(-23.138867647726165);
  const double h_a = sv.drag_height_m();
  const double drag = AerodynamicDrag_N(sv.drag_area_m2(), 23.9266);
  VehicleState skid;
  model.SolveWithPathForce(kSkidSlip, alpha, drag, h_a, &skid);
  ASSERT_NE(skid.status, VehicleStatus::kOk);  // what made the far bracket fail
  const OperatingPoint cold = SolveOperatingPoint(model, alpha, drag, h_a, kGoNoGoSlip);
  ASSERT_TRUE(cold.ok());
  EXPECT_NEAR(cold.slip, -0.19862, 1e-5);
  for (const double change_N : {-0.004, 0.004, -1.0, 1.0}) {
    OperatingPoint near = cold;
    near.dg_dslip = 0.0;  // no secant step
    VehicleState at;      // the state of the last solve: the root's
    const OperatingPoint warm =
        SolveOperatingPoint(model, alpha, drag + change_N, h_a, kGoNoGoSlip, &at, &near);
    ASSERT_TRUE(warm.ok()) << change_N;
    EXPECT_EQ(at.slip, warm.slip);
    EXPECT_LE(std::fabs(at.drawbar_N), kOperatingPointTol * v.weight_N) << change_N;
  }
}

TEST(SpeedMadeGood, PowertrainTooWeakIsNoGoPowertrain) {
  VehicleParams v = FedAlpha();
  PowertrainParams weak;
  weak.table_speed_m_per_s = {0.0, 10.0};
  weak.table_force_N = {2000.0, 1000.0};  // below the resistance of 10 % uphill
  v.powertrain = weak;
  const SpeedVehicle sv(v);
  const VehicleModel model(v, Db().Find("krc_asphalt"));
  const SpeedResult r = ComputeSpeedMadeGood(model, sv, 10.0);
  EXPECT_TRUE(r.nogo);
  EXPECT_EQ(r.limited_by, SpeedLimit::kPowertrain);
  EXPECT_EQ(r.speed_m_per_s, 0.0);
  EXPECT_FALSE(ComputeSpeedMadeGood(model, sv, 0.0).nogo);  // 0.015 W = 800 N suffices
}

TEST(SpeedMadeGood, CutoffDecidesGoAndBadOptionsThrow) {
  const VehicleParams v = FedAlpha();
  const SpeedVehicle sv(v);
  const VehicleModel model(v, Db().Find("krc_cgs_dry_2018_06_05"));
  const SpeedResult r = ComputeSpeedMadeGood(model, sv, 10.0);
  ASSERT_TRUE(r.go);
  SpeedOptions options;
  options.cutoff_m_per_s = r.speed_m_per_s * 1.01;
  EXPECT_FALSE(ComputeSpeedMadeGood(model, sv, 10.0, {}, options).go);
  options.cutoff_m_per_s = r.speed_m_per_s * 0.99;
  EXPECT_TRUE(ComputeSpeedMadeGood(model, sv, 10.0, {}, options).go);
  for (const double bad : {0.5 * kOperatingPointTol, 2.0 * kMaxWalkingStartTol}) {
    SpeedOptions start = options;
    start.start_tolerance = bad;
    EXPECT_THAT([&] { ComputeSpeedMadeGood(model, sv, 10.0, {}, start); },
                ::testing::ThrowsMessage<InputError>(HasSubstr("SpeedOptions::start_tolerance")));
  }
  options.slip_limit = 1.5;
  EXPECT_THAT([&] { ComputeSpeedMadeGood(model, sv, 10.0, {}, options); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("SpeedOptions::slip_limit")));
  VehicleParams bare = v;
  bare.powertrain.reset();
  EXPECT_THAT([&] { SpeedVehicle{bare}; },
              ::testing::ThrowsMessage<InputError>(HasSubstr("[powertrain]")));
}

TEST(SpeedMadeGood, GoSlopeIntervalEndsAreGoAndOneStepBeyondNoGo) {
  const VehicleParams v = FedAlpha();
  const SpeedVehicle sv(v);
  const VehicleModel model(v, Db().Find("krc_gravel"));
  SpeedOptions options;
  options.cutoff_m_per_s = 8.0 / 3.6;
  const GoSlopeInterval g = ComputeGoSlopeInterval(model, sv, {}, options);
  ASSERT_FALSE(g.empty);
  EXPECT_TRUE(ComputeSpeedMadeGood(model, sv, g.up_pct, {}, options).go);
  EXPECT_FALSE(ComputeSpeedMadeGood(model, sv, g.up_pct + kGoSlopeTolPct, {}, options).go);
  EXPECT_TRUE(ComputeSpeedMadeGood(model, sv, -g.down_pct, {}, options).go);
  EXPECT_FALSE(ComputeSpeedMadeGood(model, sv, -g.down_pct - kGoSlopeTolPct, {}, options).go);
  // On gravel the braking limit is the hand one of the braking test.
  EXPECT_EQ(g.down_reason, SpeedLimit::kBraking);
  EXPECT_NEAR(g.down_pct, 100.0 * (0.37 * (1.0 - std::exp(-20.0)) + 0.015), kGoSlopeTolPct);
}

}  // namespace
}  // namespace terramob
