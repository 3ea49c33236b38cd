#pragma once
/// \file
/// Colliders: a shape (a plane, a sphere, a capsule, an oriented box), static or moving at a
/// velocity the game gives it, with restitution and Coulomb friction; contact resolution of the
/// points (each with a radius) against them on the state a step has just produced, for any
/// algorithm; and the record of each contact.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <tuple>
#include <variant>
#include <vector>

#include "../types.hpp"
#include "box.hpp"
#include "capsule.hpp"
#include "distance.hpp"
#include "plane.hpp"
#include "sphere.hpp"
#define POINTMASS_INCLUDING_PUBLIC_HEADER
#include "../detail/validation.hpp"

namespace pointmass {

/// A collider's shape; each answers Odleglosc(r) (distance.hpp).
template <typename T, int D = 3>
using TKsztalt =
    std::variant<TPlaszczyzna<T, D>, TKula<T, D>, TKapsula<T, D>, TProstopadloscian<T, D>>;

/// A collider: a shape, its motion and its surface. Kinematic when predkosc is not zero: each step
/// of dt moves it by predkosc dt (a game may also place it anywhere between steps,
/// UstawZderzacz), and restitution and friction act on the velocity relative to it.
/// E.g. zbior.DodajZderzacz({TKula<double>{srodek, 0.5}}).
template <typename T, int D = 3>
struct TZderzacz {
  TKsztalt<T, D> ksztalt = TPlaszczyzna<T, D>{};
  TWektor<T, D> predkosc = TWektor<T, D>::Zero();  ///< [m/s]; zero: a static collider.
  T restytucja = T(0.3);  ///< Coefficient of restitution e in [0, 1]: -v_n after / v_n before.
  T tarcie = T(0.5);      ///< Coulomb friction coefficient mu >= 0.

  /// The shape's answer for a point at r (distance.hpp).
  TOdleglosc<T, D> Odleglosc(const TWektor<T, D>& r) const {
    return std::visit([&](const auto& k) { return k.Odleglosc(r); }, ksztalt);
  }
  /// Translates the shape by o [m].
  void Przesun(const TWektor<T, D>& o) {
    std::visit([&](auto& k) { k.Przesun(o); }, ksztalt);
  }
  /// The same collider in its stored form (a plane's normal of unit length).
  TZderzacz Znormalizowany() const {
    TZderzacz z = *this;
    std::visit([](auto& k) { k = k.Znormalizowany(); }, z.ksztalt);
    return z;
  }

