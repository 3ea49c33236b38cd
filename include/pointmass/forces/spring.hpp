#pragma once
/// \file
/// The damped spring of the article (the bond between two Goo balls, an edge of the jelly cube):
/// Hooke's harmonic force, eq. (5), along the spring's axis plus a dashpot on the relative
/// velocity. The law once (SilaSprezyny, its packet form MnoznikSilySprezyny, EnergiaSprezyny),
/// and TSprezyny, the springs of a set as one force.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <tuple>
#include <vector>

#include "force.hpp"
#define POINTMASS_INCLUDING_PUBLIC_HEADER
#include "../detail/exact_sqrt.hpp"
#include "../detail/validation.hpp"

namespace pointmass {

/// Parameters shared by many springs (the speed of the set comes from sharing them).
template <typename T>
struct TMaterialSprezyny {
  T sztywnosc = T(0);        ///< Stiffness k [N/m].
  T tlumienie = T(0);        ///< Damping coefficient c [N s/m]; independent of the time step.
  T dlugoscSwobodna = T(0);  ///< Rest length L [m].

  /// Its fields, in the order of a snapshot (detail/snapshot.hpp).
  template <typename A, typename Ja>
  static void Pola(A& a, Ja& ja) {
    a(ja.sztywnosc);
    a(ja.tlumienie);
    a(ja.dlugoscSwobodna);
  }
  /// k, c, L >= 0 and k L finite (the fast sweep's k L / |d|): false after reporting.
  bool Sprawdz(const char* gdzie) const {
    return detail::WymagajNieujemnej(gdzie, "sztywnosc", sztywnosc) &&
           detail::WymagajNieujemnej(gdzie, "tlumienie", tlumienie) &&
           detail::WymagajNieujemnej(gdzie, "dlugoscSwobodna", dlugoscSwobodna) &&
           detail::WymagajSkonczonej(gdzie, "sztywnosc * dlugoscSwobodna",
                                     sztywnosc * dlugoscSwobodna);
  }
};

/// Description of one spring of a set, as returned by TZbiorPunktowMaterialnych::Sprezyna.
template <typename T>
struct TOpisSprezyny {
  std::size_t a = 0;              ///< First end (point index).
  std::size_t b = 0;              ///< Second end (point index).
  TMaterialSprezyny<T> material;  ///< k [N/m], c [N s/m], L [m].
};

/// Whether a squared length d . d is a normal number, where sqrt(d . d) is |d| to rounding
/// (Dlugosc; the SIMD kernels send the other lanes to the plain forms).
template <typename T>
bool KwadratNormalny(T kwadrat) {
  return kwadrat >= (std::numeric_limits<T>::min)() && kwadrat <= (std::numeric_limits<T>::max)();
}

/// Length |d| [m] of a spring's axis d without overflow or underflow: sqrt(d . d), the bits of
/// d.norm(), while d . d is a normal number; Eigen's scaled stableNorm() where it is not (ends
/// more than 1.3e154 m or less than 1.5e-154 m apart in double).
template <typename Dd>
typename Dd::Scalar Dlugosc(const Eigen::MatrixBase<Dd>& d) {
  const typename Dd::Scalar kwadrat = d.squaredNorm();
  if (KwadratNormalny(kwadrat)) return std::sqrt(kwadrat);
  return d.stableNorm();
}

/// Damped spring force on end i, Hooke plus dashpot along the axis:
/// F_i = (k (|d| - L) + c (v_j - v_i) . u) u,  d = r_j - r_i,  u = d/|d|  [N];  F_j = -F_i.
/// Coincident ends have no axis and get zero force, never NaN.
template <typename T, typename Dd, typename Dv>
Eigen::Matrix<T, Dd::RowsAtCompileTime, 1> SilaSprezyny(const Eigen::MatrixBase<Dd>& d,
                                                        const Eigen::MatrixBase<Dv>& dv,
                                                        const TMaterialSprezyny<T>& material) {
  using Wektor = Eigen::Matrix<T, Dd::RowsAtCompileTime, 1>;
  const T dlugosc = Dlugosc(d);
  if (!(dlugosc > T(0))) return Wektor::Zero(d.rows());
  const Wektor os = d / dlugosc;
  const T sila =
      material.sztywnosc * (dlugosc - material.dlugoscSwobodna) + material.tlumienie * dv.dot(os);
  return sila * os;
}

/// 1/|d| of packets of springs from |d|^2, clamped to the smallest normal number (so that it stays
/// finite for coincident ends): one reciprocal square root. Under POINTMASS_DETERMINISTIC a
/// correctly rounded sqrt and a division instead, the same bits from every build
/// (docs/determinism.md; Eigen's packet rsqrt is an approximation refined by Newton on some
/// instruction sets: detail/exact_sqrt.hpp).
template <typename A>
EIGEN_ALWAYS_INLINE A OdwrotnoscDlugosci(const A& kwadrat) {
  using T = typename A::Scalar;
#ifdef POINTMASS_DETERMINISTIC
  A dlugosc = (kwadrat.max)((std::numeric_limits<T>::min)());
  detail::PierwiastkiDokladne<std::size_t(A::SizeAtCompileTime)>(dlugosc.data());
  return dlugosc.inverse();
#else
  return (kwadrat.max)((std::numeric_limits<T>::min)()).rsqrt();
#endif
}

/// The same force in the form a set evaluates on packets of springs (A: an Eigen array, one lane
/// a spring; d, dv: its D coordinates): F_i = s d with
/// s = k - k L/|d| + c (dv . d)/|d|^2  [N/m],
/// 1/|d| from OdwrotnoscDlugosci and no division; coincident ends get exactly zero force. k,
/// kL = k L and c are scalars or arrays of lanes, each on its own.
template <typename A, std::size_t D, typename K, typename KL, typename C>
EIGEN_ALWAYS_INLINE A MnoznikSilySprezyny(const A (&d)[D], const A (&dv)[D], const K& k,
                                          const KL& kL, const C& c) {
  A kwadrat = d[0].square();
  A rzut = dv[0] * d[0];
  for (std::size_t w = 1; w < D; ++w) {
    kwadrat += d[w].square();
    rzut += dv[w] * d[w];
  }
  const A odwrotnosc = OdwrotnoscDlugosci(kwadrat);
  return k - kL * odwrotnosc + c * rzut * odwrotnosc.square();
}

/// Spring s's block of w_K K_s + w_C C_s (TSprezyny) on packets of springs, as
/// MnoznikSilySprezyny takes them: a I + b u u^T on x_a - x_b with u = d/|d|,
/// a = w_K max(0, k - k L/|d|), b = w_K k + w_C c - a (TSprezyny::Blok, the plain form the tests
/// hold it to). Coincident ends get u = 0: the block w_K k I when L = 0 (exact: F = k d), else 0.
template <typename A, std::size_t D, typename K, typename KL, typename C>
EIGEN_ALWAYS_INLINE void BlokiPakietu(const A (&d)[D], const K& k, const KL& kL, const C& c,
                                      typename A::Scalar wK, typename A::Scalar wC, A (&os)[D],
                                      A& a, A& b) {
  A kwadrat = d[0].square();
  for (std::size_t w = 1; w < D; ++w) kwadrat += d[w].square();
  const A odwrotnosc = OdwrotnoscDlugosci(kwadrat);
  for (std::size_t w = 0; w < D; ++w) os[w] = d[w] * odwrotnosc;
  a = wK * ((k - kL * odwrotnosc).max)(typename A::Scalar(0));
  b = wK * k + wC * c - a;
}

/// Elastic energy of a spring stretched to length |d|: U = k (|d| - L)^2 / 2 [J].
template <typename T, typename Dd>
T EnergiaSprezyny(const Eigen::MatrixBase<Dd>& d, const TMaterialSprezyny<T>& material) {
  const T wydluzenie = Dlugosc(d) - material.dlugoscSwobodna;
  return material.sztywnosc * wydluzenie * wydluzenie / T(2);
}

/// U(d0) - U(d1) - grad U(d1) . (d0 - d1) [J] of a spring moved from d0 to d1 (its energy's
/// Bregman divergence; the gradient is -SilaSprezyny without the dashpot). With e = |d| - L and
/// u = d/|d| it is k (|d0| - |d1|)^2 / 2 + k e1 |d0| |u0 - u1|^2 / 2: a stretch and a turn, each
/// computed without the cancellation of the energies' difference, so that a spring at rest gives
/// exactly 0. Negative only for a spring compressed at d1 that turns (U is not convex there).
template <typename T, typename Dd>
T DywergencjaBregmanaSprezyny(const Eigen::MatrixBase<Dd>& d0, const Eigen::MatrixBase<Dd>& d1,
                              const TMaterialSprezyny<T>& material) {
  const T l0 = Dlugosc(d0), l1 = Dlugosc(d1);
  if (!(l0 > T(0) && l1 > T(0))) {
    const auto zero = Eigen::Matrix<T, Dd::RowsAtCompileTime, 1>::Zero(d0.rows());
    return EnergiaSprezyny(d0, material) - EnergiaSprezyny(d1, material) -
           SilaSprezyny(d1, zero, material).dot(d0 - d1);
  }
  const T skret = (d0 / l0 - d1 / l1).squaredNorm();
  return material.sztywnosc *
         ((l0 - l1) * (l0 - l1) + (l1 - material.dlugoscSwobodna) * l0 * skret) / T(2);
}

/// The power [W] that a spring's dashpot takes from its ends a and b (those counted: naA, naB),
/// -F . v = c (dv . u) (u . v_b) - c (dv . u) (u . v_a), u = d/|d|, d = r_b - r_a, dv = v_b - v_a
/// (SilaSprezyny's dashpot); 0 for coincident ends.
template <typename T, typename Dd, typename Dv>
T MocTlumikaSprezyny(const Eigen::MatrixBase<Dd>& d, const Eigen::MatrixBase<Dv>& va,
                     const Eigen::MatrixBase<Dv>& vb, T tlumienie, bool naA, bool naB) {
  const T dlugosc = Dlugosc(d);
  if (!(dlugosc > T(0))) return T(0);
  const Eigen::Matrix<T, Dd::RowsAtCompileTime, 1> os = d / dlugosc;
  const T sila = tlumienie * (vb - va).dot(os);
  T moc = T(0);
  if (naA) moc -= sila * os.dot(va);
  if (naB) moc += sila * os.dot(vb);
  return moc;
}

/// Reduced mass of two points, m1 m2 / (m1 + m2) [kg]: the mass that oscillates on their spring.
template <typename T>
T MasaZredukowana(T masa1, T masa2) {
  return masa1 * masa2 / (masa1 + masa2);
}

/// Damping coefficient for a fraction zeta of critical damping of a spring k between points of
/// reduced mass mRed: c = 2 zeta sqrt(k mRed) [N s/m]. zeta = 1 is critical, < 1 oscillates.
template <typename T>
T TlumienieWzgledne(T sztywnosc, T masaZredukowana, T zeta) {
  return T(2) * zeta * std::sqrt(sztywnosc * masaZredukowana);
}

/// The springs of a set as one force: the sum of SilaSprezyny over every spring. Materials
/// (k, c, L) are shared by the springs that have equal ones. Per spring s between a and b:
/// stiffness K_s = k (u u^T + max(0, 1 - L/|d|) (I - u u^T)), damping C_s = c u u^T, both acting
/// on x_a - x_b. A compressed spring's transverse stiffness, k (1 - L/|d|) < 0, is left out, as
/// Choi and Ko do ("Stable but responsive cloth", 2002): it is a buckling, which grows at any dt,
/// not an oscillation that limits dt, and it keeps K positive semi-definite. The K without it is
/// at least the true one, so the stability limit from it is on the safe side; with it, a spring
/// collapsed to 1e-100 m has k (1 - L/|d|) = -1e102 and hides its axial mode from Lanczos.
template <typename T, int D = 3>
class TSprezyny {
 public:
  /// One spring: its ends and its material's index.
  struct TSprezyna {
    std::uint32_t a, b, material;

