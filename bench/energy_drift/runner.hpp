// Running the benchmark: one run of a scene with its measurements and samples, the stability
// search by bisection, and the exact linear stability limit of the cube.
#pragma once

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <optional>
#include <pointmass/pointmass.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "format.hpp"
#include "progress.hpp"
#include "scenes.hpp"
#include "theory.hpp"

namespace energy_drift {

using pm::Algorytm;

/// One run: a scene, a scalar type, an algorithm and a time step.
struct RunSpec {
  std::string scene, scalar, purpose;  ///< purpose: "headline", "sweep", "long"
  Algorytm algorithm = Algorytm::Euler;
  double dt = 0;       ///< [s]
  double dtLabel = 0;  ///< w dt, dt / dt_predicted or steps per orbit, as the scene reports it
  std::size_t steps = 0;
  std::size_t samples = 400;
};

/// The ledger terms of one sample [J].
struct LedgerRow {
  double kinetic = 0, potential = 0, dissipatedSprings = 0, dissipatedDrag = 0,
         dissipatedContacts = 0, workExternal = 0, workGrab = 0, workUser = 0, workKinematic = 0,
         residual = 0;
};

template <typename T>
LedgerRow ReadLedger(const pm::TBilansEnergii<T, 3>& ledger) {
  const pm::TSkladnikiBilansu<T, 3>& s = ledger.Skladniki();
  return {double(s.kinetyczna),
          double(s.potencjalna),
          double(s.template Rozproszona<pm::TSprezyny>()),
          double(s.template Rozproszona<pm::TOporLiniowy>()),
          double(s.rozproszonaKontaktami),
          double(s.pracaZewnetrzna),
          double(s.template Praca<pm::TChwyt>()),
          double(s.template Praca<pm::TSilaUzytkownika>()),
          double(s.pracaKinematyczna),
          double(ledger.Niedomkniecie())};
}

/// One sample of a run: the state every spec.steps / spec.samples steps.
struct Sample {
  const RunSpec* spec = nullptr;
  std::size_t step = 0;
  double t = 0, energy = 0, rel = 0;  ///< [s], [J], dE / energyScale
  double windowMax = 0;               ///< max |rel| since the previous sample
  double positionError = NAN;         ///< [m]; NaN where there is no exact solution
  std::optional<LedgerRow> ledger;    ///< The ledger scene only.
};

using SampleSink = std::function<void(const Sample&)>;

/// What one run measured.
struct RunResult {
  RunSpec spec;
  double duration = 0;         ///< Simulated time [s].
  double maxRel = 0;           ///< max |dE/E0| (for the ledger scene: max |residual| / E0).
  double finalRel = 0;         ///< dE/E0 at the end.
  double driftSlope = 0;       ///< Least-squares slope of dE/E0 over t [1/s].
  double driftRatio = 0;       ///< |slope| * T / max|dE/E0|: ~0 bounded, ~1 secular growth.
  double maxPosError = NAN;    ///< [m]
  double finalPosError = NAN;  ///< [m]
  double maxAngularRel = NAN;  ///< max |dL|/|L0|
  bool finite = true;
  LedgerRow ledger;               ///< Final ledger terms (ledger scene).
  double maxRelBeforeKick = NAN;  ///< Ledger scene: max |residual| / E0 over t < kBeforeKick.
  double kickJump = NAN;          ///< Ledger scene: residual after minus before the kick step [J].
  double seconds = 0;             ///< Wall time.
};

/// f(T()) with T the scalar type of that name, "double" or "float".
template <typename F>
auto WithScalar(const std::string& scalar, F&& f) {
  if (scalar == "double") return f(double());
  if (scalar == "float") return f(float());
  throw std::invalid_argument("unknown scalar type \"" + scalar + "\" (known: double, float)");
}

/// m = max(m, x), where NaN m means nothing seen yet.
inline void KeepMax(double* m, double x) { *m = std::isnan(*m) ? x : std::max(*m, x); }

/// Measures a run step by step into its RunResult, and hands a sample to the sink every few
/// steps.
template <typename T>
class RunMeter {
 public:
  RunMeter(const RunSpec& spec, Scene<T>* scene, const SampleSink& record)
      : spec_(spec),
        scene_(*scene),
        record_(record),
        every_(std::max<std::size_t>(1, spec.steps / spec.samples)),
        kickStep_(KickStep(spec.dt)) {
    if (scene_.ledger) ledger_.emplace(scene_.set);
    e0_ = scene_.energy(scene_.set);
    l0_ = scene_.set.MomentPedu();
    l0Norm_ = l0_.template cast<double>().norm();
    result_.spec = spec;
    // The start is a point of the drift's fit too: t = 0, no error.
    drift_.Add(0, 0);
    Record(0, {e0_, 0}, PositionError());
  }

