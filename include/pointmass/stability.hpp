#pragma once
/// \file
/// How large a time step a set can take: the stability limit of each algorithm.
///
/// A spring network linearised at its state is a set of normal modes x'' = -w^2 x - g x'. An
/// explicit algorithm is stable while its one-step map on every mode keeps a spectral radius of
/// at most 1. Two estimates, both from the forces' own stiffness and damping (forces/force.hpp):
///  - the undamped bound dt < 2 / w_max with Gershgorin's bound on w_max^2 (cheap, conservative);
///  - the sharp limit (TGranicaStabilnosci): w_max^2, the largest eigenvalue of M^-1 K over the
///    free points, by Lanczos; g, the damping rate x^T C x / x^T M x of that top mode; then the
///    exact limit of the algorithm's own step map (steppers.hpp) on the mode (w_max, g). With
///    dashpots proportional to the springs, a lower mode has both a lower frequency and less
///    damping, which loosen the limit of Euler-Cromer and the Verlets, so the top mode sets it.
///    Explicit Euler is stable on a damped mode only while dt < g / w^2; its limit also keeps
///    below the least c/k of any point (the Gershgorin sums of C and K).
/// Both are limits of the linearisation: contact and large strains stiffen a set, so a game keeps
/// a margin below them.

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

#include "algorithm.hpp"
#include "forces/force.hpp"
#include "steppers.hpp"
#include "types.hpp"
#define POINTMASS_INCLUDING_PUBLIC_HEADER
#include "detail/finite.hpp"

namespace pointmass {

/// The stability limit of a set and what sets it (TZbiorPunktowMaterialnych::GranicaStabilnosci).
template <typename T>
struct TGranicaStabilnosci {
  T krok = std::numeric_limits<T>::infinity();  ///< Largest stable dt [s]; 0: none is stable.
  T omegaMax = T(0);             ///< Highest angular frequency w_max of the free points [rad/s].
  T tlumienieNajwyzszej = T(0);  ///< Damping rate g of that mode [1/s].
  T stosunekTlumienia = std::numeric_limits<T>::infinity();  ///< Least c/k of a point [s] (Euler).
};

namespace detail {

/// The test oscillator x'' = -w2 x - gamma v, stepped by steppers.hpp on three states at once
/// (the columns: unit x, unit v, unit a), so that one step gives the columns of its linear map.
struct TOscylatorTestowy {
  using M = Eigen::Matrix<double, 1, 3>;
  double w2, gamma;
  M r = M(1, 0, 0), v = M(0, 1, 0), a = M(0, 0, 1), rPoprzednie = M::Zero();
  M rNastepne = M::Zero(), vNastepne = M::Zero(), schowek = M::Zero();