    /// Its fields, in the order of a snapshot (detail/snapshot.hpp).
    template <typename A, typename Ja>
    static void Pola(A& archiwum, Ja& ja) {
      archiwum(ja.a);
      archiwum(ja.b);
      archiwum(ja.material);
    }
  };

  /// Its fields, in the order of a snapshot (detail/snapshot.hpp).
  template <typename A, typename Ja>
  static void Pola(A& a, Ja& ja) {
    a(ja.materialy_);
    a(ja.sprezyny_);
    if constexpr (A::kCzyta) {
      ja.indeksMaterialu_.clear();
      for (std::size_t m = 0; m < ja.materialy_.size(); ++m) {
        const TMaterialSprezyny<T>& x = ja.materialy_[m];
        ja.indeksMaterialu_.try_emplace(
            std::make_tuple(x.sztywnosc, x.tlumienie, x.dlugoscSwobodna), std::uint32_t(m));
      }
    }
  }
  /// Every spring joins two different points below liczbaPunktow with a valid material: what
  /// DodajSprezyne checks one by one, for a restored snapshot. False after reporting.
  bool Sprawdz(const char* gdzie, std::size_t liczbaPunktow) const {
    for (const TMaterialSprezyny<T>& m : materialy_)
      if (!m.Sprawdz(gdzie)) return false;
    for (const TSprezyna& s : sprezyny_)
      if (!detail::WymagajIndeksu(gdzie, "a", s.a, liczbaPunktow) ||
          !detail::WymagajIndeksu(gdzie, "b", s.b, liczbaPunktow) ||
          !detail::WymagajIndeksu(gdzie, "material", s.material, materialy_.size()) ||
          (s.a == s.b && !detail::Odrzucono(gdzie, "b", s.b, "must differ from a")))
        return false;
    return true;
  }

