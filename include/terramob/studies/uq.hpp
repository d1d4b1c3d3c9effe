#pragma once
/// Monte Carlo Go probability per terrain unit (FORMATS.md P3 + P4): the terrain
/// parameters and the slope of each unit are drawn about the unit's own
/// values (uncertainty_reader.hpp) and every sample is judged with
/// EvaluateGoNoGo (go_nogo.hpp) at the slip limit. One result per unit:
/// the fraction of samples that go (rule and equilibrium) and quantiles of
/// the rule's (DP/W)_slope.
///
/// Sampling. No silent loss (FitUncertainty): a parameter the unit's
/// terrain does not use (e.g. kphi of a keq-form soil) is an InputError
/// naming the unit, unless its row says when_unused = skip (then it is not
/// drawn for that unit and the run notes it); a relative spread about a
/// zero value is an InputError either way. Each parameter drawn: one
/// standard normal score z per input drawn (Box-Muller, StandardNormal, in
/// the order of the inputs), correlated by the problem's Gaussian copula
/// (z <- L z, L the lower Cholesky factor of the correlation matrix of the
/// inputs drawn) when it has one, then the value from its marginal
/// (marginal.hpp, resolved about the unit's value v0): normal
/// v = v0 + cv |v0| z, or lognormal v = v0 exp(s z - s^2/2) with
/// s^2 = ln(1 + cv^2) (mean v0 and coefficient of variation cv; the sign of
/// v0 is kept) for the uncertainty file's rows; the other laws by their
/// quantile at Phi(z). A draw
/// outside the physical range (any bound of Validate(TerrainParams): phi in
/// [0, 60) deg, n > 0, moduli >= 0, K > 0, mu in [0.01, 2], ...; |slope| <
/// 1000 %) is rejected and the whole sample drawn again: the joint law is
/// truncated to the valid region, never clamped (clamping would pile
/// probability on the bound). After kMaxDrawAttempts rejections in a row the
/// unit's status is "truncation-failed: ..." and it has no numbers.
///
/// Reproducibility. Samples are drawn in blocks of kSampleBlock; block b of
/// the unit with 0-based index u (its row in the units file) uses
/// SampleBlockEngine(seed, u, b), a std::mt19937_64 seeded by std::seed_seq
/// from (seed, u, b). Blocks are independent of the thread that runs them
/// and results are combined in a fixed order, so the output does not depend
/// on --threads. Uniforms come from UnitUniform (doe.hpp), normals from our
/// own Box-Muller (std:: distributions differ between standard libraries).
///
/// Quantiles: type 7 of Hyndman and Fan (1996) (linear interpolation of the
/// order statistics, R's and NumPy's default) over all samples, a sample
/// whose level state is not mobile ranking below every mobile one (its
/// coefficient does not exist: the vehicle does not move). A quantile that
/// falls on such a sample is left empty. So q10 >= 0 exactly when at least
/// about 90 % of the samples go by the rule.
///
/// Speed (UqOptions::speed, docs/MODEL.md S7): each sample's speed-made-good
/// uphill at its slope (ComputeSpeedMadeGood with the unit's ride and speed
/// limits, at the Go/NoGo slip limit, sharing the sample's Go/NoGo slope
/// state: no state is solved twice), NoGo samples at 0. p_go_speed is the
/// fraction GO at the cut-off; the speed at confidence c is the
/// ConfidenceRank(c, M)-th largest of the M speeds (no interpolation), so it
/// is > 0 exactly when at least ceil(c M) samples move, and >= the cut-off
/// exactly when p_go_speed >= c. The speed uses no random numbers: the
/// samples, and every other number of the row, are those of a run without it.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "terramob/model/parameter_uncertainty.hpp"
#include "terramob/model/terrain.hpp"
#include "terramob/model/vehicle.hpp"
#include "terramob/model/vehicle_options.hpp"
#include "terramob/products/go_nogo.hpp"
#include "terramob/studies/marginal.hpp"

