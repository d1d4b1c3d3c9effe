#include "terramob/studies/uq.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>

#include "core/number_format.hpp"
#include "studies/level_start.hpp"
#include "terramob/core/error.hpp"
#include "terramob/model/terrain_columns.hpp"
#include "terramob/numerics/parallel_for.hpp"
#include "terramob/products/speed_made_good.hpp"
#include "terramob/studies/doe.hpp"
#include "terramob/studies/marginal.hpp"
#include "terramob/vehicle/vehicle_solver.hpp"

namespace terramob {
namespace {

constexpr double kMaxAbsSlopePct = 1000.0;             // as go_nogo.hpp: (-1000, 1000) %
constexpr double kTwoPi = 6.283185307179586476925287;  // 2 pi
// Samples per drawn terrain parameter from which a unit's samples start
// from the predicted state (PrepareUnit, level_start.hpp).
constexpr std::uint64_t kSamplesPerStartParameter = 10;

bool IsConeIndexColumn(const std::string& column) {
  const std::vector<std::string>& cone = ConeIndexNumericColumns();
  return std::find(cone.begin(), cone.end(), column) != cone.end();
}

// Why `terrain` does not use terrain column `column`, with what to use
// instead where there is something; "" when it uses it.
// The unit's value of `column` (file units), the slope for slope_pct.
std::optional<double> NominalValue(const TerrainParams& terrain, double slope_pct,
                                   const std::string& column) {
  if (column == kSlopeColumn) return slope_pct;
  return GetTerrainField(terrain, column);
}

std::string UnusedTerrainParameter(const TerrainParams& terrain, const std::string& column) {
  const std::string id = terrain.id.empty() ? "the unit's terrain" : "terrain '" + terrain.id + "'";
  const PressureSinkageForm form = terrain.Form();
  const bool hard = form == PressureSinkageForm::kHardSurface;
  const bool cone = form == PressureSinkageForm::kConeIndex;
  if (GetTerrainField(terrain, column)) {  // set, but some are ignored where they do not apply
    if (column == "i0" && !hard) {
      return id +
             " is not a hard surface, and i0 is the slip constant of the "
             "hard-surface thrust curve only (MODEL.md T6)";
    }
    if (column == "n1" && (hard || cone)) {
      return id + " is " + (hard ? "a hard surface" : "a cone-index terrain") +
             ", which has no sinkage exponent to add n1 to (MODEL.md T5)";
    }
    return "";
  }
  if (cone && !IsConeIndexColumn(column)) {
    return id +
           " is a cone-index terrain (MODEL.md C1): use the cone-index values it "
           "gives (rci_kPa, ci_kPa, ri, G_kPa_per_m)";
  }
  if (form == PressureSinkageForm::kEquivalent &&
      (column == "kc_kN_per_m^(n+1)" || column == "kphi_kN_per_m^(n+2)")) {
    return id + " is keq-form (p = keq z^n, MODEL.md T1'): use keq_kN_per_m^(n+2)";
  }
  if (form == PressureSinkageForm::kBekker && column == "keq_kN_per_m^(n+2)") {
    return id +
           " is Bekker-form (p = (kc/b + kphi) z^n, MODEL.md T1): use "
           "kc_kN_per_m^(n+1) and kphi_kN_per_m^(n+2)";
  }
  return id + " has no " + column + ": " + MissingTerrainFieldMeaning(terrain, column);
}

// What one block of samples found.
struct BlockTally {
  std::uint64_t go_rule = 0;
  std::uint64_t go_equilibrium = 0;
  std::uint64_t go_speed = 0;
  std::array<std::uint64_t, kVehicleStatusCount> not_mobile{};  ///< samples by GoNoGoResult::status
  std::uint64_t resampled = 0;           ///< samples drawn again at least once
  std::uint64_t rejected = 0;            ///< draws rejected
  UqFailure failure = UqFailure::kNone;  ///< a draw or a model failed
  std::string why;                       ///< its message
};

// One unit in flight.
struct UnitWork {
  const UqUnit* unit = nullptr;
  std::uint64_t index = 0;              ///< row in the units file, 0-based
  std::unique_ptr<VehicleModel> model;  ///< the unit's own terrain
  SlopeHoldLevel level;                 ///< its level states at the slip limit
  std::unique_ptr<UnitSampler> sampler;
  LevelStart level_start;  ///< where a sample's level state starts, when the terrain varies
  std::string invalid;     ///< the model's refusal of the unit's terrain, if any
  std::vector<double> dp;  ///< the rule's (DP/W)_slope per sample, -inf when not mobile
  std::vector<double> dp_equilibrium;  ///< D(alpha) per sample, -inf when no slope state is mobile
  std::vector<UqSample> details;       ///< with UqOptions::keep_samples
  std::vector<double> speed;           ///< [m/s] v_smg per sample, 0 when NoGo (with the speed)
  UnitSpeedLimits limits;              ///< the unit's ride and speed limits (with the speed)
  std::vector<BlockTally> blocks;
};

// What the runs share: the vehicle, its model options and, with the speed,
// its powertrain.
struct UqContext {
  const VehicleParams& vehicle;
  const VehicleOptions& model_options;
  const UqOptions& options;
  const SpeedVehicle* speed;  ///< null without the speed
  /// The options of a drawn sample's model: model_options without the
  /// nested start (nested_start.hpp). A sample's level solve starts from the
  /// unit's state carried to its terrain (level_start.hpp), so the coarse
  /// model would only be built, never used (+1.7 % on the 10^6 samples,
  /// docs/PERFORMANCE.md "The nested start").
  VehicleOptions sample_options;
};

void PrepareUnit(const UqContext& context, const std::vector<ParameterUncertainty>& uncertainties,
                 UnitWork* work) {
  const UqOptions& options = context.options;
  try {
    work->model =
        std::make_unique<VehicleModel>(context.vehicle, work->unit->terrain, context.model_options);
  } catch (const InputError& e) {
    work->invalid = e.what();
    return;
  }
  work->level = SolveGoNoGoLevel(*work->model, options.slip_limit);
  work->sampler =
      std::make_unique<UnitSampler>(work->unit->terrain, work->unit->slope_pct, uncertainties);
  // The predicted start costs 2 level solves per drawn terrain parameter
  // and saves about a quarter of each sample's level solve (measured with 3
  // parameters: +1.4 % at 20 samples, -10.9 % at 200; docs/PERFORMANCE.md):
  // below kSamplesPerStartParameter samples per parameter the samples
  // start from the nominal state itself.
  const std::vector<UnitSampler::TerrainSpread> spreads = work->sampler->TerrainSpreads();
  if (!spreads.empty() && options.samples >= kSamplesPerStartParameter * spreads.size()) {
    work->level_start = LevelStart(context.vehicle, context.model_options, work->unit->terrain,
                                   work->level.at_limit, options.slip_limit, spreads);
  } else {
    work->level_start = LevelStart(work->level.at_limit);
  }
  work->dp.assign(static_cast<std::size_t>(options.samples), 0.0);
  work->dp_equilibrium.assign(static_cast<std::size_t>(options.samples), 0.0);
  if (options.keep_samples) work->details.assign(static_cast<std::size_t>(options.samples), {});
  if (context.speed) {
    work->speed.assign(static_cast<std::size_t>(options.samples), 0.0);
    work->limits = context.speed->Limits(work->unit->rms_m, work->unit->speed_limit_m_per_s);
  }
  work->blocks.assign(static_cast<std::size_t>((options.samples + kSampleBlock - 1) / kSampleBlock),
                      BlockTally{});
}

// What one sample gives.
struct SampleOutcome {
  GoNoGoResult go;
  bool level_mobile = false;  ///< its level state (the rule's coefficient) exists
  SpeedResult speed;          ///< with the speed
};

// The Go/NoGo of a sample on `model` from its level state, and with the
// speed its speed-made-good sharing the Go/NoGo slope state.
void JudgeSample(const UqContext& context, const UnitWork& work, const VehicleModel& model,
                 const SlopeHoldLevel& level, double slope_pct, SampleOutcome* out) {
  out->level_mobile = level.at_limit.status == VehicleStatus::kOk;
  if (!context.speed) {
    out->go = EvaluateGoNoGo(model, level, slope_pct);
    return;
  }
  VehicleState slope;
  out->go = EvaluateGoNoGo(model, level, slope_pct, &slope);
  SpeedOptions speed_options;
  speed_options.slip_limit = context.options.slip_limit;
  speed_options.cutoff_m_per_s = context.options.cutoff_m_per_s;
  // Shared only from a mobile level state (speed_made_good.hpp).
  out->speed = ComputeSpeedMadeGood(model, *context.speed, slope_pct, work.limits, speed_options,
                                    out->level_mobile ? &slope : nullptr);
}

void EvaluateSample(const UqContext& context, const UnitWork& work, const TerrainParams& terrain,
                    double slope_pct, SampleOutcome* out) {
  if (!work.sampler->terrain_varies() || work.sampler->IsUnitTerrain(terrain)) {
    JudgeSample(context, work, *work.model, work.level, slope_pct, out);
    return;
  }
  const VehicleModel model(context.vehicle, terrain, context.sample_options);
  // As EvaluateGoNoGo(model, slope_pct, slip_limit), keeping the level
  // states, started from the unit's nominal state carried to the drawn
  // terrain (level_start.hpp: the same within the solver tolerances; every
  // thread and rank starts from the same state).
  VehicleState start;
  work.level_start.Predict(terrain, &start);
  const SlopeHoldLevel level = SolveGoNoGoLevel(model, context.options.slip_limit, start);
  JudgeSample(context, work, model, level, slope_pct, out);
}

void RunBlock(const UqContext& context, std::size_t block, UnitWork* work) {
  const UqOptions& options = context.options;
  BlockTally& tally = work->blocks[block];
  std::mt19937_64 engine = SampleBlockEngine(options.seed, work->index, block);
  const std::uint64_t begin = block * kSampleBlock;
  const std::uint64_t end = std::min(begin + kSampleBlock, options.samples);
  TerrainParams terrain;
  double slope_pct = 0.0;
  for (std::uint64_t s = begin; s < end; ++s) {
    int rejected = 0;
    if (!work->sampler->Draw(engine, &terrain, &slope_pct, &tally.why, &rejected)) {
      tally.failure = UqFailure::kTruncationFailed;
      return;
    }
    tally.resampled += rejected > 0;
    tally.rejected += static_cast<std::uint64_t>(rejected);
    SampleOutcome sample;
    try {
      EvaluateSample(context, *work, terrain, slope_pct, &sample);
    } catch (const InputError& e) {
      tally.failure = UqFailure::kInvalidTerrain;
      tally.why = e.what();
      return;
    }
    const GoNoGoResult& go = sample.go;
    tally.go_rule += go.go_rule;
    tally.go_equilibrium += go.go_equilibrium;
    if (go.status != VehicleStatus::kOk) ++tally.not_mobile[static_cast<std::size_t>(go.status)];
    // The rule's coefficient exists when the level state is mobile.
    constexpr double kNotMobile = -std::numeric_limits<double>::infinity();
    const auto k = static_cast<std::size_t>(s);
    work->dp[k] = sample.level_mobile ? go.dp_coeff_slope_rule : kNotMobile;
    // As batch and gonogo: D(alpha) only from a mobile slope state.
    const bool slope_mobile = go.status_equilibrium == VehicleStatus::kOk;
    work->dp_equilibrium[k] = slope_mobile ? go.dp_coeff_slope_equilibrium : kNotMobile;
    if (context.speed) {
      tally.go_speed += sample.speed.go;
      work->speed[k] = sample.speed.speed_m_per_s;  // 0 when NoGo
    }
    if (options.keep_samples) {
      UqSample& detail = work->details[k];
      detail.values = work->sampler->DrawnValues(terrain, slope_pct);
      detail.slope_pct = slope_pct;
      detail.rejected = rejected;
      detail.go_rule = go.go_rule;
      detail.go_equilibrium = go.go_equilibrium;
      if (sample.level_mobile) detail.dp_coeff_slope_rule = go.dp_coeff_slope_rule;
      if (slope_mobile) detail.dp_coeff_slope_equilibrium = go.dp_coeff_slope_equilibrium;
      detail.status = go.status;
      if (context.speed) {
        detail.speed_m_per_s = sample.speed.speed_m_per_s;
        detail.go_speed = sample.speed.go;
      }
    }
  }
}

UqResult Summarise(UnitWork* work, const UqOptions& options) {
  UqResult r;
  r.unit_id = work->unit->unit_id;
  r.terrain_id = work->unit->terrain_id;
  r.slope_pct = work->unit->slope_pct;
  if (!work->invalid.empty()) {
    r.status.failure = UqFailure::kInvalidTerrain;
    r.status.message = work->invalid;
    return r;
  }
  std::uint64_t go_rule = 0, go_equilibrium = 0, go_speed = 0, resampled = 0, rejected = 0;
  std::array<std::uint64_t, kVehicleStatusCount> not_mobile{};
  for (const BlockTally& tally : work->blocks) {
    if (tally.failure != UqFailure::kNone) {  // the first failed block, in block order
      r.status.failure = tally.failure;
      r.status.message = tally.why;
      return r;
    }
    go_rule += tally.go_rule;
    go_equilibrium += tally.go_equilibrium;
    go_speed += tally.go_speed;
    resampled += tally.resampled;
    rejected += tally.rejected;
    for (std::size_t k = 0; k < kVehicleStatusCount; ++k) not_mobile[k] += tally.not_mobile[k];
  }
  const double m = static_cast<double>(options.samples);
  r.samples = options.samples;
  r.p_go_rule = static_cast<double>(go_rule) / m;
  r.p_go_equilibrium = static_cast<double>(go_equilibrium) / m;
  std::sort(work->dp.begin(), work->dp.end());
  r.dp_coeff_slope_q10 = SampleQuantile(work->dp, 0.1);
  r.dp_coeff_slope_q50 = SampleQuantile(work->dp, 0.5);
  r.dp_coeff_slope_q90 = SampleQuantile(work->dp, 0.9);
  std::sort(work->dp_equilibrium.begin(), work->dp_equilibrium.end());
  r.dp_coeff_slope_equilibrium_q10 = SampleQuantile(work->dp_equilibrium, 0.1);
  r.dp_coeff_slope_equilibrium_q50 = SampleQuantile(work->dp_equilibrium, 0.5);
  r.dp_coeff_slope_equilibrium_q90 = SampleQuantile(work->dp_equilibrium, 0.9);
  r.samples_resampled = resampled;
  r.draws_rejected = rejected;
  r.sample_details = std::move(work->details);
  if (!work->speed.empty()) {  // S7: the ConfidenceRank-th largest speed
    r.p_go_speed = static_cast<double>(go_speed) / m;
    std::sort(work->speed.begin(), work->speed.end());
    for (double c : options.confidences) {
      const std::uint64_t k = ConfidenceRank(c, options.samples);
      r.speed_at_confidence_m_per_s.push_back(
          work->speed[static_cast<std::size_t>(options.samples - k)]);
    }
  }
  r.status.not_mobile = not_mobile;
  return r;
}

}  // namespace

const char* ToString(UqFailure failure) {
  switch (failure) {
    case UqFailure::kNone:
      return "";
    case UqFailure::kInvalidTerrain:
      return "invalid-terrain";
    case UqFailure::kTruncationFailed:
      return "truncation-failed";
  }
  return "";
}

bool UqStatus::ok() const {
  if (failure != UqFailure::kNone) return false;
  for (std::uint64_t count : not_mobile) {
    if (count != 0) return false;
  }
  return true;
}

std::string ToString(const UqStatus& status) {
  if (status.failure != UqFailure::kNone) {
    return std::string(ToString(status.failure)) + ": " + status.message;
  }
  std::string text;
  for (std::size_t k = 0; k < kVehicleStatusCount; ++k) {
    if (status.not_mobile[k] == 0) continue;
    text += (text.empty() ? "" : ";") + std::string(ToString(static_cast<VehicleStatus>(k))) + ":" +
            std::to_string(status.not_mobile[k]);
  }
  return text.empty() ? "ok" : text;
}

void Validate(const UqOptions& options) {
  if (options.samples < 1 || options.samples > kMaxSamples) {
    ThrowBadOption("UqOptions::samples", std::to_string(options.samples),
                   "a number of samples in [1, " + std::to_string(kMaxSamples) + "]");
  }
  if (!(options.slip_limit > 0.0 && options.slip_limit <= 1.0)) {
    ThrowBadOption("UqOptions::slip_limit", options.slip_limit, "a slip in (0, 1]");
  }
  if (!(options.cutoff_m_per_s >= 0.0 && std::isfinite(options.cutoff_m_per_s))) {
    ThrowBadOption("UqOptions::cutoff_m_per_s", options.cutoff_m_per_s, "a finite speed >= 0 m/s");
  }
  if (options.speed && options.confidences.empty()) {
    ThrowBadOption("UqOptions::confidences", "", "at least one confidence level in (0, 1]");
  }
  for (std::size_t k = 0; k < options.confidences.size(); ++k) {
    const double c = options.confidences[k];
    if (!(c > 0.0 && c <= 1.0)) {
      ThrowBadOption("UqOptions::confidences", c, "confidence levels in (0, 1]");
    }
    for (std::size_t j = 0; j < k; ++j) {
      if (ConfidenceName(options.confidences[j]) == ConfidenceName(c)) {
        ThrowBadOption("UqOptions::confidences", c,
                       "distinct confidence levels (" + FormatNumber(options.confidences[j]) +
                           " gives the same column, speed_kmh_c" + ConfidenceName(c) + ")");
      }
    }
  }
}

std::string ConfidenceName(double confidence) { return FormatSignificant(100.0 * confidence, 10); }

std::uint64_t ConfidenceRank(double confidence, std::uint64_t samples) {
  const double cm = confidence * static_cast<double>(samples);
  const double k = std::ceil(cm - 1e-12 * cm);
  return std::clamp<std::uint64_t>(static_cast<std::uint64_t>(k), 1, samples);
}

std::pair<double, double> WilsonInterval(double p, std::uint64_t n, double z) {
  const double m = static_cast<double>(n);
  const double z2 = z * z;
  const double centre = (p + z2 / (2.0 * m)) / (1.0 + z2 / m);
  const double half = z * std::sqrt(p * (1.0 - p) / m + z2 / (4.0 * m * m)) / (1.0 + z2 / m);
  // At p = 0 (1) the lower (upper) end is 0 (1) exactly; rounding would leave ~1e-18.
  return {p <= 0.0 ? 0.0 : std::max(0.0, centre - half),
          p >= 1.0 ? 1.0 : std::min(1.0, centre + half)};
}

double StandardNormal(std::mt19937_64& engine) {
  const double u1 = 1.0 - UnitUniform(engine);  // (0, 1]: the log is finite
  const double u2 = UnitUniform(engine);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

std::mt19937_64 SampleBlockEngine(std::uint64_t seed, std::uint64_t unit_index,
                                  std::uint64_t block) {
  const auto lo = [](std::uint64_t x) { return static_cast<std::uint32_t>(x & 0xffffffffu); };
  const auto hi = [](std::uint64_t x) { return static_cast<std::uint32_t>(x >> 32); };
  std::seed_seq sequence{lo(seed), hi(seed), lo(unit_index), hi(unit_index), lo(block), hi(block)};
  return std::mt19937_64(sequence);
}

std::optional<double> SampleQuantile(const std::vector<double>& sorted, double p) {
  const double h = (static_cast<double>(sorted.size()) - 1.0) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  if (std::isinf(sorted[lo])) return std::nullopt;
  const double fraction = h - static_cast<double>(lo);
  if (fraction == 0.0) return sorted[lo];
  return sorted[lo] + fraction * (sorted[hi] - sorted[lo]);
}

UncertaintyFit FitUncertainty(const TerrainParams& terrain, double slope_pct,
                              const ParameterUncertainty& uncertainty, std::string* why) {
  const std::string& column = uncertainty.parameter;
  std::optional<double> value = slope_pct;
  if (column != kSlopeColumn) {
    *why = UnusedTerrainParameter(terrain, column);
    if (!why->empty()) return UncertaintyFit::kUnused;
    value = GetTerrainField(terrain, column);
  }
  if (*value == 0.0 && IsRelativeSpread(uncertainty)) {
    if (uncertainty.pm_pct) {
      *why = "the unit's " + column + " is 0 and pm_pct " + FormatNumber(*uncertainty.pm_pct) +
             " is relative to it (" + ToString(uncertainty.distribution) +
             " on 0 +- pm_pct % of |0|): no spread would be drawn; give the unit a non-zero " +
             column + ", an absolute min and max, or leave the parameter out";
    } else {
      *why = "the unit's " + column + " is 0 and cv " + FormatNumber(uncertainty.cv) +
             " is relative to it (" + ToString(uncertainty.distribution) +
             " about 0 with sd cv x |0| = 0): no spread would be drawn; give the unit a non-zero " +
             column + " or leave the parameter out";
    }
    return UncertaintyFit::kZeroValue;
  }
  why->clear();
  return UncertaintyFit::kApplies;
}

std::vector<std::string> CheckUncertaintiesApply(
    const std::string& unit, const TerrainParams& terrain, double slope_pct,
    const std::vector<ParameterUncertainty>& uncertainties) {
  std::vector<std::string> skipped;
  std::string why;
  for (const ParameterUncertainty& u : uncertainties) {
    const UncertaintyFit fit = FitUncertainty(terrain, slope_pct, u, &why);
    if (fit == UncertaintyFit::kUnused && u.skip_when_unused) {
      skipped.push_back(FileLinePrefix(u.file, u.line) + "parameter '" + u.parameter +
                        "' (when_unused = skip) not drawn: " + why);
      continue;
    }
    if (fit == UncertaintyFit::kApplies) {
      try {  // the numbers with the unit's value define a law (e.g. its mode in [min, max])
        Marginal::Resolve(u, NominalValue(terrain, slope_pct, u.parameter));
      } catch (const InputError& e) {
        throw InputError((unit.empty() ? "" : unit + ": ") + e.what());
      }
      continue;
    }
    const std::string expected =
        fit == UncertaintyFit::kUnused
            ? "a parameter the unit's terrain uses (or when_unused = skip): " + why
            : "a non-zero value to spread relatively: " + why;
    throw InputError((unit.empty() ? "" : unit + ": ") +
                     DescribeInputError({u.file, u.line}, "parameter", u.parameter, expected));
  }
  return skipped;
}

UnitSampler::UnitSampler(const TerrainParams& terrain, double slope_pct,
                         const std::vector<ParameterUncertainty>& uncertainties)
    : terrain_(terrain), slope_pct_(slope_pct) {
  CheckUncertaintiesApply("", terrain, slope_pct, uncertainties);
  uncertainty_count_ = uncertainties.size();
  std::string why;
  std::vector<std::size_t> chosen;  // the inputs drawn, in order (the copula's rows)
  for (std::size_t k = 0; k < uncertainties.size(); ++k) {
    const ParameterUncertainty& u = uncertainties[k];
    if (FitUncertainty(terrain, slope_pct, u, &why) != UncertaintyFit::kApplies) continue;
    Varied v;
    v.source = k;
    v.column = u.parameter;
    v.is_slope = u.parameter == kSlopeColumn;
    if (!v.is_slope) terrain_varies_ = true;
    // The unit's value is set (FitUncertainty); the law is checked (CheckUncertaintiesApply).
    const std::optional<double> unit_value = NominalValue(terrain, slope_pct, u.parameter);
    v.marginal = Marginal::Resolve(u, unit_value);
    v.unit_value = *unit_value;
    if (!v.is_slope) v.index = TerrainNumericColumnIndex(u.parameter);
    varied_.push_back(v);
    chosen.push_back(k);
  }
  lower_ = CopulaFactor(uncertainties, chosen);
}

std::vector<std::optional<double>> UnitSampler::DrawnValues(const TerrainParams& terrain,
                                                            double slope_pct) const {
  std::vector<std::optional<double>> values(uncertainty_count_);
  for (const Varied& v : varied_) {
    values[v.source] =
        v.is_slope ? std::optional<double>(slope_pct) : GetTerrainField(terrain, v.column);
  }
  return values;
}

std::vector<UnitSampler::TerrainSpread> UnitSampler::TerrainSpreads() const {
  std::vector<TerrainSpread> spreads;
  for (const Varied& v : varied_) {
    if (v.is_slope) continue;
    spreads.push_back(
        {v.index, v.marginal.FromStandardNormal(-1.0), v.marginal.FromStandardNormal(1.0)});
  }
  return spreads;
}

bool UnitSampler::IsUnitTerrain(const TerrainParams& drawn) const {
  for (const Varied& v : varied_) {
    if (!v.is_slope &&
        GetTerrainFieldSiAt(drawn, v.index) != GetTerrainFieldSiAt(terrain_, v.index)) {
      return false;
    }
  }
  return true;
}

bool UnitSampler::Draw(std::mt19937_64& engine, TerrainParams* terrain, double* slope_pct,
                       std::string* why, int* rejected) const {
  for (int attempt = 0; attempt < kMaxDrawAttempts; ++attempt) {
    if (rejected) *rejected = attempt;
    *terrain = terrain_;
    *slope_pct = slope_pct_;
    std::vector<double> z(varied_.size());  // the normal scores, one per input drawn
    for (double& score : z) score = StandardNormal(engine);
    if (!lower_.empty()) ApplyLower(lower_, &z);
    for (std::size_t k = 0; k < varied_.size(); ++k) {
      const Varied& v = varied_[k];
      const double value = v.marginal.FromStandardNormal(z[k]);
      if (v.is_slope) {
        *slope_pct = value;
      } else if (value != v.unit_value) {  // the unit's value stays as it was
        SetTerrainFieldValueAt(terrain, v.index, value);
      }
    }
    if (!(std::fabs(*slope_pct) < kMaxAbsSlopePct)) {
      *why = "slope_pct = " + FormatNumber(*slope_pct) + " outside (-1000, 1000) %";
      continue;
    }
    if (!terrain_varies_) return true;
    try {
      Validate(*terrain);
      return true;
    } catch (const InputError& e) {
      *why = e.what();
    }
  }
  *why = std::to_string(kMaxDrawAttempts) +
         " draws in a row outside the physical range, the last: " + *why;
  return false;
}

std::vector<UqResult> EvaluateUnitsUncertainty(
    const VehicleParams& vehicle, const VehicleOptions& model_options,
    const std::vector<UqUnit>& units, std::uint64_t first_index,
    const std::vector<ParameterUncertainty>& uncertainties, const UqOptions& options) {
  Validate(options);
  for (const UqUnit& unit : units) {  // no silent loss, before any work
    CheckUncertaintiesApply("unit '" + unit.unit_id + "'", unit.terrain, unit.slope_pct,
                            uncertainties);
  }
  const int threads = options.threads;
  // Throws InputError (before any work) when the vehicle has no [powertrain].
  const std::optional<SpeedVehicle> speed =
      options.speed ? std::optional<SpeedVehicle>(vehicle) : std::nullopt;
  VehicleOptions sample_options = model_options;
  sample_options.nested_start = false;
  const UqContext context{vehicle, model_options, options, speed ? &*speed : nullptr,
                          sample_options};
  std::vector<UnitWork> work(units.size());
  for (std::size_t k = 0; k < units.size(); ++k) {
    work[k].unit = &units[k];
    work[k].index = first_index + k;
  }
  ParallelFor(work.size(), threads,
              [&](std::size_t k) { PrepareUnit(context, uncertainties, &work[k]); });
  std::vector<std::pair<std::size_t, std::size_t>> tasks;  // (unit, block)
  for (std::size_t k = 0; k < work.size(); ++k) {
    for (std::size_t b = 0; b < work[k].blocks.size(); ++b) tasks.emplace_back(k, b);
  }
  ParallelFor(tasks.size(), threads,
              [&](std::size_t t) { RunBlock(context, tasks[t].second, &work[tasks[t].first]); });
  std::vector<UqResult> results;
  for (UnitWork& w : work) {
    results.push_back(Summarise(&w, options));
    std::vector<double>().swap(w.dp);
    std::vector<double>().swap(w.dp_equilibrium);
    std::vector<double>().swap(w.speed);
  }
  return results;
}

}  // namespace terramob