  static constexpr bool zewnetrzna = false;
  bool Aktywna() const { return !sprezyny_.empty(); }
  bool TylkoJedenWatek() const { return false; }

  std::size_t Liczba() const { return sprezyny_.size(); }
  const std::vector<TSprezyna>& Lista() const { return sprezyny_; }
  const std::vector<TMaterialSprezyny<T>>& Materialy() const { return materialy_; }
  TOpisSprezyny<T> Opis(std::size_t s) const {
    return {sprezyny_[s].a, sprezyny_[s].b, materialy_[sprezyny_[s].material]};
  }

  /// Writes into `klasa` the class of each material: materials of equal k and c (whatever their
  /// L) share one, numbered from 0. O(materials); allocates nothing within klasa's capacity.
  void Klasy(std::vector<std::uint32_t>& klasa) const {
    klasa.resize(materialy_.size());
    std::uint32_t liczba = 0;
    const std::tuple<T, T, T>* poprzedni = nullptr;
    for (const auto& [klucz, m] : indeksMaterialu_) {
      if (poprzedni && (std::get<0>(*poprzedni) != std::get<0>(klucz) ||
                        std::get<1>(*poprzedni) != std::get<1>(klucz)))
        ++liczba;
      klasa[m] = liczba;
      poprzedni = &klucz;
    }
  }