namespace terramob {

/// Samples per block (the unit of work and of seeding).
inline constexpr std::uint64_t kSampleBlock = 256;
/// Rejected draws in a row before a unit is "truncation-failed".
inline constexpr int kMaxDrawAttempts = 1000;
/// Largest --samples accepted (8 bytes are kept per sample of a unit, 16
/// with the speed).
inline constexpr std::uint64_t kMaxSamples = 100000000;

/// A standard normal deviate: Box-Muller z = sqrt(-2 ln(1 - u1)) cos(2 pi u2)
/// with u1, u2 from UnitUniform (Box and Muller 1958).
double StandardNormal(std::mt19937_64& engine);

/// The engine of sample block `block` of unit `unit_index`: std::mt19937_64
/// seeded with std::seed_seq of the 32-bit halves of (seed, unit_index, block).
std::mt19937_64 SampleBlockEngine(std::uint64_t seed, std::uint64_t unit_index,
                                  std::uint64_t block);

/// The rank k of the speed at confidence c among M samples (S7): the k-th
/// largest, k = ceil(c M) in [1, M], with c M rounded down by 1e-12 of
/// itself first so that a decimal level such as 0.3 (0.3 x 10 =
/// 3.0000000000000004 in binary) gives the integer it means.
/// Pre: c in (0, 1], M >= 1.
std::uint64_t ConfidenceRank(double confidence, std::uint64_t samples);

/// Type-7 quantile of sorted values (ascending) at probability p in [0, 1].
/// Pre: `sorted` not empty. -inf entries give nullopt when the quantile
/// touches them.
std::optional<double> SampleQuantile(const std::vector<double>& sorted, double p);

/// Whether an uncertainty spreads a unit's value (FORMATS.md "Uncertainty
/// file (uq)", no silent loss).
enum class UncertaintyFit {
  kApplies,
  /// The unit's terrain does not use the parameter: it has no value for it
  /// (kphi on a keq-form soil, keq on a Bekker-form one, a bevameter column
  /// on a cone-index terrain or the reverse, k0 without repetitive-loading
  /// data, ...), or the value is one the model ignores there (i0 off a hard
  /// surface, n1 on a hard surface or a cone-index terrain).
  kUnused,
  /// A relative spread (cv > 0) about a nominal value of 0 (slope_pct = 0,
  /// c_kPa = 0, ...): it would spread nothing.
  kZeroValue,
};

/// How `uncertainty` fits a unit of `terrain` and slope_pct; *why (not
/// null) says why it does not, and what to use instead where there is
/// something (e.g. "terrain 'X' is keq-form (...): use keq_kN_per_m^(n+2)").
UncertaintyFit FitUncertainty(const TerrainParams& terrain, double slope_pct,
                              const ParameterUncertainty& uncertainty, std::string* why);

/// Throws InputError "UNIT: FILE:LINE: field 'parameter' = 'P': expected
/// ..." (FILE:LINE the uncertainty's) for the first uncertainty that is
/// kZeroValue, or kUnused without skip_when_unused; `unit` names the unit
/// (its id, and its file and line when known). Returns a note for each
/// uncertainty skipped (kUnused with skip_when_unused): "FILE:LINE:
/// parameter 'P' (when_unused = skip) not drawn: WHY".
std::vector<std::string> CheckUncertaintiesApply(
    const std::string& unit, const TerrainParams& terrain, double slope_pct,
    const std::vector<ParameterUncertainty>& uncertainties);

/// Draws samples of one unit (see the header comment).
class UnitSampler {
 public:
  /// `terrain` validated, |slope_pct| < 1000. Throws InputError as
  /// CheckUncertaintiesApply (the unit unnamed: callers check first to name
  /// it); an uncertainty it skips is not drawn.
  UnitSampler(const TerrainParams& terrain, double slope_pct,
              const std::vector<ParameterUncertainty>& uncertainties);

  /// True when at least one terrain parameter is drawn (else only the slope).
  bool terrain_varies() const { return terrain_varies_; }

  /// One valid sample into *terrain and *slope_pct; false after
  /// kMaxDrawAttempts rejections in a row, with the last reason in *why.
  /// *rejected (when not null) gets the draws rejected before the one kept.
  bool Draw(std::mt19937_64& engine, TerrainParams* terrain, double* slope_pct, std::string* why,
            int* rejected = nullptr) const;