  kroki::TStanKroku<M> Stan() { return {r, v, rPoprzednie, rNastepne, vNastepne, schowek}; }
  double KrokPoprzedni() const { return 1; }
  bool HistoriaVerleta() const { return false; }
  template <typename Dalej>
  void PrzyspieszeniaTeraz(Dalej&& dalej) {
    dalej(0, 3, -w2 * r - gamma * v);
  }
  void PrzygotujPrzyspieszenieTeraz() {}
  const M& PrzyspieszenieTeraz() const { return a; }
  const M& PrzyspieszenieStanuTeraz() const { return a; }
  void DodajDryfZewnetrzny(M&, M&, double) {}
  template <typename Dalej>
  void PrzyspieszeniaPotem(const M& rN, const M& vP, double, Dalej&& dalej) {
    a = -w2 * rN - gamma * vP;
    dalej(0, 3, a);
  }
  void Kinematyka(double) {}
  void PredkosciKinematyczne(M&, double) {}
  void Kontakty(double) {}
  /// Implicit Euler on the oscillator, where the linearisation is exact: (1 + dt gamma +
  /// dt^2 w2) dv = dt (a - dt w2 v), a = -w2 x - gamma v.
  void KrokNiejawny(double dt) {
    const M dv = (dt * (-w2 * r - gamma * v) - dt * dt * w2 * v) / (1 + dt * gamma + dt * dt * w2);
    calkowanie::NiejawnyEuler(r, v, dv, dt, rNastepne, vNastepne);
  }
};

/// The linear map of one step of `algorytm` on (x, v, a). The second-order algorithms carry
/// a(t + dt) from the previous step, evaluated with the predicted velocity; Verlet follows velocity
/// Verlet's trajectory, so it has its map. The first-order ones evaluate a afresh.
inline Eigen::Matrix3d MacierzKroku(Algorytm algorytm, double w2, double gamma, double dt) {
  TOscylatorTestowy u{w2, gamma};
  kroki::PrzygotujKrok(u, algorytm == Algorytm::Verlet ? Algorytm::VelocityVerlet : algorytm, dt);
  if (!CzyDrugiegoRzedu(algorytm)) u.a = -w2 * u.rNastepne - gamma * u.vNastepne;
  Eigen::Matrix3d m;
  m << u.rNastepne, u.vNastepne, u.a;
  return m;
}

/// Spectral radius by Gelfand's formula, rho = lim |M^k|^(1/k), with k = 2^48 reached by
/// normalised repeated squaring (no eigen-solver needed, exact in the limit for any 3 x 3).
/// A map with a non-finite entry has radius infinity.
inline double PromienSpektralny(Eigen::Matrix3d m) {
  if (!detail::WszystkieSkonczone(m)) return std::numeric_limits<double>::infinity();
  double logarytm = 0, potega = 1;
  for (int i = 0; i < 48; ++i) {
    const double norma = m.cwiseAbs().maxCoeff();
    if (!(norma > 0)) return 0;
    m /= norma;
    logarytm += std::log(norma) / potega;
    m = (m * m).eval();
    potega *= 2;
  }
  return std::exp(logarytm);
}

/// Largest dt [s] at which `algorytm` does not amplify the oscillator w2 [1/s^2], gamma [1/s]:
/// bisection on the spectral radius of MacierzKroku, in the units where the oscillator's larger
/// rate is 1, so that the result is scale-free. 0 when no step is stable (explicit Euler without
/// damping), infinite without stiffness and damping, and for implicit Euler, whose map
/// 1 / (1 - dt lambda) has radius below 1 for every dt on a mode with Re lambda <= 0 (A-stable).
template <typename T>
T KrokStabilnyOscylatora(Algorytm algorytm, T w2, T gamma) {
  if ((!(w2 > T(0)) && !(gamma > T(0))) || algorytm == Algorytm::NiejawnyEuler)
    return std::numeric_limits<T>::infinity();
  if (algorytm == Algorytm::Euler && !(gamma > T(0))) return T(0);
  if (!detail::Skonczona(double(w2)) || !detail::Skonczona(double(gamma))) return T(0);
  const double skala = (std::max)(std::sqrt(double(w2)), double(gamma));
  const double w2b = double(w2) / (skala * skala), gammab = double(gamma) / skala;
  // Undamped, the symplectic maps have |lambda| = 1 exactly inside their interval: allow rounding.
  const auto stabilny = [&](double h) {
    return PromienSpektralny(MacierzKroku(algorytm, w2b, gammab, h)) <= 1 + 1e-9;
  };
  double dol = 0, gora = 2;
  for (int i = 0; i < 64 && stabilny(gora); ++i) gora *= 2;
  for (int i = 0; i < 60; ++i) {
    const double srodek = (dol + gora) / 2;
    (stabilny(srodek) ? dol : gora) = srodek;
  }
  return T(dol / skala);
}

/// The largest eigenvalue of the Lanczos tridiagonal (alfa, beta) of k rows, and with `s` its
/// eigenvector. Infinite when an entry is not finite.
inline double NajwiekszaWartoscRitza(const std::vector<double>& alfa,
                                     const std::vector<double>& beta, Eigen::Index k,
                                     Eigen::VectorXd* s = nullptr) {
  for (Eigen::Index j = 0; j < k; ++j)
    if (!detail::Skonczona(alfa[std::size_t(j)]) || !detail::Skonczona(beta[std::size_t(j)]))
      return std::numeric_limits<double>::infinity();
  const Eigen::VectorXd przekatna = Eigen::Map<const Eigen::VectorXd>(alfa.data(), k);
  const Eigen::VectorXd obok = Eigen::Map<const Eigen::VectorXd>(beta.data(), k - 1);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> rozklad;
  rozklad.computeFromTridiagonal(przekatna, obok,
                                 s ? Eigen::ComputeEigenvectors : Eigen::EigenvaluesOnly);
  if (s) *s = rozklad.eigenvectors().col(k - 1);
  return rozklad.eigenvalues()(k - 1);
}

/// The highest mode of M^-1 K over the points of non-zero inverse mass w: its eigenvalue w_max^2
/// [1/s^2] and its shape x in mass-weighted coordinates (u = W^1/2 x is the displacement).
template <typename T, int D>
struct TNajwyzszyMod {
  T omega2 = T(0);
  TMacierz<T, D> ksztalt;
  int iteracje = 0;  ///< Lanczos steps taken.
};

/// Lanczos on A = W^1/2 K W^1/2 (W the diagonal of inverse masses, zero on kinematic points),
/// iloczynK(x, y) adding K x to y. The three-term recurrence without reorthogonalisation: lost
/// orthogonality only repeats converged Ritz values, which leaves the largest one right. Stops at
/// an invariant subspace, when the largest Ritz value has changed by less than kZbieznosc of
/// itself over 8 steps (1e-9, or 64 roundings of T: float's products jitter it by 1e-7), or after
/// the free coordinates' count plus 8 steps (past that a Krylov space has no new direction, only
/// rounding) and at most kIteracje; the value approaches w_max^2 from below. A second pass
/// rebuilds the Ritz vector. Deterministic: the start vector is fixed.
template <typename T, int D, typename IloczynK>
TNajwyzszyMod<T, D> NajwyzszyMod(const TWiersz<T>& w, IloczynK&& iloczynK) {
  constexpr int kIteracje = 400;
  const double kZbieznosc = (std::max)(1e-9, 64 * double(std::numeric_limits<T>::epsilon()));
  const Eigen::Index n = w.size();
  const int krokiNajwyzej = int(std::min<Eigen::Index>(kIteracje, D * (w > T(0)).count() + 8));
  const TWiersz<T> pierwiastek = w.sqrt();
  TMacierz<T, D> start(D, n), u(D, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (int d = 0; d < D; ++d) start(d, i) = T(1 + 0.37 * std::sin(1.7 * double(i) + d));
  start.array().rowwise() *= (w > T(0)).template cast<T>();
  TNajwyzszyMod<T, D> mod;
  mod.ksztalt = TMacierz<T, D>::Zero(D, n);
  const T norma = start.norm();
  if (!(norma > T(0))) return mod;
  std::vector<double> alfa, beta;
  Eigen::VectorXd wektorRitza;
  // Steps the recurrence `kroki` times (the first pass: until converged) and returns how many it
  // took; the second pass sums the Ritz vector of the first.
  const auto przebieg = [&](int kroki, bool drugi) {
    TMacierz<T, D> q = start / norma, poprzedni = TMacierz<T, D>::Zero(D, n), z(D, n);
    double wartosc = 0, betaPoprzednia = 0;
    for (int j = 0; j < kroki; ++j) {
      if (drugi) mod.ksztalt += T(wektorRitza(j)) * q;
      u = (q.array().rowwise() * pierwiastek).matrix();
      z.setZero();
      iloczynK(u, z);
      z.array().rowwise() *= pierwiastek;
      if (!drugi) alfa.push_back(double((q.array() * z.array()).sum()));
      z -= T(alfa[std::size_t(j)]) * q + T(betaPoprzednia) * poprzedni;
      if (!drugi) beta.push_back(double(z.norm()));
      betaPoprzednia = beta[std::size_t(j)];
      if (!(betaPoprzednia > 0) || !detail::Skonczona(betaPoprzednia)) return j + 1;
      if (!drugi && j % 8 == 7) {
        const double nowa = NajwiekszaWartoscRitza(alfa, beta, j + 1);
        if (!detail::Skonczona(nowa) || std::abs(nowa - wartosc) <= kZbieznosc * std::abs(nowa))
          return j + 1;
        wartosc = nowa;
      }
      poprzedni.swap(q);
      q = z / T(betaPoprzednia);
    }
    return kroki;
  };
  const int kroki = przebieg(krokiNajwyzej, false);
  mod.iteracje = kroki;
  const double wartosc = NajwiekszaWartoscRitza(alfa, beta, kroki, &wektorRitza);
  mod.omega2 =
      detail::Skonczona(wartosc) ? T((std::max)(0.0, wartosc)) : std::numeric_limits<T>::infinity();
  if (detail::Skonczona(wartosc)) przebieg(kroki, true);
  return mod;
}

/// Per point, the Gershgorin row sums of the stiffness (first) and damping (second) of `sily`.
template <typename T, typename Sily>
std::pair<TWiersz<T>, TWiersz<T>> SumyNaPunktach(const Sily& sily, Eigen::Index n) {
  std::pair<TWiersz<T>, TWiersz<T>> sumy{TWiersz<T>::Zero(n), TWiersz<T>::Zero(n)};
  sily.DlaKazdej([&](const auto& s) { s.DodajSztywnoscPunktow(sumy.first, sumy.second); });
  return sumy;
}

/// Gershgorin's bound on the largest eigenvalue of M^-1 X from the per-point sums of X, with w the
/// inverse masses (zero on kinematic points, which do not oscillate).
template <typename T>
T Gershgorin(const TWiersz<T>& suma, const TWiersz<T>& w) {
  return w.size() ? (suma * w).maxCoeff() : T(0);
}

/// The undamped bound 2 / w_max of the file's comment [s]: infinite without stiffness.
template <typename T, typename Sily>
T KrokBezTlumienia(const Sily& sily, const TWiersz<T>& w) {
  const T omega2 = Gershgorin(SumyNaPunktach<T>(sily, w.size()).first, w);
  return omega2 > T(0) ? T(2) / std::sqrt(omega2) : std::numeric_limits<T>::infinity();
}

/// The sharp limit of the file's comment for the forces `sily` at the instant `teraz`, w the
/// inverse masses.
template <typename T, int D, typename Sily>
TGranicaStabilnosci<T> GranicaStabilnosci(Algorytm algorytm, const Sily& sily,
                                          const TChwila<T, D>& teraz, const TWiersz<T>& w) {
  TGranicaStabilnosci<T> g;
  const auto [sztywnosc, tlumienie] = SumyNaPunktach<T>(sily, w.size());
  const TNajwyzszyMod<T, D> mod =
      NajwyzszyMod<T, D>(w, [&](const TMacierz<T, D>& x, TMacierz<T, D>& y) {
        sily.DlaKazdej([&](const auto& s) { s.DodajIloczynSztywnosci(teraz, x, y); });
      });
  const T omega2 = (std::min)(mod.omega2, Gershgorin(sztywnosc, w));
  g.omegaMax = std::sqrt(omega2);
  if (omega2 > T(0)) {
    // The top mode's damping rate x^T C x / x^T M x, with u = W^1/2 x its displacement.
    const TMacierz<T, D> u = (mod.ksztalt.array().rowwise() * w.sqrt()).matrix();
    TMacierz<T, D> cu = TMacierz<T, D>::Zero(D, u.cols());
    sily.DlaKazdej([&](const auto& s) { s.DodajIloczynTlumienia(teraz, u, cu); });
    g.tlumienieNajwyzszej =
        (std::max)(T(0), (u.array() * cu.array()).sum() / mod.ksztalt.squaredNorm());
  } else {
    g.tlumienieNajwyzszej = Gershgorin(tlumienie, w);
  }
  g.krok = KrokStabilnyOscylatora(algorytm, omega2, g.tlumienieNajwyzszej);
  for (Eigen::Index i = 0; i < sztywnosc.size(); ++i)
    if (sztywnosc(i) > T(0) && w(i) > T(0))
      g.stosunekTlumienia = (std::min)(g.stosunekTlumienia, tlumienie(i) / sztywnosc(i));
  if (algorytm == Algorytm::Euler) g.krok = (std::min)(g.krok, g.stosunekTlumienia);
  return g;
}

}  // namespace detail
}  // namespace pointmass
