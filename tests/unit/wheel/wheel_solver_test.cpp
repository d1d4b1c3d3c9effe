// The single-wheel model (MODEL.md W1-W7, T6) and the one-wheel properties of
// MODEL.md H1.

#include "terramob/wheel/wheel_solver.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "support/fixtures.hpp"
#include "terramob/core/error.hpp"
#include "terramob/io/terrain_db_reader.hpp"
#include "terramob/io/vehicle_reader.hpp"
#include "terramob/laws/bulldozing.hpp"
#include "terramob/laws/pressure_sinkage.hpp"
#include "terramob/laws/slope_bearing.hpp"

namespace terramob {
namespace {

using testing::FedAlphaTire;
using testing::KrcCgsDry0605;
using testing::KrcFgsDry0605;
using testing::KrcFgsWet0605;
using testing::SandyLoam;

constexpr double kFedClearance = 0.4064;         // [m] NWVPM report Table Y-1
constexpr double kFedWheelLoad = 27845.0 / 2.0;  // [N] front static load per tire

bool AllFinite(const WheelResult& w) {
  for (double v : {w.sinkage_m, w.entry_angle_rad, w.contact_length_m, w.deflection_m, w.thrust_N,
                   w.compaction_resistance_N, w.flexing_resistance_N, w.resistance_N, w.drawbar_N,
                   w.torque_Nm, w.rut.zu_m, w.rut.pu_Pa, w.residual_rut_m}) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

/// The FED-Alpha tire at a low ground pressure (deflated to about 110 kPa).
TireParams LowPressureTire() {
  TireParams t = FedAlphaTire();
  t.inflation_pressure_Pa = 110e3;
  t.ground_pressure_Pa = 120e3;
  return t;
}

TEST(WheelSolver, LowPressureTireIsElasticWithFlatAtGroundPressure) {
  const WheelModel model(KrcCgsDry0605(), LowPressureTire(), kFedClearance);
  const WheelResult w = model.Solve(kFedWheelLoad, 0.2);
  ASSERT_EQ(w.mode, WheelMode::kElastic);
  const double k = 55e3 / 0.335 + 1099e3;
  EXPECT_NEAR(w.sinkage_m, VirginSinkage(k, 0.6, 120e3), 1e-12);  // W1: p(z0) = pg
  EXPECT_GT(w.deflection_m, 0.0);
  EXPECT_NEAR(w.max_pressure_Pa, 120e3, 1e-6);
  EXPECT_GT(w.flexing_resistance_N, 0.0);
}

TEST(WheelSolver, FedAlphaOnCgsDryFrontWheelIsRigidBelowGroundPressure) {
  // The rigid contour carries the front wheel's load before its bottom
  // pressure reaches pg = 247 kPa (W1).
  const WheelModel model(KrcCgsDry0605(), FedAlphaTire(), kFedClearance);
  const WheelResult w = model.Solve(kFedWheelLoad, 0.2);
  EXPECT_EQ(w.mode, WheelMode::kRigid);
  EXPECT_LE(w.max_pressure_Pa, 247e3);
}

TEST(WheelSolver, RigidModeOnFirmSoilWithHighGroundPressure) {
  TireParams stiff = FedAlphaTire();
  stiff.ground_pressure_Pa = 5e6;
  const WheelModel model(KrcCgsDry0605(), stiff, kFedClearance);
  const WheelResult w = model.Solve(kFedWheelLoad, 0.2);
  EXPECT_EQ(w.mode, WheelMode::kRigid);
  EXPECT_EQ(w.deflection_m, 0.0);
  EXPECT_LE(w.max_pressure_Pa, 5e6);
  EXPECT_EQ(w.flexing_resistance_N, 0.0);  // W5: rigid mode has no flexing
}

TEST(WheelSolver, SinkageRisesWithLoad) {
  for (const TerrainParams& terrain : {KrcCgsDry0605(), KrcFgsWet0605(), SandyLoam()}) {
    for (TireModeSelection mode : {TireModeSelection::kAuto, TireModeSelection::kRigidOnly}) {
      WheelOptions options;
      options.mode_selection = mode;
      const WheelModel model(terrain, FedAlphaTire(), 10.0, options);
      double previous_sinkage = 0.0, previous_deflection = 0.0;
      for (double load = 2000.0; load <= 20000.0; load += 2000.0) {
        const WheelResult w = model.Solve(load, 0.2);
        ASSERT_EQ(w.status, WheelStatus::kOk) << terrain.id << " " << load;
        EXPECT_GE(w.sinkage_m, previous_sinkage) << terrain.id << " " << load;
        EXPECT_GE(w.deflection_m, previous_deflection) << terrain.id << " " << load;
        previous_sinkage = w.sinkage_m;
        previous_deflection = w.deflection_m;
      }
    }
  }
}

TEST(WheelSolver, ThrustDoesNotFallWithSlipAndTorqueIsPositive) {
  for (const TerrainParams& terrain : {KrcCgsDry0605(), KrcFgsDry0605(), KrcFgsWet0605()}) {
    const WheelModel model(terrain, FedAlphaTire(), kFedClearance);
    double previous = -1e300;
    for (int k = 1; k <= 100; ++k) {
      const double slip = 0.01 * k;
      const WheelResult w = model.Solve(kFedWheelLoad, slip);
      ASSERT_EQ(w.status, WheelStatus::kOk) << terrain.id << " slip " << slip;
      EXPECT_GE(w.thrust_N, previous - 1e-6 * kFedWheelLoad) << terrain.id << " slip " << slip;
      EXPECT_GT(w.torque_Nm, 0.0);
      previous = w.thrust_N;
    }
  }
}

TEST(WheelSolver, ReloadingWheelAtLowerLoadSinksOnlyElastically) {
  // MODEL.md H1: the first (elastic) tire leaves (zu, pu = pg); a second
  // tire at the same or a lower load stays on the reloading line.
  const WheelModel model(KrcCgsDry0605(), LowPressureTire(), kFedClearance);
  const WheelResult first = model.Solve(kFedWheelLoad, 0.2);
  ASSERT_EQ(first.mode, WheelMode::kElastic);
  for (double factor : {1.0, 0.7}) {
    const WheelResult second = model.Solve(factor * kFedWheelLoad, 0.2, first.rut);
    ASSERT_EQ(second.status, WheelStatus::kOk);
    EXPECT_LE(second.sinkage_m, first.rut.zu_m + 1e-12);  // no deeper than zu
    EXPECT_GE(second.sinkage_m, first.residual_rut_m);
    EXPECT_DOUBLE_EQ(second.rut.zu_m, first.rut.zu_m);  // the soil remembers (zu, pu)
    EXPECT_DOUBLE_EQ(second.rut.pu_Pa, first.rut.pu_Pa);
    EXPECT_LT(second.compaction_resistance_N, first.compaction_resistance_N);
  }
}

TEST(WheelSolver, RutWheelBelowPuStaysAboveZuElseFollowsTheVirginCurve) {
  // Whatever the mode: a wheel in a rut whose largest pressure stays at or
  // below pu is no deeper than zu; one that goes deeper has its bottom on
  // the virgin curve. A rigid contour meets the rut only near its bottom, so
  // it often needs more than pu and sinks further (multi-pass rut growth).
  for (const TerrainParams& terrain : {KrcCgsDry0605(), KrcFgsDry0605(), KrcFgsWet0605()}) {
    const WheelModel model(terrain, FedAlphaTire(), kFedClearance);
    const double k = terrain.Modulus(0.335);
    for (double slip : {0.05, 0.2, 0.6}) {
      const WheelResult first = model.Solve(kFedWheelLoad, slip);
      const WheelResult second = model.Solve(kFedWheelLoad, slip, first.rut);
      ASSERT_EQ(second.status, WheelStatus::kOk);
      if (second.max_pressure_Pa <= first.rut.pu_Pa * (1.0 + 1e-12)) {
        EXPECT_LE(second.sinkage_m, first.rut.zu_m + 1e-12) << terrain.id << " " << slip;
      } else {
        EXPECT_GT(second.sinkage_m, first.rut.zu_m) << terrain.id << " " << slip;
        EXPECT_NEAR(second.max_pressure_Pa, VirginPressure(k, terrain.n, second.sinkage_m),
                    1e-9 * second.max_pressure_Pa);
      }
    }
  }
}

TEST(WheelSolver, HeavierWheelInARutGoesDeeperAlongTheVirginCurve) {
  TireParams stiff = FedAlphaTire();
  stiff.ground_pressure_Pa = 5e6;  // rigid: the bottom pressure follows the load
  const WheelModel model(SandyLoam(), stiff, 10.0);
  const WheelResult first = model.Solve(5000.0, 0.2);
  ASSERT_EQ(first.status, WheelStatus::kOk);
  const WheelResult second = model.Solve(10000.0, 0.2, first.rut);
  ASSERT_EQ(second.status, WheelStatus::kOk);
  const WheelResult virgin = model.Solve(10000.0, 0.2);
  EXPECT_GT(second.sinkage_m, first.rut.zu_m);
  EXPECT_NEAR(second.rut.pu_Pa, VirginPressure(5.27e3 / 0.335 + 1515.04e3, 0.7, second.sinkage_m),
              1e-9 * second.rut.pu_Pa);
  EXPECT_LT(second.compaction_resistance_N, virgin.compaction_resistance_N);
}

TEST(WheelSolver, RigidWheelVersusBekkerClosedForm) {
  // MODEL.md H1: sandy loam, b 0.2 m, D 0.6 m, W 3000 N; Bekker's closed
  // form gives z0 = 0.0325 m. It assumes a small sinkage (the arc replaced
  // by x^2 = D z) and neglects the shear's vertical component; with c =
  // phi = 0 only the geometric approximation remains. The closed form
  // under-predicts the integrated circle by 5.8 % here (z0 = 0.03440 m, also
  // found by an independent 200,000-point midpoint integration).
  TerrainParams soil = SandyLoam();
  soil.cohesion_Pa = 0.0;
  soil.friction_angle_rad = 0.0;
  TireParams wheel = FedAlphaTire();
  wheel.radius_m = 0.3;
  wheel.width_m = 0.2;
  wheel.ground_pressure_Pa = 1e9;
  const WheelModel model(soil, wheel, 10.0);
  const WheelResult w = model.Solve(3000.0, 0.0);
  ASSERT_EQ(w.status, WheelStatus::kOk);
  ASSERT_EQ(w.mode, WheelMode::kRigid);
  const double closed =
      std::pow(3.0 * 3000.0 / ((3.0 - 0.7) * (5.27e3 + 0.2 * 1515.04e3) * std::sqrt(0.6)),
               2.0 / (2.0 * 0.7 + 1.0));
  const double relative = (w.sinkage_m - closed) / closed;
  EXPECT_GT(relative, 0.0);
  EXPECT_NEAR(relative, 0.058, 0.002);
  RecordProperty("integrated_minus_closed_form_relative", std::to_string(relative));
}

TEST(WheelSolver, FgsDryWithMeasuredK0AuSolvesAtEverySlip) {
  // MODEL.md H1 / data README: one CDT team had to adjust k0, Au here.
  const WheelModel model(KrcFgsDry0605(), FedAlphaTire(), kFedClearance);
  for (int k = -10; k <= 100; ++k) {
    const double slip = 0.01 * k;
    const WheelResult front = model.Solve(kFedWheelLoad, slip);
    const WheelResult rear = model.Solve(25910.0 / 2.0, slip, front.rut);
    EXPECT_EQ(front.status, WheelStatus::kOk) << slip;
    EXPECT_EQ(rear.status, WheelStatus::kOk) << slip;
    EXPECT_TRUE(AllFinite(front) && AllFinite(rear)) << slip;
  }
}

TEST(WheelSolver, DegenerateInputsGiveFiniteAnswersOrAStatus) {
  const WheelModel model(KrcCgsDry0605(), FedAlphaTire(), kFedClearance);
  const WheelResult zero = model.Solve(0.0, 0.5);
  EXPECT_EQ(zero.status, WheelStatus::kOk);
  EXPECT_EQ(zero.thrust_N, 0.0);
  EXPECT_TRUE(AllFinite(model.Solve(kFedWheelLoad, 0.0)));
  EXPECT_TRUE(AllFinite(model.Solve(kFedWheelLoad, 1.0)));
  EXPECT_TRUE(AllFinite(model.Solve(kFedWheelLoad, -0.3)));
  EXPECT_LT(model.Solve(kFedWheelLoad, -0.3).thrust_N, 0.0);  // a skidding wheel brakes

  TerrainParams firm = KrcFgsDry0605();
  firm.keq = 1e15;
  EXPECT_EQ(WheelModel(firm, FedAlphaTire(), kFedClearance).Solve(kFedWheelLoad, 0.2).status,
            WheelStatus::kOk);
  for (double n : {0.05, 6.0}) {
    TerrainParams t = KrcCgsDry0605();
    t.n = n;
    const WheelResult w = WheelModel(t, FedAlphaTire(), kFedClearance).Solve(kFedWheelLoad, 0.2);
    EXPECT_TRUE(AllFinite(w)) << n;
  }
  TerrainParams soft = SandyLoam();
  soft.kc = 1.0;
  soft.kphi = 1e3;
  const WheelResult sunk =
      WheelModel(soft, FedAlphaTire(), kFedClearance).Solve(kFedWheelLoad, 0.2);
  EXPECT_EQ(sunk.status, WheelStatus::kImmobilisedBelly);
  EXPECT_TRUE(AllFinite(sunk));
}

TEST(WheelSolver, MissingShearModulusIsAnInputErrorNamingIt) {
  TerrainParams textbook = SandyLoam();
  textbook.shear_modulus_K_m.reset();
  EXPECT_THAT([&] { WheelModel(textbook, FedAlphaTire(), kFedClearance); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("K_cm")));
}

TEST(WheelSolver, NotesSayWhatTheTerrainLacks) {
  const WheelModel model(SandyLoam(), FedAlphaTire(), kFedClearance);
  ASSERT_EQ(model.notes().size(), 2u);
  EXPECT_THAT(model.notes()[0], ::testing::HasSubstr("perfectly plastic"));
  EXPECT_THAT(model.notes()[1], ::testing::HasSubstr("soil-soil shear over the whole contact"));
}

TEST(WheelSolver, HardSurfaceFollowsT6) {
  const WheelModel model(testing::KrcAsphalt(), FedAlphaTire(), kFedClearance);
  const WheelResult w = model.Solve(kFedWheelLoad, 0.2);
  EXPECT_EQ(w.mode, WheelMode::kHardSurface);
  EXPECT_EQ(w.sinkage_m, 0.0);
  EXPECT_NEAR(w.thrust_N, 0.95 * kFedWheelLoad * (1.0 - std::exp(-0.2 / 0.05)), 1e-9);
  EXPECT_NEAR(w.resistance_N, 0.015 * kFedWheelLoad, 1e-9);
  EXPECT_EQ(w.compaction_resistance_N, 0.0);
}

// MODEL.md T5 (width-normalised slip sinkage), n1 = 0.5, virgin soil, slips
// 0 to 100 %: at zero slip nothing changes; the sinkage never falls with slip
// and ends deeper; the motion resistance is never below that without slip
// sinkage, and never falls with slip on CGS dry (rigid) and FGS dry
// (elastic). On FGS wet (n = 3.3) the rigid wheel's resistance falls by 1 %
// from 0 to 35 % slip even so: without slip sinkage it falls by 2 % (the
// shear's vertical component carries load), and (z/b)^(0.5 i) moves a soil
// with n = 3.3 little (MODEL.md T5).
TEST(WheelSolver, SlipSinkageRaisesSinkageAndResistanceWithSlip) {
  for (TerrainParams soil : {KrcCgsDry0605(), KrcFgsDry0605(), KrcFgsWet0605()}) {
    const WheelModel plain(soil, FedAlphaTire(), kFedClearance);
    soil.n1 = 0.5;
    const WheelModel model(soil, FedAlphaTire(), kFedClearance);
    const bool resistance_monotone = soil.id != KrcFgsWet0605().id;
    const WheelResult at0 = model.Solve(kFedWheelLoad, 0.0);
    const WheelResult plain0 = plain.Solve(kFedWheelLoad, 0.0);
    EXPECT_EQ(at0.sinkage_m, plain0.sinkage_m) << soil.id;
    EXPECT_EQ(at0.resistance_N, plain0.resistance_N) << soil.id;
    EXPECT_EQ(at0.drawbar_N, plain0.drawbar_N) << soil.id;
    WheelResult previous = at0;
    for (int k = 1; k <= 20; ++k) {
      const double slip = 0.05 * k;
      const WheelResult w = model.Solve(kFedWheelLoad, slip);
      ASSERT_EQ(w.status, WheelStatus::kOk) << soil.id << " " << slip;
      EXPECT_GE(w.sinkage_m, previous.sinkage_m - 1e-9) << soil.id << " " << slip;
      EXPECT_GE(w.resistance_N, plain.Solve(kFedWheelLoad, slip).resistance_N - 1e-6)
          << soil.id << " " << slip;
      if (resistance_monotone) {
        EXPECT_GE(w.resistance_N, previous.resistance_N - 1e-6) << soil.id << " " << slip;
      }
      previous = w;
    }
    EXPECT_GT(previous.sinkage_m, 1.05 * at0.sinkage_m) << soil.id;
  }
}

// A soil where the tire sinks deeper than its width b = 0.335 m (CGS dry at
// 10 % of its moduli: 0.42 m at zero slip, n1 = 2): T5 acts only above z = b,
// so the sinkage still never falls with slip and ends deeper. The resistance
// does fall there (MODEL.md T5: the softer layer above b takes less
// compaction work while the soil below is unchanged), so it is not asserted.
TEST(WheelSolver, SlipSinkageNeverLowersTheSinkageBeyondOneWidth) {
  TerrainParams soil = KrcCgsDry0605();
  soil.kc = 0.1 * *soil.kc;
  soil.kphi = 0.1 * *soil.kphi;
  soil.n1 = 2.0;
  const WheelModel model(soil, FedAlphaTire(), 1.0);
  const WheelResult at0 = model.Solve(kFedWheelLoad, 0.0);
  ASSERT_EQ(at0.status, WheelStatus::kOk);
  ASSERT_GT(at0.sinkage_m, FedAlphaTire().width_m);
  double previous = at0.sinkage_m;
  for (int k = 1; k <= 20; ++k) {
    const double slip = 0.05 * k;
    const WheelResult w = model.Solve(kFedWheelLoad, slip);
    ASSERT_EQ(w.status, WheelStatus::kOk) << slip;
    EXPECT_GE(w.sinkage_m, previous - 1e-9) << slip;
    previous = w.sinkage_m;
  }
  EXPECT_GT(previous, at0.sinkage_m + 0.02);
}

TEST(WheelSolver, BulldozingNeedsGammaAndTheOption) {
  TerrainParams soil = KrcCgsDry0605();
  WheelOptions options;
  options.bulldozing = true;
  EXPECT_EQ(WheelModel(soil, FedAlphaTire(), kFedClearance, options)
                .Solve(kFedWheelLoad, 0.2)
                .bulldozing_resistance_N,
            0.0);
  soil.unit_weight_N_per_m3 = 16e3;
  const WheelResult with =
      WheelModel(soil, FedAlphaTire(), kFedClearance, options).Solve(kFedWheelLoad, 0.2);
  EXPECT_GT(with.bulldozing_resistance_N, 0.0);
  EXPECT_DOUBLE_EQ(with.resistance_N, with.compaction_resistance_N + with.flexing_resistance_N +
                                          with.bulldozing_resistance_N);
  // W6 at the wheel's own sinkage (virgin soil: below the original surface).
  EXPECT_NEAR(with.bulldozing_resistance_N,
              BulldozingResistance(FedAlphaTire().width_m, with.sinkage_m, *soil.cohesion_Pa,
                                   *soil.friction_angle_rad, 16e3),
              1e-9 * with.bulldozing_resistance_N);
  EXPECT_EQ(WheelModel(soil, FedAlphaTire(), kFedClearance)
                .Solve(kFedWheelLoad, 0.2)
                .bulldozing_resistance_N,
            0.0);
}

}  // namespace
}  // namespace terramob

namespace terramob {
namespace {

// The compaction resistance is the work of the loading path minus what the
// rebound gives back (W4); with the admissible unloading line (T2) it is
// never negative: not on virgin soil, not in a rut, not on a soil whose
// measured unloading line is flatter than its loading curve. The bound
// allows only the quadrature error of a contour that reloads and unloads
// one line (Rc = 0 exactly in the continuum).
TEST(WheelSolver, CompactionResistanceIsNeverNegative) {
  constexpr double kQuadratureRcTol = 1e-9;  // of the wheel load
  const double k_scale[] = {3e5, 1e7, 1e8};  // kphi [N/m^(n+2)]
  int solved = 0;
  for (double n : {0.3, 0.6, 1.0, 1.5, 2.5, 4.6}) {
    for (double kphi : k_scale) {
      for (double k0 : {0.0, 3e5, 1e8}) {
        for (double au : {1e8, 5e8, 5e9}) {
          TerrainParams t = SandyLoam();
          t.n = n;
          t.kc = 0.0;
          t.kphi = kphi;
          t.k0 = k0;
          t.Au = au;
          for (bool rigid : {false, true}) {
            WheelOptions options;
            if (rigid) options.mode_selection = TireModeSelection::kRigidOnly;
            const WheelModel model(t, FedAlphaTire(), 10.0, options);
            for (double slip : {-0.2, 0.05, 0.5, 1.0}) {
              const WheelResult first = model.Solve(kFedWheelLoad, slip);
              // A second pass, lighter and heavier, in the rut of the first.
              for (double load : {0.5 * kFedWheelLoad, kFedWheelLoad, 1.5 * kFedWheelLoad}) {
                const WheelResult next = model.Solve(load, slip, first.rut);
                for (const WheelResult* w : {&first, &next}) {
                  if (w->status != WheelStatus::kOk) continue;
                  ++solved;
                  EXPECT_GE(w->compaction_resistance_N, -kQuadratureRcTol * w->load_N)
                      << "n " << n << " kphi " << kphi << " k0 " << k0 << " Au " << au << " slip "
                      << slip << " load " << w->load_N << " rigid " << rigid;
                  EXPECT_LE(w->drawbar_N, w->thrust_N + kQuadratureRcTol * w->load_N);
                }
              }
            }
          }
        }
      }
    }
  }
  EXPECT_GT(solved, 1000);
}

TEST(WheelSolverWarmStart, GivesTheColdAnswerWithFewerEvaluations) {
  for (const TerrainParams& terrain : {testing::KrcCgsDry0605(), testing::KrcFgsWet0605()}) {
    for (double load : {13922.0, 20000.0}) {  // rigid and elastic on CGS dry
      const WheelModel model(terrain, testing::FedAlphaTire(), 0.4064);
      const WheelResult previous = model.Solve(load * 1.01, 0.30);
      const WheelResult cold = model.Solve(load, 0.31);
      const WheelResult warm = model.Solve(load, 0.31, {}, &previous);
      ASSERT_EQ(warm.status, WheelStatus::kOk);
      EXPECT_EQ(warm.mode, cold.mode);
      // Both meet the vertical balance to 1e-7 Wz; the unknowns agree accordingly.
      EXPECT_NEAR(warm.sinkage_m, cold.sinkage_m, 1e-7);
      EXPECT_NEAR(warm.deflection_m, cold.deflection_m, 1e-7);
      EXPECT_NEAR(warm.thrust_N, cold.thrust_N, 1e-5 * load);
      EXPECT_LT(warm.evaluations, cold.evaluations) << terrain.id << " " << load;
      EXPECT_GT(cold.balance_slope, 0.0);
    }
  }
}

TEST(WheelSolverWarmStart, AHintFromTheOtherModeStillGivesTheRightMode) {
  const WheelModel model(testing::KrcCgsDry0605(), testing::FedAlphaTire(), 0.4064);
  const WheelResult rigid = model.Solve(8000.0, 0.2);
  const WheelResult elastic = model.Solve(30000.0, 0.2);
  ASSERT_EQ(rigid.mode, WheelMode::kRigid);
  ASSERT_EQ(elastic.mode, WheelMode::kElastic);
  const WheelResult a = model.Solve(30000.0, 0.2, {}, &rigid);
  const WheelResult b = model.Solve(8000.0, 0.2, {}, &elastic);
  EXPECT_EQ(a.mode, WheelMode::kElastic);
  EXPECT_NEAR(a.deflection_m, elastic.deflection_m, 1e-7);
  EXPECT_EQ(b.mode, WheelMode::kRigid);
  EXPECT_NEAR(b.sinkage_m, rigid.sinkage_m, 1e-7);
}

// The first trial of a warm solve is the Newton step of the load change:
// a small change is then met at once, where a trial at the old unknown
// would miss it by the whole change (1e-4 Wz > the 1e-7 Wz tolerance). A
// solve met at its first trial keeps the hint's slope for the next one.
TEST(WheelSolverWarmStart, PredictsTheLoadChangeAndKeepsTheSlope) {
  for (const TerrainParams& terrain : {testing::KrcCgsDry0605(), testing::KrcFgsWet0605()}) {
    for (double load : {13922.0, 20000.0}) {  // rigid and elastic
      const WheelModel model(terrain, testing::FedAlphaTire(), 0.4064);
      const WheelResult previous = model.Solve(load, 0.30);
      const WheelResult changed = model.Solve(load * 1.0001, 0.30, {}, &previous);
      const WheelResult cold = model.Solve(load * 1.0001, 0.30);
      ASSERT_EQ(changed.status, WheelStatus::kOk);
      EXPECT_EQ(changed.mode, previous.mode);
      EXPECT_EQ(changed.evaluations, 1) << terrain.id << " " << load;
      EXPECT_NEAR(changed.sinkage_m, cold.sinkage_m, 1e-7);
      EXPECT_NEAR(changed.deflection_m, cold.deflection_m, 1e-7);
      EXPECT_EQ(changed.balance_slope, previous.balance_slope);
      const WheelResult next = model.Solve(load * 1.01, 0.30, {}, &changed);
      EXPECT_LT(next.evaluations, cold.evaluations) << terrain.id << " " << load;
    }
  }
}

// The Newton step of a warm start is taken from the force the hint's
// unknown carries (WheelResult::vertical_N), not from the load it was
// solved for (MODEL.md W8, "Warm starts"): a hint whose load says 1 % more
// than its unknown carries starts at that unknown, and the same load is met
// at the first trial; a step from the load field would miss it by 1 %.
TEST(WheelSolverWarmStart, StepsFromTheForceTheHintCarries) {
  for (const TerrainParams& terrain : {testing::KrcCgsDry0605(), testing::KrcFgsWet0605()}) {
    for (double load : {13922.0, 20000.0}) {  // rigid and elastic
      const WheelModel model(terrain, testing::FedAlphaTire(), 0.4064);
      const WheelResult previous = model.Solve(load, 0.30);
      ASSERT_EQ(previous.status, WheelStatus::kOk);
      EXPECT_NEAR(previous.vertical_N, load, 1e-7 * load) << terrain.id << " " << load;
      WheelResult hint = previous;
      hint.load_N = 1.01 * load;
      const WheelResult again = model.Solve(load, 0.30, {}, &hint);
      EXPECT_EQ(again.evaluations, 1) << terrain.id << " " << load;
      // The same unknown to what the vertical tolerance leaves of it.
      const double known_to = 1e-7 * load / previous.balance_slope;
      EXPECT_NEAR(again.sinkage_m, previous.sinkage_m, known_to);
      EXPECT_NEAR(again.deflection_m, previous.deflection_m, known_to);
    }
  }
}

// A hint without the force its unknown carries (vertical_N 0: a result
// built by hand) steps from its load, as before that field: a 0.01 % load
// change is met at the first trial.
TEST(WheelSolverWarmStart, AHintWithoutItsForceStepsFromItsLoad) {
  const WheelModel model(testing::KrcCgsDry0605(), testing::FedAlphaTire(), 0.4064);
  WheelResult hint = model.Solve(13922.0, 0.30);
  hint.vertical_N = 0.0;
  const WheelResult changed = model.Solve(13922.0 * 1.0001, 0.30, {}, &hint);
  ASSERT_EQ(changed.status, WheelStatus::kOk);
  EXPECT_EQ(changed.evaluations, 1);
}

// ---- Wong-Reece distribution (MODEL.md W2b) ----

WheelOptions WongReeceOptions(TireModeSelection mode = TireModeSelection::kAuto) {
  WheelOptions o;
  o.normal_stress = NormalStressDistribution::kWongReece;
  o.mode_selection = mode;
  return o;
}

struct PyTerramechanicsRow {
  std::string name;
  double slip, theta1, thetam, sinkage_in, drawbar_lb, torque_lbin;
};

std::vector<PyTerramechanicsRow> ReadPyTerramechanicsRows() {
  std::ifstream in(std::string(TERRAMOB_SOURCE_DIR) +
                   "/tests/data/wong_reece_pyterramechanics.csv");
  std::vector<PyTerramechanicsRow> rows;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    PyTerramechanicsRow r;
    fields >> r.name >> r.slip >> r.theta1 >> r.thetam >> r.sinkage_in >> r.drawbar_lb >>
        r.torque_lbin;
    rows.push_back(r);
  }
  return rows;
}

TEST(WheelSolverWongReece, ReproducesPyTerramechanicsOnWongAndReecesSands) {
  constexpr double kIn = 0.0254, kLb = 4.4482216152605, kPsi = kLb / (kIn * kIn);
  struct Sand {
    double c_psi, phi_deg, k1, k2, n, K_in, r_in, b_in, W_lb, c1, c2;
  };
  const std::map<std::string, Sand> sands = {
      {"compact_sand", {0.1, 33.3, 20.0, 2.5, 0.47, 1.5, 24.7, 6.0, 2006.0, 0.43, 0.32}},
      {"loose_sand", {0.12, 31.1, 0.0, 2.0, 1.15, 1.5, 24.7, 6.0, 1981.0, 0.18, 0.32}}};
  const std::vector<PyTerramechanicsRow> rows = ReadPyTerramechanicsRows();
  ASSERT_EQ(rows.size(), 10u);
  for (const PyTerramechanicsRow& row : rows) {
    const Sand& s = sands.at(row.name);
    TerrainParams t;
    t.id = row.name;
    t.n = s.n;
    // Reece's p = (k1 + k2 b)(z/b)^n is keq z^n with keq = (k1 + k2 b)/b^n [lb/in^(n+2)].
    t.keq = (s.k1 + s.k2 * s.b_in) / std::pow(s.b_in, s.n) * kLb / std::pow(kIn, s.n + 2.0);
    t.cohesion_Pa = s.c_psi * kPsi;
    t.friction_angle_rad = s.phi_deg * M_PI / 180.0;
    t.shear_modulus_K_m = s.K_in * kIn;
    TireParams tire;
    tire.radius_m = tire.rolling_radius_m = s.r_in * kIn;
    tire.width_m = s.b_in * kIn;
    tire.ground_pressure_Pa = tire.inflation_pressure_Pa = 1e9;
    WheelOptions options = WongReeceOptions(TireModeSelection::kRigidOnly);
    options.wong_reece = {s.c1, s.c2};
    options.quadrature_points = 32;
    const WheelModel model(t, tire, 1.0, options);
    const WheelResult w = model.Solve(s.W_lb * kLb, row.slip);
    ASSERT_EQ(w.status, WheelStatus::kOk) << row.name << " " << row.slip;
    EXPECT_EQ(w.mode, WheelMode::kRigid);
    const std::string at = row.name + " slip " + std::to_string(row.slip);
    // pyTerramechanics solves theta_1 with fsolve (xtol 1.5e-8) over scipy quad
    // (1.5e-8); terramob to |Fz - Wz| <= 1e-7 Wz (W8) with 32 points. Measured:
    // theta_e within 2.5e-8 rad, sinkage and torque within 8e-8 relative, DP
    // within 4e-9 W (docs/MODEL.md W2b); the bounds are the solver tolerance.
    EXPECT_NEAR(w.entry_angle_rad, row.theta1, 1e-7) << at;
    EXPECT_NEAR(w.sinkage_m, row.sinkage_in * kIn, 2e-7 * row.sinkage_in * kIn) << at;
    EXPECT_NEAR(w.drawbar_N, row.drawbar_lb * kLb, 1e-7 * s.W_lb * kLb) << at;
    EXPECT_NEAR(w.torque_Nm, row.torque_lbin * kLb * kIn, 2e-7 * row.torque_lbin * kLb * kIn) << at;
  }
}

TEST(WheelSolverWongReece, RigidSinkageGrowsWithSlip) {
  // Wong and Reece (1967): the maximum moves forward with slip, so the rigid
  // wheel sinks further to carry the same load. Below 10 % slip the growing
  // vertical component of the shear stress carries load faster (on CGS dry the
  // sinkage dips by 0.3 % from 0 to 5 % slip); from 10 % on it rises, while the
  // depth-based wheel's falls.
  const WheelModel model(KrcCgsDry0605(), FedAlphaTire(), kFedClearance,
                         WongReeceOptions(TireModeSelection::kRigidOnly));
  WheelOptions rigid_depth;
  rigid_depth.mode_selection = TireModeSelection::kRigidOnly;
  const WheelModel depth(KrcCgsDry0605(), FedAlphaTire(), kFedClearance, rigid_depth);
  double previous = 0.0;
  for (int k = 1; k <= 10; ++k) {
    const double slip = 0.1 * k;
    const WheelResult w = model.Solve(kFedWheelLoad, slip);
    ASSERT_EQ(w.status, WheelStatus::kOk);
    EXPECT_GT(w.sinkage_m, previous) << slip;
    previous = w.sinkage_m;
  }
  EXPECT_GT(model.Solve(kFedWheelLoad, 1.0).sinkage_m,
            1.3 * model.Solve(kFedWheelLoad, 0.1).sinkage_m);
  EXPECT_LT(depth.Solve(kFedWheelLoad, 1.0).sinkage_m, depth.Solve(kFedWheelLoad, 0.1).sinkage_m);
}

TEST(WheelSolverWongReece, FiniteWithAStatusOnEveryKrcSoilAtEverySlipVirginAndInARut) {
  const TerrainDatabase db =
      TerrainDatabase::LoadFile(std::string(TERRAMOB_SOURCE_DIR) + "/terrain_db/krc_2018.csv");
  ASSERT_GE(db.records().size(), 7u);
  for (const TerrainRecord& record : db.records()) {
    for (TireModeSelection mode : {TireModeSelection::kAuto, TireModeSelection::kRigidOnly}) {
      const WheelModel model(record.terrain, FedAlphaTire(), kFedClearance, WongReeceOptions(mode));
      for (int k = -20; k <= 20; ++k) {
        const double slip = 0.05 * k;
        const WheelResult front = model.Solve(kFedWheelLoad, slip);
        const WheelResult rear = model.Solve(1.2 * kFedWheelLoad, slip, front.rut);
        for (const WheelResult* w : {&front, &rear}) {
          EXPECT_TRUE(AllFinite(*w)) << record.terrain.id << " slip " << slip;
          EXPECT_NE(w->status, WheelStatus::kNotConverged) << record.terrain.id << " " << slip;
          EXPECT_GE(w->rut.zu_m, 0.0);
        }
      }
    }
  }
}

TEST(WheelSolverWongReece, ElasticTireKeepsItsFlatAndTheModeOfW1) {
  // The mode is decided on the depth-based contour (W1); an elastic tire's
  // contour is that of W2, so its result is the default one.
  const WheelModel depth(KrcCgsDry0605(), LowPressureTire(), kFedClearance);
  const WheelModel wr(KrcCgsDry0605(), LowPressureTire(), kFedClearance, WongReeceOptions());
  for (double slip : {0.05, 0.3, 0.9}) {
    const WheelResult a = depth.Solve(kFedWheelLoad, slip);
    const WheelResult b = wr.Solve(kFedWheelLoad, slip);
    ASSERT_EQ(a.mode, WheelMode::kElastic);
    EXPECT_EQ(b.mode, WheelMode::kElastic);
    EXPECT_DOUBLE_EQ(b.sinkage_m, a.sinkage_m);
    EXPECT_NEAR(b.deflection_m, a.deflection_m, 1e-9);
    EXPECT_NEAR(b.drawbar_N, a.drawbar_N, 1e-6 * kFedWheelLoad);
  }
  // The FED-Alpha front wheel on CGS dry is rigid (W1): there the option acts.
  const WheelResult a =
      WheelModel(KrcCgsDry0605(), FedAlphaTire(), kFedClearance).Solve(kFedWheelLoad, 0.2);
  const WheelResult b =
      WheelModel(KrcCgsDry0605(), FedAlphaTire(), kFedClearance, WongReeceOptions())
          .Solve(kFedWheelLoad, 0.2);
  ASSERT_EQ(a.mode, WheelMode::kRigid);
  EXPECT_EQ(b.mode, WheelMode::kRigid);
  EXPECT_GT(b.sinkage_m, a.sinkage_m);
}

TEST(WheelSolverWongReece, WarmStartGivesTheColdAnswer) {
  for (const TerrainParams& terrain : {KrcCgsDry0605(), KrcFgsWet0605()}) {
    for (double load : {13922.0, 20000.0}) {
      const WheelModel model(terrain, FedAlphaTire(), kFedClearance, WongReeceOptions());
      const WheelResult previous = model.Solve(load * 1.01, 0.30);
      const WheelResult cold = model.Solve(load, 0.31);
      const WheelResult warm = model.Solve(load, 0.31, {}, &previous);
      ASSERT_EQ(warm.status, WheelStatus::kOk);
      EXPECT_EQ(warm.mode, cold.mode);
      EXPECT_NEAR(warm.sinkage_m, cold.sinkage_m, 1e-7);
      EXPECT_NEAR(warm.deflection_m, cold.deflection_m, 1e-7);
      EXPECT_NEAR(warm.thrust_N, cold.thrust_N, 1e-5 * load);
    }
  }
}

TEST(WheelSolverWongReece, BadCoefficientsAreInputErrorsNamingTheOption) {
  WheelOptions o = WongReeceOptions();
  o.wong_reece = {0.8, 0.32};
  EXPECT_THROW(Validate(o), InputError);
  o.wong_reece = {-0.1, 0.32};
  EXPECT_THROW(Validate(o), InputError);
  EXPECT_EQ(ParseNormalStressDistribution("wong-reece"), NormalStressDistribution::kWongReece);
  EXPECT_EQ(ParseNormalStressDistribution("depth"), NormalStressDistribution::kDepth);
  EXPECT_THROW(ParseNormalStressDistribution("wongreece"), InputError);
}

}  // namespace
}  // namespace terramob