  /// Room for n springs in all.
  void Rezerwuj(std::size_t n) { sprezyny_.reserve(n); }
  /// Adds a spring between points a != b (checked by the caller); returns its index.
  std::size_t Dodaj(std::size_t a, std::size_t b, const TMaterialSprezyny<T>& m) {
    // Room first, so that nothing below can fail half way.
    if (sprezyny_.size() == sprezyny_.capacity()) sprezyny_.reserve(2 * sprezyny_.size() + 1);
    if (materialy_.size() == materialy_.capacity()) materialy_.reserve(2 * materialy_.size() + 1);
    const auto [pozycja, nowy] =
        indeksMaterialu_.try_emplace(std::make_tuple(m.sztywnosc, m.tlumienie, m.dlugoscSwobodna),
                                     std::uint32_t(materialy_.size()));
    if (nowy) materialy_.push_back(m);
    sprezyny_.push_back({std::uint32_t(a), std::uint32_t(b), pozycja->second});
    return sprezyny_.size() - 1;
  }

  /// Removes the springs for which usun(s) is true (called once for each s, in increasing
  /// order); the others keep their order, each moving down by the number removed before it.
  /// Their materials stay. Allocates nothing.
  template <typename F>
  void UsunJesli(F&& usun) {
    std::size_t zostaje = 0;
    for (std::size_t s = 0; s < sprezyny_.size(); ++s)
      if (!usun(s)) sprezyny_[zostaje++] = sprezyny_[s];
    sprezyny_.resize(zostaje);
  }
  /// Renumbers the ends by nowy[old index] (kUsuniety for a removed point) and removes the
  /// springs on removed points, the others keeping their order. Allocates nothing.
  void Przenumeruj(const std::vector<std::uint32_t>& nowy) {
    UsunJesli([&](std::size_t s) {
      return nowy[sprezyny_[s].a] == kUsuniety || nowy[sprezyny_[s].b] == kUsuniety;
    });
    for (TSprezyna& s : sprezyny_) {
      s.a = nowy[s.a];
      s.b = nowy[s.b];
    }
  }