  /// The values a sample drew, one per uncertainty given to the
  /// constructor (in its order, file units): nullopt for one not drawn for
  /// this unit (when_unused = skip).
  std::vector<std::optional<double>> DrawnValues(const TerrainParams& terrain,
                                                 double slope_pct) const;

  /// A terrain parameter this sampler draws, by the values of its law at the
  /// normal scores -1 and +1 (file units): the spread a sample's level state
  /// is predicted over (level_start.hpp).
  struct TerrainSpread {
    std::size_t index = 0;  ///< the column's index in TerrainNumericColumns()
    double below = 0.0;     ///< the law's value at the score -1
    double above = 0.0;     ///< the law's value at the score +1
  };
  /// The terrain parameters drawn (not the slope), in the order of the
  /// constructor's uncertainties.
  std::vector<TerrainSpread> TerrainSpreads() const;

  /// True when a terrain from Draw is the unit's own: every terrain
  /// parameter drew the unit's value (a cv of 0 does), which Draw then leaves
  /// as the unit had it, to the last bit.
  bool IsUnitTerrain(const TerrainParams& drawn) const;

 private:
  struct Varied {
    std::string column;  ///< terrain column, or slope_pct
    bool is_slope = false;
    Marginal marginal;        ///< resolved about the unit's value
    std::size_t source = 0;   ///< its index among the constructor's uncertainties
    double unit_value = 0.0;  ///< the unit's value (file units)
    std::size_t index = 0;    ///< a terrain column's index in TerrainNumericColumns()
  };

  TerrainParams terrain_;
  double slope_pct_ = 0.0;
  std::vector<Varied> varied_;
  std::vector<double>
      lower_;  ///< the copula's lower Cholesky factor over varied_; empty: independent
  std::size_t uncertainty_count_ = 0;
  bool terrain_varies_ = false;
};

struct UqOptions {
  std::uint64_t samples = 1000;     ///< M samples per unit, in [1, kMaxSamples]
  std::uint64_t seed = 0;           ///< the seed of every unit's streams
  int threads = 0;                  ///< <= 0: std::thread::hardware_concurrency()
  double slip_limit = kGoNoGoSlip;  ///< [-] Go/NoGo slip limit, (0, 1]
  /// Speed-made-good per sample (S7; the vehicle needs a [powertrain]).
  bool speed = false;
  double cutoff_m_per_s = 0.0;  ///< [m/s] go_speed cut-off (S6), finite, >= 0
  /// Confidence levels of the speeds, each in (0, 1], no two with the same
  /// column name (ConfidenceName).
  std::vector<double> confidences = {0.1, 0.5, 0.9};
  /// Keep every sample's inputs and outputs in UqResult::sample_details
  /// (uq --samples-out).
  bool keep_samples = false;
};

/// Throws InputError naming the field (--samples, slip_limit, --cutoff-kmh,
/// --confidence) when an option is out of range.
void Validate(const UqOptions& options);

/// The name of confidence level c in column names: 100 c with up to ten
/// significant digits, e.g. "10" for 0.1, "97.5" for 0.975.
std::string ConfidenceName(double confidence);

/// One unit to sample.
struct UqUnit {
  std::string unit_id;
  TerrainParams terrain;                       ///< validated
  double slope_pct = 0.0;                      ///< [%] uphill positive
  std::optional<double> rms_m = std::nullopt;  ///< [m] roughness, for the ride limit (S4)
  std::optional<double> speed_limit_m_per_s = std::nullopt;  ///< [m/s] the unit's speed limit (S4)
  std::string terrain_id = "";  ///< the database id, or "inline" (written as given)
};

/// What became of a unit's samples.
enum class UqFailure {
  kNone,              ///< every sample evaluated
  kInvalidTerrain,    ///< the model refuses the unit's (or a sample's) terrain, e.g. no K_cm
  kTruncationFailed,  ///< almost no draw lies inside the physical range
};
/// "invalid-terrain", "truncation-failed" ("" for kNone).
const char* ToString(UqFailure failure);

struct UqStatus {
  UqFailure failure = UqFailure::kNone;
  std::string message;  ///< the failure's message
  /// Samples that were not mobile, by VehicleStatus (index kOk unused).
  std::array<std::uint64_t, kVehicleStatusCount> not_mobile{};