namespace terramob {
namespace {

// tests/fuzz/corpus/solvers/solvers_six_axle_hang (docs/FUZZING.md): a
// tire at a load of ~2e-5 N whose shear at slip -1 pulls it down (Fz < 0 at
// every contour) reached the elastic bracket with the flat-alone deflection
// rounded to 0, and doubled 0 for ever. Every load down to the smallest
// double now ends with a status and finite numbers (MODEL.md W8, "Bracket
// expansion"). The CTest TIMEOUT of the *Termination suites (60 s) fails a
// hang.
TEST(WheelSolverTermination, TinyLoadsOnTheElasticBranchEnd) {
  const TerrainDatabase db = TerrainDatabase::LoadFile(
      TERRAMOB_SOURCE_DIR "/tests/data/solver_termination_db/terrains.csv");
  const VehicleParams six_axle = ReadVehicleFile(TERRAMOB_SOURCE_DIR "/tests/data/six_axle.ini");
  const TireParams& tire = six_axle.axles[0].tire;
  const WheelModel model(db.Find("stiff_cohesive"), tire, six_axle.ground_clearance_m);
  ASSERT_EQ(HardSurfaceDeflection(tire, 2.0753453683704627e-05), 0.0);
  for (double load_N : {2.0753453683704627e-05, 4.9e-324, 1e-300, 1e-12, 1e-3, 1.0, 1e5}) {
    for (double slip : {-1.0, -0.5, 0.0, 0.5, 1.0}) {
      const WheelResult w = model.Solve(load_N, slip);
      SCOPED_TRACE("load " + std::to_string(load_N) + " N, slip " + std::to_string(slip));
      EXPECT_TRUE(AllFinite(w));
      EXPECT_TRUE(w.status == WheelStatus::kOk || w.status == WheelStatus::kImmobilisedHub ||
                  w.status == WheelStatus::kImmobilisedBelly ||
                  w.status == WheelStatus::kNotConverged);
    }
  }
}

// MODEL.md W9: slope factors on the soil's bearing.
WheelOptions HansenSlopeBearing() {
  WheelOptions o;
  o.slope_bearing = SlopeBearing::kHansen;
  return o;
}

/// The terrain with its moduli scaled by hand: kc g_c, kphi g_gamma (keq g_gamma).
TerrainParams HandScaledModuli(TerrainParams t, double slope_rad) {
  const GroundInclinationFactors g = HansenGroundFactors(slope_rad);
  if (t.Form() == PressureSinkageForm::kBekker) {
    *t.kc *= g.cohesive;
    *t.kphi *= g.frictional;
  } else {
    *t.keq *= g.frictional;
  }
  return t;
}

void ExpectSameResult(const WheelResult& a, const WheelResult& b) {
  EXPECT_EQ(a.mode, b.mode);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.sinkage_m, b.sinkage_m);
  EXPECT_EQ(a.deflection_m, b.deflection_m);
  EXPECT_EQ(a.thrust_N, b.thrust_N);
  EXPECT_EQ(a.resistance_N, b.resistance_N);
  EXPECT_EQ(a.drawbar_N, b.drawbar_N);
  EXPECT_EQ(a.torque_Nm, b.torque_Nm);
  EXPECT_EQ(a.rut.zu_m, b.rut.zu_m);
  EXPECT_EQ(a.rut.pu_Pa, b.rut.pu_Pa);
  EXPECT_EQ(a.residual_rut_m, b.residual_rut_m);
  EXPECT_EQ(a.evaluations, b.evaluations);
}

// On a slope the wheel with the factors is the level wheel on the moduli
// scaled by hand (Bekker soils and a keq soil, uphill and downhill, virgin
// and in the rut of a first pass), and it sinks deeper than without them.
TEST(WheelSolver, SlopeBearingIsTheLevelWheelOnTheHandScaledModuli) {
  for (const TerrainParams& terrain : {KrcCgsDry0605(), KrcFgsDry0605(), KrcFgsWet0605()}) {
    const WheelModel level(terrain, FedAlphaTire(), kFedClearance);
    const WheelModel on(terrain, FedAlphaTire(), kFedClearance, HansenSlopeBearing());
    for (double slope_deg : {-20.0, 8.0, 20.0}) {
      const double slope = slope_deg * testing::kDeg;
      const WheelModel scaled(HandScaledModuli(terrain, slope), FedAlphaTire(), kFedClearance);
      for (double slip : {0.05, 0.5}) {
        SCOPED_TRACE(terrain.id + ", slope " + std::to_string(slope_deg) + " deg, slip " +
                     std::to_string(slip));
        const WheelResult first = scaled.Solve(kFedWheelLoad, slip);
        for (const RutState& rut : {RutState{}, first.rut}) {
          const WheelResult w = on.SolveOnSlope(kFedWheelLoad, slip, slope, rut);
          const WheelResult by_hand = scaled.Solve(kFedWheelLoad, slip, rut);
          ASSERT_EQ(w.status, WheelStatus::kOk);
          EXPECT_EQ(w.mode, by_hand.mode);
          EXPECT_NEAR(w.sinkage_m, by_hand.sinkage_m, 1e-9);
          EXPECT_NEAR(w.drawbar_N, by_hand.drawbar_N, 1e-6 * kFedWheelLoad);
          EXPECT_NEAR(w.resistance_N, by_hand.resistance_N, 1e-6 * kFedWheelLoad);
          EXPECT_NEAR(w.rut.pu_Pa, by_hand.rut.pu_Pa, 1e-6 * by_hand.rut.pu_Pa);
        }
        const WheelResult w = on.SolveOnSlope(kFedWheelLoad, slip, slope);
        EXPECT_GT(w.sinkage_m, level.Solve(kFedWheelLoad, slip).sinkage_m);
      }
    }
  }
}

// Without the option the slope is not used; with it, level ground is the
// level-ground wheel bit for bit (factors exactly 1, nothing recomputed).
TEST(WheelSolver, SlopeBearingOffOrOnLevelGroundChangesNothing) {
  for (const TerrainParams& terrain : {KrcCgsDry0605(), KrcFgsDry0605(), KrcFgsWet0605()}) {
    const WheelModel off(terrain, FedAlphaTire(), kFedClearance);
    const WheelModel on(terrain, FedAlphaTire(), kFedClearance, HansenSlopeBearing());
    for (double slip : {-0.3, 0.0, 0.2, 1.0}) {
      SCOPED_TRACE(terrain.id + ", slip " + std::to_string(slip));
      const WheelResult reference = off.Solve(kFedWheelLoad, slip);
      ExpectSameResult(off.SolveOnSlope(kFedWheelLoad, slip, 25.0 * testing::kDeg), reference);
      ExpectSameResult(on.SolveOnSlope(kFedWheelLoad, slip, 0.0), reference);
      ExpectSameResult(on.Solve(kFedWheelLoad, slip), reference);
      const WheelResult rut = off.Solve(kFedWheelLoad, slip, reference.rut);
      ExpectSameResult(on.SolveOnSlope(kFedWheelLoad, slip, 0.0, reference.rut), rut);
    }
  }
}

// Where Hansen's g_gamma reaches 0 (tan(beta) >= 2) a soil without kc has no
// bearing: immobilised, finite numbers; a Bekker soil keeps its g_c kc/b term.
TEST(WheelSolver, SlopeBearingWithoutBearingIsImmobilisedWithFiniteNumbers) {
  const double steep = std::atan(2.0) + 0.01;
  const WheelModel keq(KrcFgsDry0605(), FedAlphaTire(), kFedClearance, HansenSlopeBearing());
  const WheelModel bekker(KrcCgsDry0605(), FedAlphaTire(), kFedClearance, HansenSlopeBearing());
  for (double slip : {-1.0, 0.0, 0.5, 1.0}) {
    const WheelResult w = keq.SolveOnSlope(kFedWheelLoad, slip, steep);
    EXPECT_TRUE(AllFinite(w));
    EXPECT_EQ(w.status, WheelStatus::kImmobilisedBelly);
    const WheelResult b = bekker.SolveOnSlope(kFedWheelLoad, slip, -steep);
    EXPECT_TRUE(AllFinite(b));
  }
}

}  // namespace
}  // namespace terramob
