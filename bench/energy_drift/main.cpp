// energy_drift: how well each algorithm keeps energy, how its error scales with the time step,
// and where it stops being stable, on the article's scenes (issue 4, docs/benchmarks.md).
//
// Writes into --out: samples.csv (one row per sample of every run), runs.csv (one row per run),
// stability.csv, summary.json (every figure and every check against theory) and tables.md (the
// tables of docs/benchmarks.md). Exits with 1 when a check against theory fails.

#include <pointmass/pointmass.hpp>

#include <CLI/CLI.hpp>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace pm = pointmass;
using pm::Algorytm;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kGravity = 9.81;
constexpr double kKickTime = 3.0;      ///< Damped cube: the kick's instant [s].
constexpr double kKickImpulse = 0.3;   ///< Damped cube: the kick's impulse [N s] on a 1/64 kg point.

// ---- Output helpers ----------------------------------------------------------------------------

std::string Fmt(double x, int digits = 4) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  std::ostringstream s;
  s << std::setprecision(digits) << x;
  return s.str();
}

std::string Sci(double x, int digits = 2) {
  if (!std::isfinite(x)) return Fmt(x);
  std::ostringstream s;
  s << std::scientific << std::setprecision(digits) << x;
  return s.str();
}

std::string JsonNumber(double x) {
  if (!std::isfinite(x)) return "null";
  std::ostringstream s;
  s << std::setprecision(10) << x;
  return s.str();
}

std::string Name(Algorytm a) { return std::string(pm::NazwaAlgorytmu(a)); }