  /// Its fields, in the order of a snapshot (detail/snapshot.hpp): the shape's index, its fields,
  /// then the motion and the surface.
  template <typename A, typename Ja>
  static void Pola(A& a, Ja& ja) {
    a(ja.ksztalt);
    a(ja.predkosc);
    a(ja.restytucja);
    a(ja.tarcie);
  }
  /// Its parameters at the boundary: false after reporting the bad one.
  bool Sprawdz(const char* gdzie) const {
    return std::visit([&](const auto& k) { return k.Sprawdz(gdzie); }, ksztalt) &&
           detail::WymagajSkonczonej(gdzie, "predkosc", predkosc) &&
           detail::WymagajPrzedzialu(gdzie, "restytucja", restytucja, T(0), T(1)) &&
           detail::WymagajNieujemnej(gdzie, "tarcie", tarcie);
  }
};

/// One point's contact with one collider in a step (TZbiorPunktowMaterialnych::Kontakty, recorded
/// when the set is asked to).
template <typename T, int D = 3>
struct TKontakt {
  /// In zderzacz for a contact with another point, in innyPunkt for one with a collider.
  static constexpr std::size_t kZadnego = (std::numeric_limits<std::size_t>::max)();
  std::size_t punkt = 0;     ///< The point's index.
  std::size_t zderzacz = 0;  ///< The collider's index (Zderzacze()), or kZadnego.
  TWektor<T, D> normalna =
      TWektor<T, D>::Zero();  ///< The surface's unit normal, towards the point.
  /// How deep the point's sphere was in the collider before it was pushed out [m] (0 for implicit
  /// Euler's contacts that its solve kept on the surface).
  T glebokosc = T(0);
  /// The impulse the collider gave the point [N s]: normal and friction together.
  TWektor<T, D> impuls = TWektor<T, D>::Zero();
  /// What the push-out and the bounce did to the point: position and velocity after minus before
  /// [m, m/s] (the energy ledger's; zero for the part implicit Euler's solve did).
  TWektor<T, D> skokPolozenia = TWektor<T, D>::Zero();
  TWektor<T, D> skokPredkosci = TWektor<T, D>::Zero();
  std::size_t innyPunkt = kZadnego;  ///< The other point of a point-point contact, or kZadnego.
};

/// The velocity after a contact's impulse, relative to the collider: an approaching normal
/// velocity v_n < 0 becomes -e v_n (a normal impulse J = -(1 + e) v_n per unit mass, plus
/// `dodatkowy`, a normal impulse per unit mass given otherwise), and the tangential velocity loses
/// at most mu J (Coulomb's law for the impulse), stopping rather than reversing.
template <typename T, int D>
TWektor<T, D> PoUderzeniu(const TWektor<T, D>& vWzgledna, const TWektor<T, D>& normalna, T e, T mu,
                          T dodatkowy = T(0)) {
  const T vn = vWzgledna.dot(normalna);
  const TWektor<T, D> vt = vWzgledna - vn * normalna;
  const T odbicie = vn < T(0) ? -e * vn : vn;
  const T impuls = (vn < T(0) ? -(T(1) + e) * vn : T(0)) + dodatkowy;
  const T vtDlugosc = vt.norm();
  const T zostaje = vtDlugosc > T(0) ? (std::max)(T(0), T(1) - mu * impuls / vtDlugosc) : T(0);
  return vt * zostaje + odbicie * normalna;
}

/// Resolves a point of radius `promien` at r, moving at v, against collider z, whose shape
/// answered `styk` for the point (its distance query, the collider displaced by its motion over
/// the step). Position: a point whose sphere overlaps the shape is moved out along the normal,
/// onto the surface to rounding. Velocity: PoUderzeniu relative to the collider's. With `zasieg` =
/// 0 (the first pass of a step) only an overlapping point is resolved, with the collider's
/// restitution. With `zasieg` > 0 (a relaxation pass after it, which follows a push or an impulse
/// of collisions between points) there is no bounce, and a point apart from the surface by a gap g
/// < zasieg may approach it at no more than g / dt: what approaches faster is slowed to that (an
/// inelastic speculative contact), so that a point a pass left on the surface is not pressed into
/// it by the next.
template <typename T, int D>
void RozwiazKontakt(const TZderzacz<T, D>& z, const TOdleglosc<T, D>& styk, T promien,
                    TWektor<T, D>& r, TWektor<T, D>& v, T dt = T(0), T zasieg = T(0)) {
  const T szczelina = styk.odleglosc - promien;
  if (!(szczelina < zasieg)) return;
  if (szczelina < T(0)) r -= szczelina * styk.normalna;
  const bool pierwszy = !(zasieg > T(0));
  // The closing speed allowed, as a shift of the relative velocity's frame.
  const TWektor<T, D> zblizenie =
      szczelina > T(0) ? TWektor<T, D>(styk.normalna * (szczelina / dt)) : TWektor<T, D>::Zero();
  v = z.predkosc - zblizenie +
      PoUderzeniu<T, D>(TWektor<T, D>(v - z.predkosc + zblizenie), styk.normalna,
                        pierwszy ? z.restytucja : T(0), z.tarcie);
}

namespace detail {

/// The resolution of RozwiazKontaktZKsztaltem for a point its query found within `zasieg` of
/// collider k's surface: kept out of line, as few points of a step reach it.
template <typename T, int D>
EIGEN_DONT_INLINE void RozwiazBliskiKontakt(const TZderzacz<T, D>& z, const TOdleglosc<T, D>& styk,
                                            std::size_t k, Eigen::Index i, std::size_t punkt,
                                            T promien, T masa, T dt, TMacierz<T, D>& r,
                                            TMacierz<T, D>& v, std::vector<unsigned char>& kontakt,
                                            std::vector<TKontakt<T, D>>* zapis, T zasieg) {
  const TWektor<T, D> rPrzed = r.col(i), vPrzed = v.col(i);
  TWektor<T, D> ri = rPrzed, vi = vPrzed;
  RozwiazKontakt(z, styk, promien, ri, vi, dt, zasieg);
  if (!(styk.odleglosc < promien) && vi == vPrzed) return;
  kontakt[punkt] = 1;
  r.col(i) = ri;
  v.col(i) = vi;
  if (zapis)
    zapis->push_back({punkt, k, styk.normalna, (std::max)(T(0), promien - styk.odleglosc),
                      TWektor<T, D>(masa * (vi - vPrzed)), TWektor<T, D>(ri - rPrzed),
                      TWektor<T, D>(vi - vPrzed)});
}

/// Point `punkt` at column i of r and v against collider k (z, of shape `ksztalt`: the query is
/// the concrete shape's, so that a loop over the points inlines it), displaced by `przesuniecie`
/// (its motion over the step dt): notes the collider in `*bliskie` when given and the point's
/// sphere is within `zasiegBliskich` radii of it; RozwiazKontakt, then marks kontakt[punkt] when
/// the point touched (overlapped, or its velocity changed), and appends a record to `zapis`
/// when given.
template <typename T, int D, typename Ksztalt>
EIGEN_ALWAYS_INLINE void RozwiazKontaktZKsztaltem(
    const TZderzacz<T, D>& z, const Ksztalt& ksztalt, std::size_t k,
    const TWektor<T, D>& przesuniecie, Eigen::Index i, std::size_t punkt, T promien, T masa, T dt,
    TMacierz<T, D>& r, TMacierz<T, D>& v, std::vector<unsigned char>& kontakt,
    std::vector<TKontakt<T, D>>* zapis, T zasieg, std::uint64_t* bliskie, double zasiegBliskich) {
  const TOdleglosc<T, D> styk = ksztalt.Odleglosc(r.col(i) - przesuniecie);
  if (bliskie && k < 64 && !(styk.odleglosc - promien >= T(zasiegBliskich) * promien))
    *bliskie |= std::uint64_t(1) << k;
  // What RozwiazKontakt leaves alone (a NaN distance included).
  if (styk.odleglosc - promien < zasieg)
    RozwiazBliskiKontakt(z, styk, k, i, punkt, promien, masa, dt, r, v, kontakt, zapis, zasieg);
}

}  // namespace detail

/// Which colliders a call of RozwiazKontaktyPunktu resolves a point against, and what it notes.
struct TWyborZderzaczy {
  /// Bit k: collider k is resolved (colliders from the 64th on always are).
  std::uint64_t sprawdzane = ~std::uint64_t(0);
  /// When given: bit k set for each collider k whose surface is nearer the point's sphere than
  /// `zasiegBliskich` radii (colliders from the 64th on are not noted).
  std::uint64_t* bliskie = nullptr;
  double zasiegBliskich = 0;
};

/// Resolves point `punkt` (of mass `masa`, radius `promien`), at column i of r and v, against
/// every collider, moved by its velocity over the step dt (RozwiazKontakt, `zasieg` as there), or
/// those `wybor` names: sets kontakt[punkt] when it touched (overlapped, or its velocity
/// changed), and returns whether that newly marked it; appends a record of each contact to
/// `zapis` when given.
template <typename T, int D>
bool RozwiazKontaktyPunktu(const std::vector<TZderzacz<T, D>>& zderzacze, Eigen::Index i,
                           std::size_t punkt, T promien, T masa, T dt, TMacierz<T, D>& r,
                           TMacierz<T, D>& v, std::vector<unsigned char>& kontakt,
                           std::vector<TKontakt<T, D>>* zapis, T zasieg = T(0),
                           const TWyborZderzaczy& wybor = {}) {
  const bool byl = kontakt[punkt];
  for (std::size_t k = 0; k < zderzacze.size(); ++k) {
    if (k < 64 && !((wybor.sprawdzane >> k) & 1u)) continue;
    std::visit(
        [&](const auto& ksztalt) {
          detail::RozwiazKontaktZKsztaltem(
              zderzacze[k], ksztalt, k, TWektor<T, D>(zderzacze[k].predkosc * dt), i, punkt,
              promien, masa, dt, r, v, kontakt, zapis, zasieg, wybor.bliskie, wybor.zasiegBliskich);
        },
        zderzacze[k].ksztalt);
  }
  return !byl && kontakt[punkt];
}

/// RozwiazKontaktyPunktu for every point not marked in `pomin` (the kinematic points, which their
/// path moves); returns how many it newly marked. promienie: the points' radii [m], 0 past its
/// end. With `bliskie` given, each point's TWyborZderzaczy::bliskie mask (within
/// `zasiegBliskich` radii) goes to bliskie[i]. A point's contacts depend on no other point's, so
/// the loop runs collider by collider, each over every point with its shape's query inlined; the
/// records are then put in the order of point and collider, as RozwiazKontaktyPunktu's.
template <typename T, int D>
std::size_t RozwiazKontakty(const std::vector<TZderzacz<T, D>>& zderzacze,
                            const std::vector<T>& promienie,
                            const std::vector<unsigned char>& pomin, const TWiersz<T>& masa, T dt,
                            TMacierz<T, D>& r, TMacierz<T, D>& v,
                            std::vector<unsigned char>& kontakt, std::vector<TKontakt<T, D>>* zapis,
                            std::vector<std::uint64_t>* bliskie = nullptr,
                            double zasiegBliskich = 0) {
  if (zderzacze.empty()) return 0;
  if (bliskie) bliskie->assign(std::size_t(r.cols()), 0);
  const std::size_t przed = zapis ? zapis->size() : 0;
  std::size_t liczba = 0;
  for (std::size_t k = 0; k < zderzacze.size(); ++k) {
    const TWektor<T, D> przesuniecie = zderzacze[k].predkosc * dt;
    std::visit(
        [&](const auto& ksztalt) {
          for (Eigen::Index i = 0; i < r.cols(); ++i) {
            const std::size_t punkt = std::size_t(i);
            if (pomin[punkt]) continue;
            const T promien = punkt < promienie.size() ? promienie[punkt] : T(0);
            const bool byl = kontakt[punkt];
            detail::RozwiazKontaktZKsztaltem(
                zderzacze[k], ksztalt, k, przesuniecie, i, punkt, promien, masa(i), dt, r, v,
                kontakt, zapis, T(0), bliskie ? &(*bliskie)[punkt] : nullptr, zasiegBliskich);
            liczba += !byl && kontakt[punkt];
          }
        },
        zderzacze[k].ksztalt);
  }
  if (zapis)
    std::sort(zapis->begin() + std::ptrdiff_t(przed), zapis->end(),
              [](const TKontakt<T, D>& x, const TKontakt<T, D>& y) {
                return std::tie(x.punkt, x.zderzacz) < std::tie(y.punkt, y.zderzacz);
              });
  return liczba;
}

}  // namespace pointmass