  /// Call before step k.
  void BeforeStep() { residualBefore_ = ledger_ ? double(ledger_->Niedomkniecie()) : 0.0; }

  /// Measures the state after step k (counted from 0); false once the energy is not finite.
  bool AfterStep(std::size_t k) {
    const Energy e = ledger_ ? LedgerEnergy(k) : ConservedEnergy();
    result_.finalRel = e.rel;
    if (!std::isfinite(e.rel)) {
      result_.finite = false;
      result_.maxRel = std::numeric_limits<double>::infinity();
      return false;
    }
    // Least squares over every step, not only the samples: the drift slope must not depend on
    // where the samples fall in a period.
    drift_.Add(double(scene_.set.Czas()), e.rel);
    windowMax_ = std::max(windowMax_, std::abs(e.rel));
    result_.maxRel = std::max(result_.maxRel, std::abs(e.rel));
    const double position = PositionError();
    if (scene_.positionError) {
      KeepMax(&result_.maxPosError, position);
      result_.finalPosError = position;
    }
    if (scene_.angularMomentum && l0Norm_ > 0)
      KeepMax(&result_.maxAngularRel,
              (scene_.set.MomentPedu() - l0_).template cast<double>().norm() / l0Norm_);
    if ((k + 1) % every_ == 0 || k + 1 == spec_.steps) {
      Record(k + 1, e, position);
      windowMax_ = 0;
    }
    return true;
  }

  RunResult Finish(double seconds) {
    result_.duration = double(scene_.set.Czas());
    if (ledger_) result_.ledger = ReadLedger(*ledger_);
    if (result_.finite) {
      result_.driftSlope = drift_.Slope();
      result_.driftRatio =
          result_.maxRel > 0 ? std::abs(result_.driftSlope) * result_.duration / result_.maxRel : 0;
    }
    result_.seconds = seconds;
    return result_;
  }

 private:
  struct Energy {
    double energy, rel;  ///< [J], dE / energyScale
  };

  /// The ledger scene's energy is E0 plus the ledger's residual; its kick figures are taken here.
  Energy LedgerEnergy(std::size_t k) {
    ledger_->Aktualizuj(scene_.set);
    const double residual = double(ledger_->Niedomkniecie());
    if (k == kickStep_) result_.kickJump = residual - residualBefore_;
    if (double(scene_.set.Czas()) < kBeforeKick)
      KeepMax(&result_.maxRelBeforeKick, std::abs(residual) / scene_.energyScale);
    return {e0_ + residual, residual / scene_.energyScale};
  }

  Energy ConservedEnergy() const {
    const double energy = scene_.energy(scene_.set);
    return {energy, (energy - e0_) / scene_.energyScale};
  }

  double PositionError() const {
    return scene_.positionError ? scene_.positionError(scene_.set) : NAN;
  }

  void Record(std::size_t step, const Energy& e, double position) {
    Sample s{&spec_, step, double(scene_.set.Czas()), e.energy, e.rel, windowMax_, position, {}};
    if (ledger_) s.ledger = ReadLedger(*ledger_);
    record_(s);
  }