  /// The plain loop: each spring once, in the order added (the reference of the fast sweep).
  void DodajSily(const TChwila<T, D>& c, Eigen::Index q0, Eigen::Index n,
                 TMacierz<T, D>& sila) const {
    for (const TSprezyna& s : sprezyny_) {
      const Eigen::Index a = s.a, b = s.b;
      const bool maA = a >= q0 && a < q0 + n, maB = b >= q0 && b < q0 + n;
      if (!maA && !maB) continue;
      const TWektor<T, D> f = SilaSprezyny(TWektor<T, D>(c.polozenie.col(b) - c.polozenie.col(a)),
                                           TWektor<T, D>(c.predkosc.col(b) - c.predkosc.col(a)),
                                           materialy_[s.material]);
      if (maA) sila.col(a) += f;
      if (maB) sila.col(b) -= f;
    }
  }

  template <typename S>
  S EnergiaPotencjalna(const TChwila<T, D>& c, TWyborPunktow wybor) const {
    S suma = S(0);
    for (const TSprezyna& s : sprezyny_)
      if (wybor(s.a) || wybor(s.b))
        suma +=
            S(EnergiaSprezyny(c.polozenie.col(s.b) - c.polozenie.col(s.a), materialy_[s.material]));
    return suma;
  }

  /// B = U(x0) - U(x1) - grad U(x1) . (x0 - x1) [J] summed over the springs
  /// (DywergencjaBregmanaSprezyny): how far their energy at x0 lies above its tangent plane at
  /// x1. Implicit Euler's energy gate (TZbiorPunktowMaterialnych::KrokBezZyskuEnergii).
  template <typename S>
  S DywergencjaBregmana(const TMacierz<T, D>& x0, const TMacierz<T, D>& x1) const {
    S suma = S(0);
    for (const TSprezyna& s : sprezyny_)
      suma += S(DywergencjaBregmanaSprezyny(TWektor<T, D>(x0.col(s.b) - x0.col(s.a)),
                                            TWektor<T, D>(x1.col(s.b) - x1.col(s.a)),
                                            materialy_[s.material]));
    return suma;
  }

  void DodajSileZachowawcza(const TChwila<T, D>& c, TWyborPunktow wybor,
                            TMacierz<T, D>& sila) const {
    for (const TSprezyna& s : sprezyny_) {
      if (!wybor(s.a) && !wybor(s.b)) continue;
      const TWektor<T, D> f =
          SilaSprezyny(TWektor<T, D>(c.polozenie.col(s.b) - c.polozenie.col(s.a)),
                       TWektor<T, D>::Zero(), materialy_[s.material]);
      if (wybor(s.a)) sila.col(s.a) += f;
      if (wybor(s.b)) sila.col(s.b) -= f;
    }
  }

  /// The dashpots' power: -(F . v) summed over the ends that are chosen (a dashpot with a pinned
  /// end counts on its free end only, negative while a moving pin drags through it).
  template <typename S>
  TMoc<S> Moc(const TChwila<T, D>& c, TWyborPunktow wolne) const {
    TMoc<S> moc;
    for (const TSprezyna& s : sprezyny_) {
      const TMaterialSprezyny<T>& m = materialy_[s.material];
      if (!(m.tlumienie > T(0))) continue;
      moc.rozproszona += S(
          MocTlumikaSprezyny(TWektor<T, D>(c.polozenie.col(s.b) - c.polozenie.col(s.a)),
                             TWektor<T, D>(c.predkosc.col(s.a)), TWektor<T, D>(c.predkosc.col(s.b)),
                             m.tlumienie, wolne(s.a), wolne(s.b)));
    }
    return moc;
  }

  void DodajSztywnoscPunktow(TWiersz<T>& sztywnosc, TWiersz<T>& tlumienie) const {
    for (const TSprezyna& s : sprezyny_) {
      const TMaterialSprezyny<T>& m = materialy_[s.material];
      sztywnosc(s.a) += T(2) * m.sztywnosc;
      sztywnosc(s.b) += T(2) * m.sztywnosc;
      tlumienie(s.a) += T(2) * m.tlumienie;
      tlumienie(s.b) += T(2) * m.tlumienie;
    }
  }
  void DodajIloczynSztywnosci(const TChwila<T, D>& c, const TMacierz<T, D>& x,
                              TMacierz<T, D>& y) const {
    Iloczyn(c, x, y, true);
  }
  void DodajIloczynTlumienia(const TChwila<T, D>& c, const TMacierz<T, D>& x,
                             TMacierz<T, D>& y) const {
    Iloczyn(c, x, y, false);
  }