/// A progress line on stderr: rewritten in place on a terminal, one line per update otherwise.
class Progress {
 public:
  explicit Progress(std::size_t total) : total_(total), tty_(isatty(STDERR_FILENO) != 0) {}
  void Update(const std::string& what) {
    ++done_;
    const double elapsed = Seconds();
    const double eta = done_ ? elapsed / double(done_) * double(total_ - done_) : 0.0;
    std::ostringstream line;
    line << "[" << std::setw(3) << done_ << "/" << total_ << "] " << std::fixed
         << std::setprecision(1) << elapsed << " s, ~" << eta << " s left  " << what;
    if (tty_) {
      std::cerr << "\r\033[K" << line.str() << std::flush;
    } else if (Seconds() - lastPrinted_ > 2.0 || done_ == total_) {
      std::cerr << line.str() << "\n";
      lastPrinted_ = Seconds();
    }
  }
  void Finish() {
    if (tty_) std::cerr << "\n";
  }
  double Seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::size_t total_, done_ = 0;
  bool tty_;
  double lastPrinted_ = -10.0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// ---- Scenes ------------------------------------------------------------------------------------

/// The ledger terms of one sample [J].
struct LedgerRow {
  double kinetic = 0, potential = 0, dissipatedSprings = 0, dissipatedDrag = 0,
         dissipatedContacts = 0, workExternal = 0, workGrab = 0, workUser = 0, workKinematic = 0,
         residual = 0;
};

/// A scene ready to run with one scalar type: the set, how to measure it, what happens per step.
template <typename T>
struct Scene {
  using Set = pm::TZbiorPunktowMaterialnych<T, 3>;
  using Vec = pm::TWektor<T, 3>;
  Set set;
  /// Mechanical energy of the state [J] (the set's own, plus the Kepler potential).
  std::function<double(const Set&)> energy;
  /// |r - r_exact| [m] where an analytic solution exists.
  std::function<double(const Set&)> positionError;
  /// Called before every step (moves the grab target, gives kicks).
  std::function<void(Set&, std::size_t step, double dt)> beforeStep;
  /// Divides energy errors: E0, or the scene's energy scale when E0 is not one.
  double energyScale = 1;
  bool ledger = false;       ///< Energy is accounted by TBilansEnergii, not conserved.
  bool angularMomentum = false;  ///< Angular momentum is conserved and worth reporting.
};

template <typename T>
double MechanicalEnergy(const pm::TZbiorPunktowMaterialnych<T, 3>& s) {
  return double(s.EnergiaCalkowita());
}

/// The article's oscillator, m = 1 kg, k = 1 N/m (w = 1 rad/s), x(0) = 1 m, v(0) = 0:
/// x(t) = cos t.
template <typename T>
Scene<T> Oscillator() {
  using Vec = pm::TWektor<T, 3>;
  Scene<T> s{pm::sceny::Oscylator<T, 3>(T(1), T(1), Vec(T(1), T(0), T(0))), {}, {}, {}};
  s.energy = MechanicalEnergy<T>;
  s.positionError = [](const typename Scene<T>::Set& set) {
    const double t = double(set.Czas());
    const Eigen::Vector3d r = set.Polozenie(0).template cast<double>();
    return (r - Eigen::Vector3d(std::cos(t), 0, 0)).norm();
  };
  s.energyScale = 0.5;
  return s;
}

/// Free fall (eqs. 7-8): m = 1 kg from the origin at v0 = (1, 10, 0) m/s under g = 9.81 m/s^2.
/// Energy zero at the origin, so E0 = K0 = 50.5 J.
template <typename T>
Scene<T> FreeFall() {
  using Vec = pm::TWektor<T, 3>;
  Scene<T> s;
  s.set.DodajPunkt(T(1), Vec::Zero(), Vec(T(1), T(10), T(0)));
  s.set.UstawGrawitacje(Vec(T(0), T(-kGravity), T(0)));
  s.energy = MechanicalEnergy<T>;
  s.positionError = [](const typename Scene<T>::Set& set) {
    const double t = double(set.Czas());
    const Eigen::Vector3d exact(t, 10 * t - kGravity * t * t / 2, 0);
    return (set.Polozenie(0).template cast<double>() - exact).norm();
  };
  s.energyScale = 50.5;
  return s;
}

/// The undamped jelly cube of the two scenes below: 4 x 4 x 4 points, 1 kg, k = 1000 N/m, no gravity.
template <typename T>
Scene<T> UndampedCube() {
  pm::sceny::TUstawieniaKostki<T> u;
  u.zeta = T(0);
  return Scene<T>{pm::sceny::Kostka(u), {}, {}, {}};
}

/// The undamped cube started squashed (height x 0.75, width and depth x 1.12) and spinning at
/// 4 rad/s about the vertical axis.
template <typename T>
Scene<T> CubeSpin() {
  using Vec = pm::TWektor<T, 3>;
  Scene<T> s = UndampedCube<T>();
  const Vec omega(T(0), T(4), T(0));
  for (std::size_t i = 0; i < s.set.LiczbaPunktow(); ++i) {
    const Vec r = s.set.Polozenie(i);
    const Vec squashed(r.x() * T(1.12), r.y() * T(0.75), r.z() * T(1.12));
    s.set.UstawPolozenie(i, squashed);
    s.set.UstawPredkosc(i, omega.cross(squashed));
  }
  s.energy = MechanicalEnergy<T>;
  s.energyScale = MechanicalEnergy(s.set);
  s.angularMomentum = true;
  return s;
}

/// The undamped cube at rest, every point nudged by a fixed pseudo-random displacement of at most
/// 1 mm: small oscillations of all modes, where the linearised stability limit holds exactly.
template <typename T>
Scene<T> CubeRest() {
  using Vec = pm::TWektor<T, 3>;
  Scene<T> s = UndampedCube<T>();
  std::uint32_t state = 12345u;
  const auto next = [&state]() {  // LCG in [-1, 1]
    state = state * 1664525u + 1013904223u;
    return double(state >> 8) / double(1u << 23) - 1.0;
  };
  for (std::size_t i = 0; i < s.set.LiczbaPunktow(); ++i) {
    const Vec nudge(T(1e-3 * next()), T(1e-3 * next()), T(1e-3 * next()));
    s.set.UstawPolozenie(i, Vec(s.set.Polozenie(i) + nudge));
  }
  s.energy = MechanicalEnergy<T>;
  s.energyScale = MechanicalEnergy(s.set);
  return s;
}

/// The damped jelly cube (zeta = 0.05) under gravity, with drag, over a floor (restitution 0.3,
/// friction 0.5): grabbed by its top corner and carried up and sideways by the mouse for 1.5 s,
/// released, it falls and bounces; at t = 3 s a one-step kick of 0.3 N s hits a bottom corner.
/// Energy is accounted by the ledger: E0 = m g h = 11.77 J (zero at the floor).
template <typename T>
Scene<T> CubeDamped() {
  using Vec = pm::TWektor<T, 3>;
  pm::sceny::TUstawieniaKostki<T> u;
  u.srodek = Vec(T(0), T(1.2), T(0));
  Scene<T> s{pm::sceny::Kostka(u), {}, {}, {}};
  s.set.UstawGrawitacje(Vec(T(0), T(-kGravity), T(0)));
  s.set.UstawOporLiniowy(T(0.01));
  pm::TPlaszczyzna<T, 3> floor;
  floor.restytucja = T(0.3);
  floor.tarcie = T(0.5);
  s.set.DodajPlaszczyzne(floor);
  const std::size_t corner = pm::sceny::IndeksKostki(4, 3, 3, 3);
  const Vec start = s.set.Polozenie(corner);
  s.set.ChwycPunkt(corner, start, T(300), T(3));
  s.beforeStep = [corner, start](typename Scene<T>::Set& set, std::size_t step, double dt) {
    const double t = double(step) * dt;  // the instant this step starts from
    if (t < 1.5) {
      const double w = kPi / 1.5;  // half a cosine: starts and ends at rest
      const double x = 0.4 * (1 - std::cos(w * t)), vx = 0.4 * w * std::sin(w * t);
      set.PrzesunCelChwytu(Vec(start + Vec(T(x), T(x), T(0))), Vec(T(vx), T(vx), T(0)));
    } else if (set.CzyChwycony()) {
      set.PuscPunkt();
    }
    if (step == std::size_t(std::llround(kKickTime / dt)))
      set.DodajSileZewnetrzna(0, Vec(T(kKickImpulse / dt), T(0), T(0)));
  };
  s.energy = MechanicalEnergy<T>;
  s.energyScale = MechanicalEnergy(s.set);
  s.ledger = true;
  return s;
}

/// Kepler orbit, mu = G M = 1 m^3/s^2, m = 1 kg, a = 1 m, e = 0.5 (period 2 pi s), from the
/// perihelion; the central force -mu m r/|r|^3 comes through the user force function.
/// E = K - mu m/|r| = -0.5 J; the exact position solves Kepler's equation.
constexpr double kKeplerE = 0.5;
template <typename T>
Scene<T> Kepler() {
  using Vec = pm::TWektor<T, 3>;
  Scene<T> s;
  const double rp = 1 - kKeplerE, vp = std::sqrt((1 + kKeplerE) / (1 - kKeplerE));
  s.set.DodajPunkt(T(1), Vec(T(rp), T(0), T(0)), Vec(T(0), T(vp), T(0)));
  s.set.UstawSileUzytkownika([](std::size_t, const Vec& r, const Vec&, T) -> Vec {
    const T d = r.norm();
    return -r / (d * d * d);
  });
  s.energy = [](const typename Scene<T>::Set& set) {
    return double(set.EnergiaKinetyczna()) - 1.0 / set.Polozenie(0).template cast<double>().norm();
  };
  s.positionError = [](const typename Scene<T>::Set& set) {
    const double M = double(set.Czas());  // mean motion 1 rad/s
    double E = M;
    for (int k = 0; k < 50; ++k) {
      const double dE = (E - kKeplerE * std::sin(E) - M) / (1 - kKeplerE * std::cos(E));
      E -= dE;
      if (std::abs(dE) < 1e-15) break;
    }
    const Eigen::Vector3d exact(std::cos(E) - kKeplerE,
                                std::sqrt(1 - kKeplerE * kKeplerE) * std::sin(E), 0);
    return (set.Polozenie(0).template cast<double>() - exact).norm();
  };
  s.energyScale = 0.5;
  s.angularMomentum = true;
  return s;
}

template <typename T>
Scene<T> MakeScene(const std::string& name) {
  if (name == "oscillator") return Oscillator<T>();
  if (name == "free_fall") return FreeFall<T>();
  if (name == "cube_spin") return CubeSpin<T>();
  if (name == "cube_rest") return CubeRest<T>();
  if (name == "cube_damped") return CubeDamped<T>();
  return Kepler<T>();
}

const std::vector<std::string> kScenes = {"oscillator", "free_fall", "cube_spin", "cube_damped",
                                          "kepler"};

// ---- Runs --------------------------------------------------------------------------------------

struct RunSpec {
  std::string scene, scalar, purpose;  ///< purpose: "headline", "sweep", "long"
  Algorytm algorithm = Algorytm::Euler;
  double dt = 0;          ///< [s]
  double dtLabel = 0;     ///< w dt, dt / dt_predicted or steps per orbit, as the scene reports it
  std::size_t steps = 0;
  std::size_t samples = 400;
};

struct RunResult {
  RunSpec spec;
  double duration = 0;      ///< Simulated time [s].
  double maxRel = 0;        ///< max |dE/E0| (for the ledger scene: max |residual| / E0).
  double finalRel = 0;      ///< dE/E0 at the end.
  double driftSlope = 0;    ///< Least-squares slope of dE/E0 over t [1/s].
  double driftRatio = 0;    ///< |slope| * T / max|dE/E0|: ~0 bounded, ~1 secular growth.
  double maxPosError = std::numeric_limits<double>::quiet_NaN();    ///< [m]
  double finalPosError = std::numeric_limits<double>::quiet_NaN();  ///< [m]
  double maxAngularRel = std::numeric_limits<double>::quiet_NaN();  ///< max |dL|/|L0|
  bool finite = true;
  LedgerRow ledger;  ///< Final ledger terms (ledger scene).
  double maxRelBeforeKick = NAN;  ///< Ledger scene: max |residual| / E0 over t < 2.9 s.
  double kickJump = NAN;          ///< Ledger scene: residual after minus before the kick step [J].
  double seconds = 0;  ///< Wall time.
};

class SampleWriter {
 public:
  explicit SampleWriter(const std::filesystem::path& path) : out_(path) {
    out_ << "scene,scalar,algorithm,purpose,dt,dt_label,step,t,energy,rel_error,"
            "window_max_abs_rel_error,position_error,kinetic,potential,dissipated_springs,"
            "dissipated_drag,dissipated_contacts,work_external,work_grab,work_user,"
            "work_kinematic,ledger_residual\n";
    out_ << std::setprecision(10);
  }
  void Row(const RunSpec& s, std::size_t step, double t, double energy, double rel,
           double windowMax, double posError, const LedgerRow* l) {
    out_ << s.scene << ',' << s.scalar << ',' << Name(s.algorithm) << ',' << s.purpose << ','
         << s.dt << ',' << s.dtLabel << ',' << step << ',' << t << ',' << energy << ',' << rel
         << ',' << windowMax << ',';
    if (std::isfinite(posError)) out_ << posError;
    if (l) {
      out_ << ',' << l->kinetic << ',' << l->potential << ',' << l->dissipatedSprings << ','
           << l->dissipatedDrag << ',' << l->dissipatedContacts << ',' << l->workExternal << ','
           << l->workGrab << ',' << l->workUser << ',' << l->workKinematic << ',' << l->residual;
    } else {
      out_ << ",,,,,,,,,,";
    }
    out_ << '\n';
  }