  bool ok() const;  ///< no failure and every sample mobile
};
/// "ok"; or the samples that were not mobile, counted by status, e.g.
/// "immobilised-hub:12;not-converged:1"; or "invalid-terrain: MESSAGE";
/// or "truncation-failed: MESSAGE".
std::string ToString(const UqStatus& status);

/// One sample's inputs and outputs (UqOptions::keep_samples).
struct UqSample {
  std::vector<std::optional<double>> values;  ///< UnitSampler::DrawnValues
  double slope_pct = 0.0;                     ///< [%] the sample's slope
  int rejected = 0;                           ///< draws rejected before it (truncation)
  bool go_rule = false;
  bool go_equilibrium = false;
  std::optional<double> dp_coeff_slope_rule;         ///< [-] when the level state is mobile
  std::optional<double> dp_coeff_slope_equilibrium;  ///< [-] when a slope state is mobile
  VehicleStatus status = VehicleStatus::kOk;         ///< GoNoGoResult::status
  std::optional<double> speed_m_per_s;               ///< [m/s] with the speed
  bool go_speed = false;                             ///< with the speed
};

struct UqResult {
  std::string unit_id;
  std::string terrain_id;                    ///< UqUnit::terrain_id
  double slope_pct = 0.0;                    ///< [%] the unit's own slope
  std::uint64_t samples = 0;                 ///< samples evaluated (0 when the unit failed)
  std::optional<double> p_go_rule;           ///< [-] fraction GO by the NWVPM rule
  std::optional<double> p_go_equilibrium;    ///< [-] fraction GO by V3 on the slope
  std::optional<double> dp_coeff_slope_q10;  ///< [-] quantiles of the rule's (DP/W)_slope
  std::optional<double> dp_coeff_slope_q50;
  std::optional<double> dp_coeff_slope_q90;
  UqStatus status;
  /// With UqOptions::speed: fraction GO at the cut-off (S6), and the speeds
  /// [m/s] at UqOptions::confidences (S7); nullopt / empty otherwise and
  /// when the unit failed.
  std::optional<double> p_go_speed;
  std::vector<double> speed_at_confidence_m_per_s;
  /// [-] quantiles of the samples' equilibrium (DP/W)_slope (D(alpha), from
  /// a mobile slope state; a sample without one ranks below every other).
  std::optional<double> dp_coeff_slope_equilibrium_q10;
  std::optional<double> dp_coeff_slope_equilibrium_q50;
  std::optional<double> dp_coeff_slope_equilibrium_q90;
  /// Samples drawn again at least once (truncation to the physical range),
  /// and draws rejected in all; nullopt when the unit failed.
  std::optional<std::uint64_t> samples_resampled;
  std::optional<std::uint64_t> draws_rejected;
  /// Every sample, in order (UqOptions::keep_samples; empty when the unit failed).
  std::vector<UqSample> sample_details;
};

/// The Wilson score interval (Wilson 1927, "Probable inference, the law of
/// succession, and statistical inference", J. Amer. Statist. Assoc. 22,
/// 209-212) of a binomial proportion p observed in n trials at the normal
/// quantile z: (p + z^2/2n +- z sqrt(p (1 - p)/n + z^2/4n^2)) / (1 + z^2/n),
/// clamped to [0, 1]. Pre: n >= 1, p in [0, 1].
std::pair<double, double> WilsonInterval(double p, std::uint64_t n, double z);
/// z of a two-sided 95 % interval: the 0.975 quantile of the standard normal.
inline constexpr double kZ95 = 1.959963984540054;

/// Monte Carlo of `units` (their indices in the units file are
/// first_index, first_index + 1, ...), the sample blocks of all of them
/// shared by the threads. Results in the order of `units`. Throws
/// InputError for options out of range.
std::vector<UqResult> EvaluateUnitsUncertainty(
    const VehicleParams& vehicle, const VehicleOptions& model_options,
    const std::vector<UqUnit>& units, std::uint64_t first_index,
    const std::vector<ParameterUncertainty>& uncertainties, const UqOptions& options);

}  // namespace terramob