  const RunSpec& spec_;
  Scene<T>& scene_;
  const SampleSink& record_;
  const std::size_t every_;     ///< Steps between samples.
  const std::size_t kickStep_;  ///< The ledger scene's kick.
  std::optional<pm::TBilansEnergii<T, 3>> ledger_;
  double e0_ = 0, l0Norm_ = 0, residualBefore_ = 0, windowMax_ = 0;
  pm::TMomentPedu<T, 3> l0_;
  pointmass_theory::StreamingSlope drift_;
  RunResult result_;
};

/// Runs spec with scalar type T; every sample goes to record.
template <typename T>
RunResult Run(const RunSpec& spec, const SampleSink& record) {
  const auto wallStart = std::chrono::steady_clock::now();
  Scene<T> scene = MakeScene<T>(spec.scene);
  RunMeter<T> meter(spec, &scene, record);
  for (std::size_t k = 0; k < spec.steps; ++k) {
    if (scene.beforeStep) scene.beforeStep(scene.set, k, spec.dt);
    meter.BeforeStep();
    scene.set.Krok(T(spec.dt), spec.algorithm);
    if (!meter.AfterStep(k)) break;
  }
  return meter.Finish(
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count());
}

using Results = std::vector<RunResult>;

/// Every run of the plan, in its order.
inline Results RunAll(const std::vector<RunSpec>& plan, const SampleSink& record,
                      Progress* progress) {
  Results results;
  for (const RunSpec& spec : plan) {
    results.push_back(
        WithScalar(spec.scalar, [&](auto zero) { return Run<decltype(zero)>(spec, record); }));
    progress->Update(spec.scene + " " + spec.scalar + " " + Name(spec.algorithm) +
                     " dt=" + Sci(spec.dt));
  }
  return results;
}

/// The runs of one family, in the plan's order (a sweep: coarsest dt first).
inline std::vector<const RunResult*> Find(const Results& results, const std::string& scene,
                                          const std::string& scalar, const std::string& purpose,
                                          Algorytm a) {
  std::vector<const RunResult*> found;
  for (const RunResult& r : results)
    if (r.spec.scene == scene && r.spec.scalar == scalar && r.spec.purpose == purpose &&
        r.spec.algorithm == a)
      found.push_back(&r);
  return found;
}

/// The one run of a family; throws std::out_of_range when there is none.
inline const RunResult& Only(const Results& results, const std::string& scene,
                             const std::string& scalar, const std::string& purpose, Algorytm a) {
  return *Find(results, scene, scalar, purpose, a).at(0);
}

// ---- Stability ---------------------------------------------------------------------------------

/// One stability search: the largest dt in [lo, hi] at which a scene stays bounded.
struct StabilitySpec {
  std::string scene, scalar, unit;
  Algorytm algorithm = Algorytm::Euler;
  double lo = 0, hi = 0;   ///< The bracket [unit]; lo is assumed bounded.
  std::size_t steps = 0;   ///< The horizon.
  double bound = 0;        ///< Bounded: |E - E0| <= bound |E0| all along the horizon.
  int iterations = 0;      ///< Of the bisection.
  double predicted = NAN;  ///< The library's (or theory's) limit [unit].
  double exact = NAN;      ///< Exact linear limit (cube: eigenvalues; Euler: the horizon's).
};

struct StabilityRow {
  StabilitySpec spec;
  double measured = NAN;  ///< The largest bounded dt found [unit].
};

/// Stays bounded: finite, and |E - E0| <= bound |E0|, over s.steps steps of dt.
template <typename T>
bool Bounded(const StabilitySpec& s, double dt) {
  Scene<T> scene = MakeScene<T>(s.scene);
  const double e0 = scene.energy(scene.set);
  for (std::size_t k = 0; k < s.steps; ++k) {
    scene.set.Krok(T(dt), s.algorithm);
    if (k % 16 == 15 || k + 1 == s.steps) {
      const double e = scene.energy(scene.set);
      if (!std::isfinite(e) || std::abs(e - e0) > s.bound * std::abs(e0)) return false;
    }
  }
  return true;
}

/// Largest dt in [s.lo, s.hi] that stays bounded, by bisection on a log scale.
template <typename T>
double Bisect(const StabilitySpec& s) {
  if (Bounded<T>(s, s.hi)) return s.hi;
  double lo = s.lo, hi = s.hi;
  for (int i = 0; i < s.iterations; ++i) {
    const double mid = std::sqrt(lo * hi);
    (Bounded<T>(s, mid) ? lo : hi) = mid;
  }
  return lo;
}

/// Every stability search, in the plan's order.
inline std::vector<StabilityRow> SearchStability(const std::vector<StabilitySpec>& searches,
                                                 Progress* progress) {
  std::vector<StabilityRow> rows;
  for (const StabilitySpec& s : searches) {
    rows.push_back({s, WithScalar(s.scalar, [&](auto zero) { return Bisect<decltype(zero)>(s); })});
    progress->Update("stability " + s.scene + " " + s.scalar + " " + Name(s.algorithm));
  }
  return rows;
}

/// Exact largest stable dt of the linearised undamped cube at rest, 2 / w_max, with w_max^2 the
/// largest eigenvalue of M^-1/2 K M^-1/2 (K the Hessian of the spring energy at rest: k u u^T
/// per spring): the independent check of MaksymalnyStabilnyKrok's Gershgorin bound.
inline double CubeExactLimit() {
  const auto set = pm::sceny::Kostka(UndampedCube<double>());
  const Eigen::Index n = Eigen::Index(set.LiczbaPunktow());
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(3 * n, 3 * n);
  for (std::size_t s = 0; s < set.LiczbaSprezyn(); ++s) {
    const auto spring = set.Sprezyna(s);
    const Eigen::Vector3d u = (set.Polozenie(spring.b) - set.Polozenie(spring.a)).normalized();
    const Eigen::Matrix3d block = spring.material.sztywnosc * u * u.transpose();
    const Eigen::Index a = Eigen::Index(spring.a), b = Eigen::Index(spring.b);
    K.block<3, 3>(3 * a, 3 * a) += block;
    K.block<3, 3>(3 * b, 3 * b) += block;
    K.block<3, 3>(3 * a, 3 * b) -= block;
    K.block<3, 3>(3 * b, 3 * a) -= block;
  }
  const double invMass = 1.0 / set.Masa(0);  // equal masses
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(K * invMass, Eigen::EigenvaluesOnly);
  return 2.0 / std::sqrt(eig.eigenvalues().maxCoeff());
}

}  // namespace energy_drift