 private:
  std::ofstream out_;
};

template <typename T>
LedgerRow ReadLedger(const pm::TBilansEnergii<T, 3>& b) {
  const pm::TSkladnikiBilansu<T, 3>& s = b.Skladniki();
  return {double(s.kinetyczna),          double(s.potencjalna),     double(s.template Rozproszona<pm::TSprezyny>()),
          double(s.template Rozproszona<pm::TOporLiniowy>()),   double(s.rozproszonaKontaktami), double(s.pracaZewnetrzna),
          double(s.template Praca<pm::TChwyt>()),         double(s.template Praca<pointmass::TSilaUzytkownika>()),     double(s.pracaKinematyczna),
          double(b.Niedomkniecie())};
}

/// Slope of the least-squares line through (t, y) [1/s].
double FitSlope(const std::vector<double>& t, const std::vector<double>& y) {
  const std::size_t n = t.size();
  if (n < 2) return 0;
  double mt = 0, my = 0;
  for (std::size_t i = 0; i < n; ++i) mt += t[i], my += y[i];
  mt /= double(n), my /= double(n);
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < n; ++i) sxy += (t[i] - mt) * (y[i] - my), sxx += (t[i] - mt) * (t[i] - mt);
  return sxx > 0 ? sxy / sxx : 0;
}