  /// Spring s's block of w_K K_s + w_C C_s (the class comment), a I + b u u^T on x_a - x_b:
  /// a = w_K k max(0, 1 - L/|d|), b = w_K k + w_C c - a, u = d/|d|. Coincident ends have no
  /// axis: a zero block (false).
  static bool Blok(const TMaterialSprezyny<T>& m, const TWektor<T, D>& d, T wK, T wC,
                   TWektor<T, D>& os, T& a, T& b) {
    const T dlugosc = Dlugosc(d);
    if (!(dlugosc > T(0))) return false;
    os = d / dlugosc;
    a = wK * m.sztywnosc * Poprzeczna(m, dlugosc);
    b = wK * m.sztywnosc + wC * m.tlumienie - a;
    return true;
  }
  /// Every spring's block of w_K K + w_C C at instant c (Blok): its axis in a column of osie,
  /// a in izotropowe, b in osiowe; zero for coincident ends. Allocates nothing at their sizes.
  void Bloki(const TChwila<T, D>& c, T wK, T wC, TMacierz<T, D>& osie, TWiersz<T>& izotropowe,
             TWiersz<T>& osiowe) const {
    const Eigen::Index n = Eigen::Index(sprezyny_.size());
    osie.resize(D, n);
    izotropowe.resize(n);
    osiowe.resize(n);
    for (Eigen::Index k = 0; k < n; ++k) {
      const TSprezyna& s = sprezyny_[std::size_t(k)];
      TWektor<T, D> os = TWektor<T, D>::Zero();
      T a = T(0), b = T(0);
      if (!Blok(materialy_[s.material], TWektor<T, D>(c.polozenie.col(s.b) - c.polozenie.col(s.a)),
                wK, wC, os, a, b))
        a = b = T(0);
      osie.col(k) = os;
      izotropowe(k) = a;
      osiowe(k) = b;
    }
  }
  /// y += the blocks of Bloki times x: f = a dx + b u (u . dx), dx = x_a - x_b, onto a and -f
  /// onto b.
  void DodajIloczynBlokow(const TMacierz<T, D>& osie, const TWiersz<T>& izotropowe,
                          const TWiersz<T>& osiowe, const TMacierz<T, D>& x,
                          TMacierz<T, D>& y) const {
    for (std::size_t k = 0; k < sprezyny_.size(); ++k) {
      const Eigen::Index j = Eigen::Index(k);
      DodajBlok(sprezyny_[k], TWektor<T, D>(osie.col(j)), izotropowe(j), osiowe(j), x, y);
    }
  }

 private:
  void Iloczyn(const TChwila<T, D>& c, const TMacierz<T, D>& x, TMacierz<T, D>& y,
               bool sztywnosc) const {
    for (const TSprezyna& s : sprezyny_) {
      TWektor<T, D> os = TWektor<T, D>::Zero();
      T a = T(0), b = T(0);
      if (Blok(materialy_[s.material], TWektor<T, D>(c.polozenie.col(s.b) - c.polozenie.col(s.a)),
               T(sztywnosc), T(!sztywnosc), os, a, b))
        DodajBlok(s, os, a, b, x, y);
    }
  }
  static void DodajBlok(const TSprezyna& s, const TWektor<T, D>& os, T a, T b,
                        const TMacierz<T, D>& x, TMacierz<T, D>& y) {
    const TWektor<T, D> dx = x.col(s.a) - x.col(s.b);
    const TWektor<T, D> f = a * dx + (b * os.dot(dx)) * os;
    y.col(s.a) += f;
    y.col(s.b) -= f;
  }

  /// The transverse factor of K_s: 1 - L/|d| while stretched, 0 while compressed.
  static T Poprzeczna(const TMaterialSprezyny<T>& m, T dlugosc) {
    return (std::max)(T(0), T(1) - m.dlugoscSwobodna / dlugosc);
  }

  std::vector<TSprezyna> sprezyny_;
  std::vector<TMaterialSprezyny<T>> materialy_;
  std::map<std::tuple<T, T, T>, std::uint32_t> indeksMaterialu_;
};

}  // namespace pointmass