template <typename T>
RunResult Run(const RunSpec& spec, SampleWriter* writer) {
  const auto wallStart = std::chrono::steady_clock::now();
  Scene<T> scene = MakeScene<T>(spec.scene);
  auto& set = scene.set;
  std::optional<pm::TBilansEnergii<T, 3>> ledger;
  if (scene.ledger) ledger.emplace(set);
  const double e0 = scene.energy(set);
  const pm::TMomentPedu<T, 3> l0 = set.MomentPedu();
  const double l0Norm = l0.template cast<double>().norm();

  RunResult r;
  r.spec = spec;
  const std::size_t every = std::max<std::size_t>(1, spec.steps / spec.samples);
  // Least-squares sums over every step (not only the samples): the drift slope must not depend
  // on where the samples fall in a period.
  double sn = 1, st = 0, sy = 0, stt = 0, sty = 0;
  double windowMax = 0;
  if (writer) {
    const LedgerRow l0Row = ledger ? ReadLedger(*ledger) : LedgerRow{};
    writer->Row(spec, 0, 0, e0, 0, 0, scene.positionError ? scene.positionError(set) : NAN,
                ledger ? &l0Row : nullptr);
  }
  const std::size_t kickStep = std::size_t(std::llround(kKickTime / spec.dt));
  for (std::size_t k = 0; k < spec.steps; ++k) {
    if (scene.beforeStep) scene.beforeStep(set, k, spec.dt);
    const double residualBefore = ledger ? double(ledger->Niedomkniecie()) : 0.0;
    set.Krok(T(spec.dt), spec.algorithm);
    double energy, rel;
    if (ledger) {
      ledger->Aktualizuj(set);
      if (k == kickStep) r.kickJump = double(ledger->Niedomkniecie()) - residualBefore;
      if (double(set.Czas()) < kKickTime - 0.1) {
        const double before = std::abs(double(ledger->Niedomkniecie())) / scene.energyScale;
        r.maxRelBeforeKick = std::isnan(r.maxRelBeforeKick) ? before : std::max(r.maxRelBeforeKick, before);
      }
      rel = double(ledger->Niedomkniecie()) / scene.energyScale;
      energy = e0 + double(ledger->Niedomkniecie());
    } else {
      energy = scene.energy(set);
      rel = (energy - e0) / scene.energyScale;
    }
    if (!std::isfinite(rel)) {
      r.finite = false;
      r.maxRel = std::numeric_limits<double>::infinity();
      r.finalRel = rel;
      break;
    }
    {
      const double t = double(set.Czas());
      sn += 1, st += t, sy += rel, stt += t * t, sty += t * rel;
    }
    windowMax = std::max(windowMax, std::abs(rel));
    r.maxRel = std::max(r.maxRel, std::abs(rel));
    r.finalRel = rel;
    double pos = NAN;
    if (scene.positionError) {
      pos = scene.positionError(set);
      r.maxPosError = std::isnan(r.maxPosError) ? pos : std::max(r.maxPosError, pos);
      r.finalPosError = pos;
    }
    if (scene.angularMomentum && l0Norm > 0) {
      const double dl = (set.MomentPedu() - l0).template cast<double>().norm() / l0Norm;
      r.maxAngularRel = std::isnan(r.maxAngularRel) ? dl : std::max(r.maxAngularRel, dl);
    }
    if ((k + 1) % every == 0 || k + 1 == spec.steps) {
      if (writer) {
        const LedgerRow row = ledger ? ReadLedger(*ledger) : LedgerRow{};
        writer->Row(spec, k + 1, double(set.Czas()), energy, rel, windowMax, pos,
                    ledger ? &row : nullptr);
      }
      windowMax = 0;
    }
  }
  r.duration = double(set.Czas());
  if (ledger) r.ledger = ReadLedger(*ledger);
  if (r.finite) {
    const double denominator = sn * stt - st * st;
    r.driftSlope = denominator > 0 ? (sn * sty - st * sy) / denominator : 0;
    r.driftRatio = r.maxRel > 0 ? std::abs(r.driftSlope) * r.duration / r.maxRel : 0;
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  return r;
}

// ---- Stability ---------------------------------------------------------------------------------

/// Stays bounded: finite, and E/E0 below a bound, over a fixed number of steps.
template <typename T>
bool Bounded(const std::string& sceneName, Algorytm a, double dt, std::size_t steps, double bound) {
  Scene<T> scene = MakeScene<T>(sceneName);
  const double e0 = scene.energy(scene.set);
  for (std::size_t k = 0; k < steps; ++k) {
    scene.set.Krok(T(dt), a);
    if (k % 16 == 15 || k + 1 == steps) {
      const double e = scene.energy(scene.set);
      if (!std::isfinite(e) || std::abs(e - e0) > bound * std::abs(e0)) return false;
    }
  }
  return true;
}

/// Largest dt in [lo, hi] that stays bounded, by bisection (lo is assumed bounded).
template <typename T>
double Bisect(const std::string& sceneName, Algorytm a, double lo, double hi, std::size_t steps,
              double bound, int iterations) {
  if (Bounded<T>(sceneName, a, hi, steps, bound)) return hi;
  for (int i = 0; i < iterations; ++i) {
    const double mid = std::sqrt(lo * hi);
    (Bounded<T>(sceneName, a, mid, steps, bound) ? lo : hi) = mid;
  }
  return lo;
}

/// Exact largest stable dt of the linearised undamped cube at rest, 2 / w_max, with w_max^2 the
/// largest eigenvalue of M^-1/2 K M^-1/2 (K the Hessian of the spring energy at rest: k u u^T
/// per spring): the independent check of MaksymalnyStabilnyKrok's Gershgorin bound.
double CubeExactLimit() {
  pm::sceny::TUstawieniaKostki<double> u;
  u.zeta = 0;
  const auto set = pm::sceny::Kostka(u);
  const Eigen::Index n = Eigen::Index(set.LiczbaPunktow());
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(3 * n, 3 * n);
  for (std::size_t s = 0; s < set.LiczbaSprezyn(); ++s) {
    const auto opis = set.Sprezyna(s);
    const Eigen::Vector3d d = set.Polozenie(opis.b) - set.Polozenie(opis.a);
    const Eigen::Matrix3d block = opis.material.sztywnosc * d.normalized() * d.normalized().transpose();
    const Eigen::Index a = Eigen::Index(opis.a), b = Eigen::Index(opis.b);
    K.block<3, 3>(3 * a, 3 * a) += block;
    K.block<3, 3>(3 * b, 3 * b) += block;
    K.block<3, 3>(3 * a, 3 * b) -= block;
    K.block<3, 3>(3 * b, 3 * a) -= block;
  }
  const double invMass = 1.0 / set.Masa(0);  // equal masses
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(K * invMass, Eigen::EigenvaluesOnly);
  return 2.0 / std::sqrt(eig.eigenvalues().maxCoeff());
}

struct StabilityRow {
  std::string scene, scalar, algorithm, unit;
  double predicted = NAN;  ///< The library's (or theory's) limit.
  double exact = NAN;      ///< Exact linear limit (cube: eigenvalues; Euler: finite horizon).
  double measured = NAN;
  std::size_t steps = 0;
  double bound = 0;
  std::string note;
};

StabilityRow MakeStabilityRow(const std::string& scene, const std::string& scalar,
                              const std::string& algorithm, const std::string& unit) {
  StabilityRow row;
  row.scene = scene;
  row.scalar = scalar;
  row.algorithm = algorithm;
  row.unit = unit;
  return row;
}

// ---- Analysis ----------------------------------------------------------------------------------

/// Fitted order: slope of log(error) over log(dt), least squares over the points with an error
/// in (floor, ceiling) (outside: rounding or the non-asymptotic range).
double FitOrder(const std::vector<double>& dt, const std::vector<double>& err, double floorErr,
                double ceilingErr, int* used = nullptr) {
  std::vector<double> x, y;
  for (std::size_t i = 0; i < dt.size(); ++i) {
    if (std::isfinite(err[i]) && err[i] > floorErr && err[i] < ceilingErr) {
      x.push_back(std::log(dt[i]));
      y.push_back(std::log(err[i]));
    }
  }
  if (used) *used = int(x.size());
  if (x.size() < 2) return NAN;
  return FitSlope(x, y);
}

struct Check {
  std::string name, measured, bound;
  bool pass = false;
};

struct OrderRow {
  std::string scene, scalar, algorithm, quantity;
  double order = NAN, expected = NAN;
  int points = 0;
};

OrderRow MakeOrderRow(const std::string& scene, const std::string& scalar,
                      const std::string& algorithm, const std::string& quantity) {
  OrderRow row;
  row.scene = scene;
  row.scalar = scalar;
  row.algorithm = algorithm;
  row.quantity = quantity;
  return row;
}

struct Options {
  bool quick = false;
  std::string out = "energy_drift_results";
  bool allowFailures = false;
};

/// Max |dE/E0| on the oscillator started at rest from x0 (docs/benchmarks.md derives them): Euler
/// multiplies E by 1 + (w dt)^2 a step; Euler-Cromer keeps E/E0 in [1/(1 + h/2), 1/(1 - h/2)]
/// (its conserved v^2 + w^2 x^2 - w^2 dt x v), the Verlets in [1 - h^2/4, 1] (the shadow energy
/// v^2 + w^2 x^2 (1 - h^2/4)).
double TheoryOscillator(Algorytm a, double wdt, double n) {
  switch (a) {
    case Algorytm::Euler: return std::pow(1 + wdt * wdt, n) - 1;
    case Algorytm::EulerCromer: return 1 / (1 - wdt / 2) - 1;  // ~ w dt / 2
    default: return wdt * wdt / 4;
  }
}

int ExpectedOrder(Algorytm a) { return pm::CzyDrugiegoRzedu(a) ? 2 : 1; }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"pointmass energy drift, convergence and stability benchmark (docs/benchmarks.md)"};
  Options opt;
  app.add_flag("--quick", opt.quick, "CI mode: smaller sweeps, under a minute, same checks");
  app.add_option("--out", opt.out, "Directory for samples.csv, runs.csv, stability.csv, "
                                   "summary.json, tables.md");
  app.add_flag("--allow-failures", opt.allowFailures,
               "Exit 0 even when a check fails (for the report: the tables mark it)");
  CLI11_PARSE(app, argc, argv);
  namespace fs = std::filesystem;
  fs::create_directories(opt.out);
  const fs::path out(opt.out);

  const bool quick = opt.quick;
  const std::vector<std::string> scalars = {"double", "float"};

  // The reference time step of the cube: the library's predicted limit.
  const double cubeDtPredicted = double(CubeSpin<double>().set.MaksymalnyStabilnyKrokBezTlumienia());
  const double dampedDtPredicted = double(CubeDamped<double>().set.MaksymalnyStabilnyKrokBezTlumienia());
  const double dampedE0 = CubeDamped<double>().energyScale;
  const double dampedMass = CubeDamped<double>().set.Masa(0);

  // ---- The plan ----
  std::vector<RunSpec> plan;
  const auto add = [&](const std::string& scene, const std::string& scalar,
                       const std::string& purpose, Algorytm a, double dt, double label,
                       std::size_t steps, std::size_t samples) {
    plan.push_back({scene, scalar, purpose, a, dt, label, steps, samples});
  };
  for (const std::string& scalar : scalars) {
    for (Algorytm a : pm::WszystkieAlgorytmy) {
      // The headline: oscillator at w dt = 0.01 over 1e5 steps.
      add("oscillator", scalar, "headline", a, 0.01, 0.01, 100000, 500);
      // Convergence over one period.
      for (double wdt : {0.1, 0.05, 0.02, 0.01, 0.005, 0.002, 0.001})
        add("oscillator", scalar, "sweep", a, wdt, wdt, std::size_t(std::llround(2 * kPi / wdt)), 100);
      for (double dt : {0.02, 0.01, 0.005, 0.002, 0.001})
        add("free_fall", scalar, "sweep", a, dt, dt, std::size_t(std::llround(2.0 / dt)), 100);
      // Cube: dt as a fraction of the predicted limit, over 1 s (quick: 0.25 s).
      const double cubeTime = quick ? 0.25 : 1.0;
      for (double f : {0.5, 0.25, 0.1, 0.05})
        add("cube_spin", scalar, "sweep", a, f * cubeDtPredicted, f,
            std::size_t(std::llround(cubeTime / (f * cubeDtPredicted))), 200);
      const double dampedTime = 4.0;
      const std::vector<double> dampedFractions =
          quick ? std::vector<double>{0.25, 0.125}
                : std::vector<double>{0.5, 0.25, 0.125, 0.0625, 0.03125};
      for (double f : dampedFractions)
        add("cube_damped", scalar, "sweep", a, f * dampedDtPredicted, f,
            std::size_t(std::llround(dampedTime / (f * dampedDtPredicted))), 400);
      // Kepler: convergence over one orbit, then the long run.
      for (double perOrbit : {100.0, 200.0, 500.0, 1000.0, 2000.0, 5000.0, 10000.0, 20000.0})
        add("kepler", scalar, "sweep", a, 2 * kPi / perOrbit, perOrbit,
            std::size_t(perOrbit), 100);
      const std::size_t orbits = quick ? 20 : 200;
      add("kepler", scalar, "long", a, 2 * kPi / 1000, 1000, orbits * 1000, orbits);  // a sample per orbit
    }
  }

  const std::size_t stabilityJobs = scalars.size() * 4 * 3;
  Progress progress(plan.size() + stabilityJobs);
  SampleWriter samples(out / "samples.csv");
  std::vector<RunResult> results;
  for (const RunSpec& spec : plan) {
    results.push_back(spec.scalar == "double" ? Run<double>(spec, &samples)
                                              : Run<float>(spec, &samples));
    progress.Update(spec.scene + " " + spec.scalar + " " + Name(spec.algorithm) + " dt=" +
                    Sci(spec.dt));
  }

  // ---- Stability ----
  std::vector<StabilityRow> stability;
  const double cubeExact = CubeExactLimit();
  const std::size_t oscSteps = 10000, cubeSteps = quick ? 2000 : 5000;
  const double oscBound = 1e6, cubeBound = 1e6;
  for (const std::string& scalar : scalars) {
    for (Algorytm a : pm::WszystkieAlgorytmy) {
      StabilityRow o = MakeStabilityRow("oscillator", scalar, Name(a), "w dt");
      o.steps = oscSteps;
      o.bound = oscBound;
      const double lo = 1e-3, hi = 4.0;
      o.measured = scalar == "double" ? Bisect<double>("oscillator", a, lo, hi, oscSteps, oscBound, 40)
                                      : Bisect<float>("oscillator", a, lo, hi, oscSteps, oscBound, 40);
      if (a == Algorytm::Euler) {
        o.exact = std::sqrt(std::exp(std::log1p(oscBound) / double(oscSteps)) - 1);
        o.note = "no limit: energy grows by 1 + (w dt)^2 per step at every dt; the measured value "
                 "is where it passes the bound within the horizon";
      } else {
        o.predicted = 2.0;
        o.exact = 2.0;
      }
      stability.push_back(o);
      progress.Update("stability oscillator " + scalar + " " + Name(a));

      StabilityRow c = MakeStabilityRow("cube_spin", scalar, Name(a), "dt [s]");
      c.steps = cubeSteps;
      c.bound = cubeBound;
      const double clo = 0.02 * cubeDtPredicted, chi = 10 * cubeDtPredicted;
      c.measured = scalar == "double"
                       ? Bisect<double>("cube_spin", a, clo, chi, cubeSteps, cubeBound, quick ? 14 : 24)
                       : Bisect<float>("cube_spin", a, clo, chi, cubeSteps, cubeBound, quick ? 14 : 24);
      c.predicted = cubeDtPredicted;
      c.exact = cubeExact;
      stability.push_back(c);
      progress.Update("stability cube_spin " + scalar + " " + Name(a));

      StabilityRow q = c;
      q.scene = "cube_rest";
      q.measured = scalar == "double"
                       ? Bisect<double>("cube_rest", a, clo, chi, cubeSteps, cubeBound, quick ? 14 : 24)
                       : Bisect<float>("cube_rest", a, clo, chi, cubeSteps, cubeBound, quick ? 14 : 24);
      stability.push_back(q);
      progress.Update("stability cube_rest " + scalar + " " + Name(a));
    }
  }
  progress.Finish();

  // ---- Analysis and checks ----
  const auto find = [&](const std::string& scene, const std::string& scalar,
                        const std::string& purpose, Algorytm a) {
    std::vector<const RunResult*> v;
    for (const RunResult& r : results)
      if (r.spec.scene == scene && r.spec.scalar == scalar && r.spec.purpose == purpose &&
          r.spec.algorithm == a)
        v.push_back(&r);
    return v;
  };
  std::vector<Check> checks;
  const auto check = [&](const std::string& name, double measured, const std::string& bound,
                         bool pass) { checks.push_back({name, Sci(measured, 3), bound, pass}); };

  // Headline figures against theory.
  for (const std::string& scalar : scalars) {
    for (Algorytm a : pm::WszystkieAlgorytmy) {
      const RunResult& h = *find("oscillator", scalar, "headline", a).at(0);
      const double theory = TheoryOscillator(a, 0.01, 1e5);
      // Rounding: a random walk of sqrt(n) eps, allowed twice over; position Verlet takes its
      // velocity from a difference of positions, so its rounding is 1/(w dt) times larger.
      const double eps = scalar == "double" ? std::numeric_limits<double>::epsilon()
                                            : double(std::numeric_limits<float>::epsilon());
      const double rounding = 2 * std::sqrt(1e5) * eps / (a == Algorytm::Verlet ? 0.01 : 1.0);
      const double tol = 0.005;
      check("oscillator w dt = 0.01, 1e5 steps, " + scalar + ", " + Name(a) + ": max |dE/E0|",
            h.maxRel,
            "theory " + Sci(theory, 3) + " -" + Fmt(tol * 100, 2) + " % .. +" +
                Fmt(tol * 100, 2) + " % + rounding " + Sci(rounding, 1),
            h.maxRel >= theory * (1 - tol) && h.maxRel <= theory * (1 + tol) + rounding);
      if (a == Algorytm::Euler) {
        check("oscillator " + scalar + " euler: secular growth (drift ratio)", h.driftRatio,
              "> 0.3", h.driftRatio > 0.3);
      } else if (scalar == "double") {
        check("oscillator " + scalar + " " + Name(a) + ": bounded (drift ratio)", h.driftRatio,
              "< 0.05", h.driftRatio < 0.05);
      }
    }
  }

  // Convergence orders (double; float where the error stays above rounding).
  std::vector<OrderRow> orders;
  const auto order = [&](const std::string& scene, const std::string& quantity,
                         const std::string& scalar, Algorytm a, double floorErr, double ceil,
                         bool doCheck, double tol) {
    std::vector<double> dts, errs;
    for (const RunResult* r : find(scene, scalar, "sweep", a)) {
      dts.push_back(r->spec.dt);
      errs.push_back(quantity == "energy" ? r->maxRel : r->maxPosError);
    }
    OrderRow row = MakeOrderRow(scene, scalar, Name(a), quantity);
    row.order = FitOrder(dts, errs, floorErr, ceil, &row.points);
    row.expected = ExpectedOrder(a);
    orders.push_back(row);
    if (doCheck)
      check(scene + " " + quantity + " error order, " + scalar + ", " + Name(a), row.order,
            Fmt(row.expected) + " +/- " + Fmt(tol), std::abs(row.order - row.expected) <= tol);
  };
  for (const std::string& scalar : scalars) {
    const bool d = scalar == "double";
    const double floorErr = d ? 1e-11 : 3e-5;
    for (Algorytm a : pm::WszystkieAlgorytmy) {
      order("oscillator", "energy", scalar, a, floorErr, 0.1, d, 0.15);
      order("oscillator", "position", scalar, a, floorErr, 0.1, d, 0.15);
      order("kepler", "energy", scalar, a, floorErr, 0.1, d, 0.25);
      order("kepler", "position", scalar, a, floorErr, 0.5, d, 0.25);
      order("cube_spin", "energy", scalar, a, floorErr, 0.5, d && a != Algorytm::Euler, 0.25);
    }
  }
  // Ledger: residual against dt. Contacts (impacts resolved at step boundaries) make it at best
  // first order for every algorithm: the check asks the second-order algorithms for 0.8 and the
  // first-order Euler-Cromer, whose contact chatter converges slowest, for 0.5.
  for (const std::string& scalar : scalars) {
    for (Algorytm a : pm::WszystkieAlgorytmy) {
      std::vector<double> dts, errs;
      for (const RunResult* r : find("cube_damped", scalar, "sweep", a)) {
        dts.push_back(r->spec.dt);
        errs.push_back(r->maxRelBeforeKick);
      }
      OrderRow row = MakeOrderRow("cube_damped", scalar, Name(a), "ledger residual");
      row.order = FitOrder(dts, errs, scalar == "double" ? 1e-12 : 1e-5, 5.0, &row.points);
      row.expected = 1;
      orders.push_back(row);
      if (scalar == "double" && a != Algorytm::Euler)
        check("cube_damped ledger residual order (t < 2.9 s, before the kick), double, " + Name(a),
              row.order, ">= 0.8", row.order >= 0.8);
      // The one-step kick of impulse J: Euler moves the point with the old velocity, Euler-Cromer
      // with the new one, so K gains J^2/2m but the force works J^2/m (Euler-Cromer) or 0
      // (Euler) beyond J.v; velocity Verlet drifts with the half kick and is exact.
      const double jm = kKickImpulse * kKickImpulse / (2 * dampedMass);
      const double expected = a == Algorytm::Euler ? jm : a == Algorytm::EulerCromer ? -jm : 0.0;
      const RunResult* fine = find("cube_damped", scalar, "sweep", a).back();
      if (scalar == "double")
        check("cube_damped kick (J = 0.3 N s, m = 1/64 kg), double, " + Name(a) +
                  ": jump of the ledger residual [J]",
              fine->kickJump,
              a == Algorytm::Euler ? "+J^2/2m = " + Sci(jm, 3) + " +/- 3 %"
              : a == Algorytm::EulerCromer ? "-J^2/2m = " + Sci(-jm, 3) + " +/- 3 %"
                                           : "|jump| < 1 % of J^2/2m = " + Sci(0.01 * jm, 2),
              expected != 0 ? std::abs(fine->kickJump / expected - 1) < 0.03
                            : std::abs(fine->kickJump) < 0.01 * jm);
      // The second-order ledger closes far below what the dampers took: residual < 2 % of D at
      // the finest dt (in double; float position Verlet is then all rounding, see the docs).
      const double dissipated = fine->ledger.dissipatedSprings + fine->ledger.dissipatedDrag +
                                fine->ledger.dissipatedContacts;
      const double share = fine->maxRelBeforeKick * dampedE0 / dissipated;
      if (pm::CzyDrugiegoRzedu(a) && (scalar == "double" || a == Algorytm::VelocityVerlet))
        check("cube_damped ledger, " + scalar + ", " + Name(a) +
                  ": max |residual| (t < 2.9 s) / dissipated at dt = " + Fmt(fine->spec.dtLabel) +
                  " dt_pred",
              share, "< 0.02", share < 0.02);
    }
  }

  // Free fall: Euler and Euler-Cromer are off by m g^2 dt t / 2 exactly; the Verlets are exact.
  for (Algorytm a : pm::WszystkieAlgorytmy) {
    for (const RunResult* r : find("free_fall", "double", "sweep", a)) {
      if (r->spec.dt != 0.01) continue;
      const double theory = pm::CzyDrugiegoRzedu(a) ? 0.0
                                                     : kGravity * kGravity * r->spec.dt * r->duration / 2 / 50.5;
      if (pm::CzyDrugiegoRzedu(a)) {
        check("free fall dt = 0.01, double, " + Name(a) + ": |dE/E0| at t = 2 s (exact method)",
              std::abs(r->finalRel), "< 1e-12", std::abs(r->finalRel) < 1e-12);
        check("free fall dt = 0.01, double, " + Name(a) + ": position error (exact method)",
              r->maxPosError, "< 1e-10 m", r->maxPosError < 1e-10);
      } else {
        check("free fall dt = 0.01, double, " + Name(a) + ": |dE/E0| at t = 2 s",
              std::abs(r->finalRel), "g^2 dt t / (2 E0/m) = " + Sci(theory, 4) + " +/- 1e-6 rel",
              std::abs(std::abs(r->finalRel) / theory - 1) < 1e-6);
      }
    }
  }

  // Kepler long run: the symplectic algorithms keep energy bounded and angular momentum exactly.
  for (const std::string& scalar : scalars) {
    for (Algorytm a : pm::WszystkieAlgorytmy) {
      const RunResult& k = *find("kepler", scalar, "long", a).at(0);
      if (a == Algorytm::Euler) {
        check("kepler long, " + scalar + ", euler: secular energy growth (drift ratio)",
              k.driftRatio, "> 0.3", k.driftRatio > 0.3);
        continue;
      }
      if (scalar == "double") {
        check("kepler long, double, " + Name(a) + ": bounded energy (drift ratio)", k.driftRatio,
              "< 0.2", k.driftRatio < 0.2);
        check("kepler long, double, " + Name(a) + ": max |dL/L0| (central force: exact)",
              k.maxAngularRel, "< 1e-10", k.maxAngularRel < 1e-10);
      }
    }
  }

  // Stability: measured against predicted.
  for (const StabilityRow& s : stability) {
    if (s.algorithm == "euler") {
      if (s.scene == "oscillator" && s.scalar == "double")
        check("stability oscillator, double, euler: w dt where E passes 1e6 E0 in 1e4 steps",
              s.measured, "theory " + Sci(s.exact, 3) + " +/- 2 %",
              std::abs(s.measured / s.exact - 1) < 0.02);
      continue;
    }
    if (s.scene == "oscillator") {
      check("stability oscillator, " + s.scalar + ", " + s.algorithm + ": largest bounded w dt",
            s.measured, "2 +/- 1e-3", std::abs(s.measured - 2) < 1e-3);
    } else {
      check("stability " + s.scene + ", " + s.scalar + ", " + s.algorithm +
                ": measured / predicted (Gershgorin is conservative)",
            s.measured / s.predicted, ">= 1", s.measured >= s.predicted);
      // Euler-Cromer's first step, x1 = x0 - (w dt)^2 x0, starts a mode near w dt = 2 with an
      // amplitude 2 / sin(theta) times x0 (Verlet's: 1), so the nonlinear lattice gives out a
      // little below the linear limit over long horizons: allowed 5 % below, as measured (docs).
      if (s.scene == "cube_rest") {
        const double below = s.algorithm == "euler-cromer" ? 0.05 : 0.01;
        check("stability cube_rest, " + s.scalar + ", " + s.algorithm +
                  ": measured / exact linear limit 2 / w_max",
              s.measured / s.exact, Fmt(1 - below, 3) + " .. 1.01",
              s.measured / s.exact > 1 - below && s.measured / s.exact < 1.01);
      }
    }
  }

  // ---- Files ----
  {
    std::ofstream f(out / "runs.csv");
    f << "scene,scalar,algorithm,purpose,dt,dt_label,steps,duration,max_abs_rel_error,"
         "final_rel_error,drift_slope_per_s,drift_ratio,max_position_error,final_position_error,"
         "max_angular_momentum_rel_error,max_abs_rel_error_before_kick,kick_jump,finite,seconds\n"
      << std::setprecision(10);
    for (const RunResult& r : results)
      f << r.spec.scene << ',' << r.spec.scalar << ',' << Name(r.spec.algorithm) << ','
        << r.spec.purpose << ',' << r.spec.dt << ',' << r.spec.dtLabel << ',' << r.spec.steps
        << ',' << r.duration << ',' << r.maxRel << ',' << r.finalRel << ',' << r.driftSlope << ','
        << r.driftRatio << ',' << r.maxPosError << ',' << r.finalPosError << ','
        << r.maxAngularRel << ',' << r.maxRelBeforeKick << ',' << r.kickJump << ',' << r.finite
        << ',' << r.seconds << '\n';
  }
  {
    std::ofstream f(out / "stability.csv");
    f << "scene,scalar,algorithm,unit,predicted,exact,measured,steps,bound\n" << std::setprecision(10);
    for (const StabilityRow& s : stability)
      f << s.scene << ',' << s.scalar << ',' << s.algorithm << ',' << s.unit << ',' << s.predicted
        << ',' << s.exact << ',' << s.measured << ',' << s.steps << ',' << s.bound << '\n';
  }
  {
    std::ofstream f(out / "orders.csv");
    f << "scene,scalar,algorithm,quantity,order,expected,points\n" << std::setprecision(6);
    for (const OrderRow& o : orders)
      f << o.scene << ',' << o.scalar << ',' << o.algorithm << ',' << o.quantity << ','
        << o.order << ',' << o.expected << ',' << o.points << '\n';
  }
  bool allPass = true;
  for (const Check& c : checks) allPass = allPass && c.pass;
  {
    std::ofstream f(out / "summary.json");
    f << "{\n  \"mode\": \"" << (quick ? "quick" : "full") << "\",\n  \"all_checks_pass\": "
      << (allPass ? "true" : "false") << ",\n  \"cube_dt_predicted\": " << JsonNumber(cubeDtPredicted)
      << ",\n  \"cube_dt_exact_linear\": " << JsonNumber(cubeExact)
      << ",\n  \"cube_damped_dt_predicted\": " << JsonNumber(dampedDtPredicted) << ",\n  \"runs\": [\n";
    for (std::size_t i = 0; i < results.size(); ++i) {
      const RunResult& r = results[i];
      f << "    {\"scene\": \"" << r.spec.scene << "\", \"scalar\": \"" << r.spec.scalar
        << "\", \"algorithm\": \"" << Name(r.spec.algorithm) << "\", \"purpose\": \""
        << r.spec.purpose << "\", \"dt\": " << JsonNumber(r.spec.dt)
        << ", \"dt_label\": " << JsonNumber(r.spec.dtLabel) << ", \"steps\": " << r.spec.steps
        << ", \"max_abs_rel_error\": " << JsonNumber(r.maxRel)
        << ", \"final_rel_error\": " << JsonNumber(r.finalRel)
        << ", \"drift_slope_per_s\": " << JsonNumber(r.driftSlope)
        << ", \"drift_ratio\": " << JsonNumber(r.driftRatio)
        << ", \"max_position_error\": " << JsonNumber(r.maxPosError)
        << ", \"final_position_error\": " << JsonNumber(r.finalPosError)
        << ", \"max_angular_momentum_rel_error\": " << JsonNumber(r.maxAngularRel) << "}"
        << (i + 1 < results.size() ? "," : "") << "\n";
    }
    f << "  ],\n  \"orders\": [\n";
    for (std::size_t i = 0; i < orders.size(); ++i) {
      const OrderRow& o = orders[i];
      f << "    {\"scene\": \"" << o.scene << "\", \"scalar\": \"" << o.scalar
        << "\", \"algorithm\": \"" << o.algorithm << "\", \"quantity\": \"" << o.quantity
        << "\", \"order\": " << JsonNumber(o.order) << ", \"expected\": " << JsonNumber(o.expected)
        << ", \"points\": " << o.points << "}" << (i + 1 < orders.size() ? "," : "") << "\n";
    }
    f << "  ],\n  \"stability\": [\n";
    for (std::size_t i = 0; i < stability.size(); ++i) {
      const StabilityRow& s = stability[i];
      f << "    {\"scene\": \"" << s.scene << "\", \"scalar\": \"" << s.scalar
        << "\", \"algorithm\": \"" << s.algorithm << "\", \"unit\": \"" << s.unit
        << "\", \"predicted\": " << JsonNumber(s.predicted) << ", \"exact\": " << JsonNumber(s.exact)
        << ", \"measured\": " << JsonNumber(s.measured) << ", \"steps\": " << s.steps
        << ", \"bound\": " << JsonNumber(s.bound) << "}" << (i + 1 < stability.size() ? "," : "")
        << "\n";
    }
    f << "  ],\n  \"checks\": [\n";
    for (std::size_t i = 0; i < checks.size(); ++i) {
      const Check& c = checks[i];
      f << "    {\"name\": \"" << c.name << "\", \"measured\": \"" << c.measured
        << "\", \"bound\": \"" << c.bound << "\", \"pass\": " << (c.pass ? "true" : "false") << "}"
        << (i + 1 < checks.size() ? "," : "") << "\n";
    }
    f << "  ]\n}\n";
  }

  // ---- tables.md (spliced into docs/benchmarks.md by plot_energy_drift.py) ----
  {
    std::ofstream f(out / "tables.md");
    f << "#### Oscillator, w dt = 0.01, 10^5 steps (t = 1000 s): max |dE/E0|\n\n"
         "| algorithm | theory | double | float | drift ratio (double) |\n|---|---|---|---|---|\n";
    for (Algorytm a : pm::WszystkieAlgorytmy) {
      const RunResult& d = *find("oscillator", "double", "headline", a).at(0);
      const RunResult& s = *find("oscillator", "float", "headline", a).at(0);
      f << "| " << Name(a) << " | " << Sci(TheoryOscillator(a, 0.01, 1e5), 3) << " | "
        << Sci(d.maxRel, 3) << " | " << Sci(s.maxRel, 3) << " | " << Fmt(d.driftRatio, 2) << " |\n";
    }
    f << "\n#### Fitted convergence order (slope of log error over log dt)\n\n"
         "| scene | error | algorithm | expected | double | float |\n|---|---|---|---|---|---|\n";
    for (const OrderRow& o : orders) {
      if (o.scalar != "double") continue;
      std::string fl = "n/a";
      for (const OrderRow& p : orders)
        if (p.scalar == "float" && p.scene == o.scene && p.quantity == o.quantity &&
            p.algorithm == o.algorithm && p.points >= 2)
          fl = Fmt(p.order, 3) + " (" + std::to_string(p.points) + " pts)";
      f << "| " << o.scene << " | " << o.quantity << " | " << o.algorithm << " | "
        << Fmt(o.expected) << " | " << Fmt(o.order, 3) << " (" << o.points << " pts) | " << fl
        << " |\n";
    }
    f << "\n#### Stability limit: measured against predicted\n\n"
         "| scene | scalar | algorithm | unit | predicted (library) | exact linear | measured | "
         "horizon |\n|---|---|---|---|---|---|---|---|\n";
    for (const StabilityRow& s : stability)
      f << "| " << s.scene << " | " << s.scalar << " | " << s.algorithm << " | " << s.unit << " | "
        << (std::isfinite(s.predicted) ? Sci(s.predicted, 4) : std::string("none")) << " | "
        << Sci(s.exact, 4) << " | " << Sci(s.measured, 4) << " | " << s.steps << " steps |\n";
    f << "\n#### Free fall, dt = 0.01 s, t = 2 s (double)\n\n"
         "| algorithm | dE/E0 at t = 2 s | theory | max position error [m] |\n|---|---|---|---|\n";
    for (Algorytm a : pm::WszystkieAlgorytmy)
      for (const RunResult* r : find("free_fall", "double", "sweep", a))
        if (r->spec.dt == 0.01)
          f << "| " << Name(a) << " | " << Sci(r->finalRel, 4) << " | "
            << (a == Algorytm::Euler ? "+" : a == Algorytm::EulerCromer ? "-" : "")
            << (pm::CzyDrugiegoRzedu(a) ? std::string("0 (exact)")
                                         : Sci(kGravity * kGravity * 0.01 * 2.0 / 2 / 50.5, 4))
            << " | " << Sci(r->maxPosError, 3) << " |\n";
    f << "\n#### Kepler orbit, e = 0.5, 1000 steps per orbit, " << (quick ? 20 : 200)
      << " orbits\n\n| algorithm | scalar | max abs dE/E0 | final dE/E0 | drift ratio | "
         "max abs dL/L0 | final position error [m] |\n|---|---|---|---|---|---|---|\n";
    for (Algorytm a : pm::WszystkieAlgorytmy)
      for (const std::string& scalar : scalars) {
        const RunResult& k = *find("kepler", scalar, "long", a).at(0);
        f << "| " << Name(a) << " | " << scalar << " | " << Sci(k.maxRel, 3) << " | "
          << Sci(k.finalRel, 3) << " | " << Fmt(k.driftRatio, 2) << " | " << Sci(k.maxAngularRel, 2)
          << " | " << Sci(k.finalPosError, 3) << " |\n";
      }
    f << "\n#### Undamped jelly cube, squashed and spinning: max |dE/E0| over "
      << (quick ? "0.25" : "1") << " s (predicted dt limit " << Sci(cubeDtPredicted, 4)
      << " s)\n\n| dt / dt_pred | scalar | euler | euler-cromer | verlet | velocity-verlet | "
         "max abs dL/L0 (verlet) |\n|---|---|---|---|---|---|---|\n";
    for (const std::string& scalar : scalars)
      for (double f0 : {0.5, 0.25, 0.1, 0.05}) {
        f << "| " << f0 << " | " << scalar;
        double ang = NAN;
        for (Algorytm a : pm::WszystkieAlgorytmy)
          for (const RunResult* r : find("cube_spin", scalar, "sweep", a))
            if (r->spec.dtLabel == f0) {
              f << " | " << Sci(r->maxRel, 2);
              if (a == Algorytm::Verlet) ang = r->maxAngularRel;
            }
        f << " | " << Sci(ang, 2) << " |\n";
      }
    f << "\n#### Damped cube with grab, floor and kick: the energy ledger at t = 4 s [J] "
         "(E0 = " << Fmt(CubeDamped<double>().energyScale, 5) << " J)\n\n"
         "| algorithm | scalar | dt / dt_pred | K | U | springs | drag | contacts | grab | "
         "external | max abs residual / E0 (t < 2.9 s) | kick jump [J] | max abs residual / E0 |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (Algorytm a : pm::WszystkieAlgorytmy)
      for (const std::string& scalar : scalars)
        for (const RunResult* r : find("cube_damped", scalar, "sweep", a)) {
          const LedgerRow& l = r->ledger;
          f << "| " << Name(a) << " | " << scalar << " | " << r->spec.dtLabel << " | "
            << Fmt(l.kinetic, 4) << " | " << Fmt(l.potential, 4) << " | "
            << Fmt(l.dissipatedSprings, 4) << " | " << Fmt(l.dissipatedDrag, 4) << " | "
            << Fmt(l.dissipatedContacts, 4) << " | " << Fmt(l.workGrab, 4) << " | "
            << Fmt(l.workExternal, 4) << " | " << Sci(r->maxRelBeforeKick, 2) << " | "
            << Sci(r->kickJump, 3) << " | " << (r->finite ? Sci(r->maxRel, 2) : "diverged")
            << " |\n";
        }
    f << "\n#### Checks against theory (" << (quick ? "--quick" : "full run") << ")\n\n"
         "| check | measured | bound | pass |\n|---|---|---|---|\n";
    const auto cell = [](std::string text) {  // a '|' inside a cell must be escaped
      for (std::size_t at = text.find('|'); at != std::string::npos; at = text.find('|', at + 2))
        text.replace(at, 1, "\\|");
      return text;
    };
    for (const Check& c : checks)
      f << "| " << cell(c.name) << " | " << c.measured << " | " << cell(c.bound) << " | "
        << (c.pass ? "yes" : "**NO**") << " |\n";
  }

  // ---- stdout: the headline and the verdict ----
  std::cout << "energy_drift (" << (quick ? "quick" : "full") << "): " << results.size()
            << " runs, " << stability.size() << " stability searches in "
            << Fmt(progress.Seconds(), 3) << " s; results in " << fs::absolute(out).string() << "\n\n";
  std::cout << "oscillator, w dt = 0.01, 1e5 steps: max |dE/E0| (double / float / theory)\n";
  for (Algorytm a : pm::WszystkieAlgorytmy) {
    const RunResult& d = *find("oscillator", "double", "headline", a).at(0);
    const RunResult& s = *find("oscillator", "float", "headline", a).at(0);
    std::cout << "  " << std::left << std::setw(16) << Name(a) << std::right << Sci(d.maxRel, 3)
              << "  " << Sci(s.maxRel, 3) << "  " << Sci(TheoryOscillator(a, 0.01, 1e5), 3) << "\n";
  }
  std::size_t failed = 0;
  for (const Check& c : checks)
    if (!c.pass) {
      ++failed;
      std::cout << "FAILED: " << c.name << ": measured " << c.measured << ", bound " << c.bound
                << "\n";
    }
  std::cout << "\n" << checks.size() - failed << " of " << checks.size()
            << " checks against theory pass" << (failed ? "" : ".") << "\n";
  return failed && !opt.allowFailures ? 1 : 0;
}
