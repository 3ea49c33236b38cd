#pragma once
/// \file
/// The linear solve of Algorytm::NiejawnyEuler (implicit_euler.hpp): preconditioned conjugate
/// gradients, matrix-free, on D x N matrices kept by the set between steps (TNiejawnyEuler).
///
/// Not Eigen's ConjugateGradient, for two reasons: it allocates its four work vectors in every
/// solve (IterativeLinearSolvers/ConjugateGradient.h), which a step must not; and its dot products
/// are Eigen reductions, associated by the packet width, so that an -mavx2 build would round
/// differently from an SSE2 one (docs/determinism.md). The tests hold this solve to Eigen's sparse
/// Cholesky factorisation of the assembled matrix.

#ifndef POINTMASS_INCLUDING_PUBLIC_HEADER
#error "pointmass/detail headers are internal: include <pointmass/pointmass.hpp>"
#endif

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>
#include <vector>

#include "../colliders/collider.hpp"
#include "../forces/force.hpp"
#include "../forces/spring.hpp"
#include "../implicit_euler.hpp"
#include "../types.hpp"
#include "finite.hpp"
#include "implicit_multigrid.hpp"
#include "implicit_product.hpp"
#include "spring_layout.hpp"

namespace pointmass::detail {

/// x . y summed in double in one fixed order, the same bits from every instruction set and thread
/// count: coefficient k in storage order onto partial sum k mod 32 (lane by lane, so that SIMD
/// adds them with no reassociation; four chains of eight, as one chain waits on its adds), the
/// four chains lane by lane, then their eight lanes pairwise.
template <typename T, int D>
double Skalarny(const TMacierz<T, D>& x, const TMacierz<T, D>& y) {
  using Osiem = Eigen::Array<double, 8, 1>;
  using Mapa = Eigen::Map<const Eigen::Array<T, 8, 1>>;
  const T* a = x.data();
  const T* b = y.data();
  Osiem s[4] = {Osiem::Zero(), Osiem::Zero(), Osiem::Zero(), Osiem::Zero()};
  Eigen::Index k = 0;
  for (; k + 32 <= x.size(); k += 32)
    for (Eigen::Index c = 0; c < 4; ++c)
      s[c] +=
          Mapa(a + k + 8 * c).template cast<double>() * Mapa(b + k + 8 * c).template cast<double>();
  for (int j = 0; k < x.size(); ++k, ++j) s[j / 8](j % 8) += double(a[k]) * double(b[k]);
  const Osiem t = (s[0] + s[1]) + (s[2] + s[3]);
  return ((t(0) + t(1)) + (t(2) + t(3))) + ((t(4) + t(5)) + (t(6) + t(7)));
}

/// The sum of a row's coefficients, in double and in order (as Skalarny).
template <typename R>
double SumaPoKolei(const Eigen::DenseBase<R>& wiersz) {
  double suma = 0;
  for (Eigen::Index k = 0; k < wiersz.size(); ++k) suma += double(wiersz(k));
  return suma;
}

/// The work vectors of GradientySprzezone.
template <typename T, int D>
struct TPraceGradientow {
  TMacierz<T, D> r, z, p, q;
};

/// Baraff and Witkin's filtered preconditioned conjugate gradients (1998, sec. 5.3) on A x = b
/// with the constraints S x = S x0 left alone: filtruj(m) applies the filter S (the projection off
/// the constrained directions) to m in place; uklad(x, y) sets y = A x; warunek(r, z) sets
/// z = S P^-1 S r, which keeps the search off the constrained directions. x holds the start, its
/// constrained components at their fixed values, which stay; b is the free components' right-hand
/// side, S (b_full - A (I - S) x), so that S b = b. The start's free part is first scaled to the
/// least A-norm error along it. Stops when r^T z <= tolerancja^2 b^T P^-1 b, after
/// iteracjeNajwyzej iterations, or when p^T A p is not positive (a non-finite state).
template <typename T, int D, typename Filtr, typename Uklad, typename Warunek>
TRaportNiejawny GradientySprzezone(Filtr&& filtruj, Uklad&& uklad, Warunek&& warunek,
                                   const TMacierz<T, D>& b, T tolerancja,
                                   std::size_t iteracjeNajwyzej, TMacierz<T, D>& x,
                                   TPraceGradientow<T, D>& w) {
  TRaportNiejawny raport;
  warunek(b, w.z);
  const double delta0 = Skalarny(b, w.z);
  if (delta0 == 0 || !Skonczona(delta0)) {
    // b = 0: the free components' answer is 0 exactly. A non-finite b (a force that overflowed,
    // a user force's NaN) makes its own points' answer NaN, for the set's check of the state to
    // name them; the others' is 0.
    w.p = x;
    filtruj(w.p);
    x -= w.p;
    if (delta0 == 0) return raport;
    w.p =
        b.unaryExpr([](T e) { return Skonczona(e) ? T(0) : std::numeric_limits<T>::quiet_NaN(); });
    filtruj(w.p);
    x += w.p;
    raport.residuum = std::numeric_limits<double>::quiet_NaN();
    raport.zbiezny = false;
    return raport;
  }
  w.p = x;
  filtruj(w.p);
  uklad(w.p, w.q);
  // The start's free part s scaled to the least A-norm error along it, s^T b / s^T A s (a warm
  // start from the last step's dv: a spinning 1,000-point cube of k = 10^5 N/m at dt = 1/60 s
  // took 58 iterations from it, 14 from it scaled by about 0.95). No product more: A s is the
  // start's residual's.
  const double krzywiznaStartu = Skalarny(w.p, w.q);
  if (krzywiznaStartu > 0) {
    const T skala = T(Skalarny(w.p, b) / krzywiznaStartu);
    if (Skonczona(skala)) {
      // x - s first: x + (skala - 1) s lost the scaled start whole when skala - 1 rounded to -1.
      x = (x - w.p) + skala * w.p;
      w.q *= skala;
    }
  }
  w.r = b - w.q;
  warunek(w.r, w.z);
  w.p = w.z;
  double delta = Skalarny(w.r, w.z);
  const double prog = double(tolerancja) * double(tolerancja) * delta0;
  while (delta > prog && raport.iteracje < iteracjeNajwyzej) {
    uklad(w.p, w.q);
    const double krzywizna = Skalarny(w.p, w.q);
    if (!(krzywizna > 0)) break;
    const T alfa = T(delta / krzywizna);
    x += alfa * w.p;
    w.r -= alfa * w.q;
    warunek(w.r, w.z);
    const double nowa = Skalarny(w.r, w.z);
    w.p = w.z + T(nowa / delta) * w.p;
    delta = nowa;
    ++raport.iteracje;
  }
  raport.residuum = std::sqrt(delta / delta0);
  raport.zbiezny = delta <= prog;
  return raport;
}

/// The implicit step's storage and its solve: (M + dt C + dt^2 K) dv = dt (F - dt K v) on the
/// free points (implicit_euler.hpp). Sized at a set's first implicit step after it grew (that
/// step allocates), never after.
template <typename T, int D>
class TNiejawnyEuler {
 public:
  using Macierz = TMacierz<T, D>;

  /// Solves for dv (Przyrost()) at instant c, F = sila (every force and the one-step forces) on
  /// points of inverse masses w (0: kinematic), the springs' blocks laid out by `uklad` (the
  /// force sweep's, TBlokiPasmowe) or, when it is null, a spring at a time in the order added
  /// (the plain twin, TSprezyny::Bloki); the kinematic points' dv is taken from their
  /// prepared velocity vNastepne, the free points start from `start`. A free point of radius
  /// rho whose gap g = d - rho to a collider closes within the step (g + v_n dt <= 0, v_n relative
  /// to the collider's velocity u) is constrained to arrive on it, v(t+dt) . n = u . n - g / dt
  /// (a speculative contact, as Box2D's; Baraff and Witkin constrain cloth contacts in the solve
  /// likewise), unless the collider would have to pull it (a negative contact impulse): then it
  /// is released and the system solved again; so is a free point that the solve moves onto a
  /// collider (g + v+_n dt <= 0, OgraniczWnikajace) constrained; at most kRozwiazan solves.
  template <typename Sily>
  TRaportNiejawny Rozwiaz(const Sily& sily, const TPasmaSprezyn<T>* uklad,
                          const TNumeracja* numeracja, const TChwila<T, D>& c, const TWiersz<T>& w,
                          const Macierz& sila, const Macierz& vNastepne, const Macierz& start,
                          const std::vector<TZderzacz<T, D>>& zderzacze,
                          const std::vector<T>& promienie, T dt,
                          const TUstawieniaNiejawnegoEulera<T>& ustawienia) {
    const Eigen::Index n = w.size();
    for (Macierz* m :
         {&b_, &bPelne_, &dv_, &prace_.r, &prace_.z, &prace_.p, &prace_.q, &skalowane_, &normalne_})
      m->resize(D, n);
    rodzaj_.resize(std::size_t(n));
    kontakty_.reserve(std::size_t(n));
    kontakty_.clear();
    zderzacz_.resize(std::size_t(n));
    impuls_.setZero(n);
    const TSprezyny<T, D>& sprezyny = sily.template Pobierz<TSprezyny<T, D>>();
    // b = dt F - dt^2 K v; laid out, the springs' K v comes from their blocks of K alone (w_C = 0),
    // which the solve's blocks then replace.
    skalowane_ = c.predkosc * (dt * dt);
    prace_.q.setZero();
    if (uklad) {
      PrzygotujSprezyny(sprezyny, uklad, numeracja, c, T(1), T(0));
      blokiPasm_.Dodaj(skalowane_, prace_.q);
    }
    sily.DlaKazdej([&](const auto& s) {
      if (s.Aktywna() && !(uklad && kSprezyny<decltype(s)>))
        s.DodajIloczynSztywnosci(c, skalowane_, prace_.q);
    });
    bPelne_ = sila * dt - prace_.q;
    PrzygotujSprezyny(sprezyny, uklad, numeracja, c, dt * dt, dt);
    // The start: the kinematic points' dv from their paths, a contact's normal part its landing.
    for (Eigen::Index i = 0; i < n; ++i) {
      rodzaj_[std::size_t(i)] = w(i) > T(0) ? kWolny : kKinematyczny;
      if (rodzaj_[std::size_t(i)] == kKinematyczny) {
        dv_.col(i) = vNastepne.col(i) - c.predkosc.col(i);
        continue;
      }
      // A step that went non-finite leaves no guess worth starting from.
      if (WszystkieSkonczone(start.col(i))) {
        dv_.col(i) = start.col(i);
      } else {
        dv_.col(i).setZero();
      }
      zderzacz_[std::size_t(i)] = kBezZderzacza;
      OgraniczDoZderzacza(i, c, c.predkosc.col(i), c.predkosc.col(i), dv_, promienie, zderzacze,
                          dt);
    }
    ZbudujWarunek(sily, sprezyny, c.masa, dt, ustawienia);
    return RozwiazZKontaktami(sprezyny, c, nullptr, dv_, promienie, zderzacze, dt, ustawienia);
  }

  /// One Newton iteration on the nonlinear backward Euler M dv = dt F(r + dt (v + dv), v + dv),
  /// after Rozwiaz (and with its `uklad`, colliders and radii): with F = sila at the predicted
  /// instant potem = (r + dt (v + dv), v + dv, t + dt) from c = (r, v, t),
  /// solves (M + dt C + dt^2 K) delta = dt F - M dv, K and C at potem, on the free components (the
  /// constraints of Rozwiaz keep theirs; a free point that dv + delta moves onto a collider is
  /// constrained, as in Rozwiaz), and adds delta to dv.
  template <typename Sily>
  TRaportNiejawny Popraw(const Sily& sily, const TPasmaSprezyn<T>* uklad,
                         const TNumeracja* numeracja, const TChwila<T, D>& c,
                         const TChwila<T, D>& potem, const Macierz& sila,
                         const std::vector<TZderzacz<T, D>>& zderzacze,
                         const std::vector<T>& promienie, T dt,
                         const TUstawieniaNiejawnegoEulera<T>& ustawienia) {
    const TSprezyny<T, D>& sprezyny = sily.template Pobierz<TSprezyny<T, D>>();
    PrzygotujSprezyny(sprezyny, uklad, numeracja, potem, dt * dt, dt);
    ZbudujWarunek(sily, sprezyny, potem.masa, dt, ustawienia);
    bPelne_ = sila * dt - (dv_.array().rowwise() * potem.masa).matrix();
    poprawka_.setZero(D, dv_.cols());
    const TRaportNiejawny raport =
        RozwiazZKontaktami(sprezyny, c, &dv_, poprawka_, promienie, zderzacze, dt, ustawienia);
    dv_ += poprawka_;
    return raport;
  }

  /// The points' terms of the energy gate (TZbiorPunktowMaterialnych::KrokBezZyskuEnergii) for
  /// the iterate dv = Przyrost(), v+ = vPo = v + dv, F+ = sila at its end: over the free points
  /// v+ . S (M dv - dt F+) - dv^T M dv / 2 [J], S the solve's filter (a contact's normal impulse
  /// lambda = n . (M dv - dt F+) is booked apart: its work lambda v+ . n is not positive while it
  /// pushes, and where it pulls, max(0, lambda v+ . n) is added), and the kinetic scale
  /// K+ + dv^T M dv / 2 [J].
  template <typename S>
  std::pair<S, S> ZyskPunktow(const TWiersz<T>& masa, const Macierz& vPo, const Macierz& sila,
                              T dt) const {
    S zysk = S(0), skala = S(0);
    for (Eigen::Index i = 0; i < dv_.cols(); ++i) {
      const unsigned char rodzaj = rodzaj_[std::size_t(i)];
      if (rodzaj == kKinematyczny) continue;
      TWektor<T, D> reszta = masa(i) * dv_.col(i) - dt * sila.col(i);
      if (rodzaj == kKontakt) {
        const T impuls = normalne_.col(i).dot(reszta);
        reszta -= impuls * normalne_.col(i);
        // A landing point that the collider pulls down onto it gains work that nothing put in
        // (a tilted cloth gained up to 6e-5 of its energy in its landing frame, 10^4-10^6 N/m).
        if (impuls < T(0))
          zysk += (std::max)(S(0), S(impuls) * S(vPo.col(i).dot(normalne_.col(i))));
      }
      const S skok = S(masa(i)) * S(dv_.col(i).squaredNorm()) / S(2);
      zysk += S(vPo.col(i).dot(reszta)) - skok;
      skala += skok + S(masa(i)) * S(vPo.col(i).squaredNorm()) / S(2);
    }
    return {zysk, skala};
  }

  /// The springs' terms of the energy gate from r to koniec.polozenie: their energy's Bregman
  /// divergence [J] and their dashpots' power at koniec on the points `wolne` counts [W]; from
  /// the layout of the solve when it had one (TBlokiPasmowe::SkladnikiBramki), else the plain
  /// loops (TSprezyny::DywergencjaBregmana, TSprezyny::Moc).
  template <typename S>
  std::pair<S, S> SkladnikiSprezyn(const TSprezyny<T, D>& sprezyny, const Macierz& r,
                                   const TChwila<T, D>& koniec, TWyborPunktow wolne) const {
    if (pasmowe_)
      return blokiPasm_.template SkladnikiBramki<S>(sprezyny.Materialy().data(), r,
                                                    koniec.polozenie, koniec.predkosc, wolne);
    return {sprezyny.template DywergencjaBregmana<S>(r, koniec.polozenie),
            sprezyny.template Moc<S>(koniec, wolne).rozproszona};
  }

  /// After the step's update: each contact's response, relative to its collider's velocity u.
  /// Inelastic: a point that arrived on its collider keeps no approaching normal velocity,
  /// v_n = max(0, v_n). (A bounce, -e v_n as RozwiazKontakt gives the other algorithms, sends a
  /// stiff body's bottom layer into the rest at a frame step; the compressed springs' buckling,
  /// which K leaves out, then gains energy: a 4^3 cube of k = 10^4 N/m went from 6.6 J to 362 J.)
  /// Coulomb friction takes at most mu J off its tangential velocity, J = max(0, lambda) / m +
  /// max(0, -v_n) the normal impulse a unit of mass received. Marks kontakt; appends a record of
  /// each contact to `zapis` when given (its impulse lambda n plus m times the change here);
  /// returns how many points it marked.
  std::size_t Kontakty(const std::vector<TZderzacz<T, D>>& zderzacze, const TWiersz<T>& masa,
                       Macierz& vNastepne, std::vector<unsigned char>& kontakt,
                       std::vector<TKontakt<T, D>>* zapis) const {
    std::size_t liczba = 0;
    for (const Eigen::Index i : kontakty_) {
      if (rodzaj_[std::size_t(i)] != kKontakt) continue;
      const std::size_t k = zderzacz_[std::size_t(i)];
      const TZderzacz<T, D>& z = zderzacze[k];
      const TWektor<T, D> normalna = normalne_.col(i), vPrzed = vNastepne.col(i);
      const T lambda = (std::max)(T(0), impuls_(i));
      vNastepne.col(i) = z.predkosc + PoUderzeniu<T, D>(vPrzed - z.predkosc, normalna, T(0),
                                                        z.tarcie, lambda / masa(i));
      if (!kontakt[std::size_t(i)]) ++liczba;
      kontakt[std::size_t(i)] = 1;
      if (zapis) {
        TKontakt<T, D> zapisany{std::size_t(i), k, normalna};
        zapisany.impuls = lambda * normalna + masa(i) * (vNastepne.col(i) - vPrzed);
        zapis->push_back(zapisany);
      }
    }
    return liczba;
  }

  /// dv of the last solve: the kinematic points' from their paths, the free points' solved.
  Macierz& Przyrost() { return dv_; }

 private:
  static constexpr int kRozwiazan = 3;
  /// zderzacz_ of a point not constrained by a collider in this step.
  static constexpr std::uint32_t kBezZderzacza = (std::numeric_limits<std::uint32_t>::max)();

  /// Solves A x = bPelne_ for the free components of x (its constrained ones stay; to
  /// TUstawieniaNiejawnegoEulera::TolerancjaZderzen() at most on a set with colliders), then again
  /// while the contacts change, at most kRozwiazan times: on dv (baza null) a contact that the
  /// solve has pulling is released (ZwolnijPrzyciagane); a free point that v + baza + x moves onto
  /// a collider is constrained (OgraniczWnikajace). Sets the contacts' impulses.
  TRaportNiejawny RozwiazZKontaktami(const TSprezyny<T, D>& sprezyny, const TChwila<T, D>& c,
                                     const Macierz* baza, Macierz& x,
                                     const std::vector<T>& promienie,
                                     const std::vector<TZderzacz<T, D>>& zderzacze, T dt,
                                     const TUstawieniaNiejawnegoEulera<T>& ustawienia) {
    const auto macierz = [&](const Macierz& z, Macierz& y) { Iloczyn(sprezyny, z, y); };
    const T tolerancja = zderzacze.empty()
                             ? ustawienia.tolerancja
                             : (std::min)(ustawienia.tolerancja,
                                          TUstawieniaNiejawnegoEulera<T>::TolerancjaZderzen());
    TRaportNiejawny raport;
    for (int rozwiazanie = 0; rozwiazanie < kRozwiazan; ++rozwiazanie) {
      // Less the pull of the constrained components on the free ones.
      b_ = bPelne_;
      prace_.p = x;
      Filtruj(prace_.p);
      prace_.r = x - prace_.p;
      if (!prace_.r.isZero(0)) {
        macierz(prace_.r, prace_.q);
        b_ -= prace_.q;
      }
      Filtruj(b_);
      const TRaportNiejawny r =
          GradientySprzezone<T, D>([&](Macierz& m) { Filtruj(m); }, macierz,
                                   [&](const Macierz& z, Macierz& y) { Przybliz(macierz, z, y); },
                                   b_, tolerancja, ustawienia.iteracjeNajwyzej, x, prace_);
      raport.iteracje += r.iteracje;
      raport.residuum = r.residuum;
      raport.zbiezny = r.zbiezny;
      ZachowajPed(macierz, x);
      const bool zwolnione = !baza && ZwolnijPrzyciagane(macierz, x);
      const bool dodane =
          rozwiazanie + 1 < kRozwiazan && OgraniczWnikajace(c, baza, x, promienie, zderzacze, dt);
      if (!zwolnione && !dodane) break;
    }
    UstawImpulsy(macierz, x);
    return raport;
  }

  /// On a set with no constraint, the solution x shifted along the uniform shifts, so that the
  /// step keeps the momentum of the internal forces exactly (their products sum to zero; a
  /// residual of CG need not). Done after each solve, before its contacts are looked for: a loose
  /// solve of a cube bouncing off the floor was shifted 0.17 m/s down after them, and the 3 mm it
  /// then sank in were projected out, with the springs above compressed (5.7 J became 41.7 J).
  template <typename Iloczyny>
  void ZachowajPed(Iloczyny& macierz, Macierz& x) {
    for (const Rodzaj r : rodzaj_)
      if (r != kWolny) return;
    if (x.cols() == 0) return;
    macierz(x, prace_.q);
    // The Galerkin correction on the uniform shifts u: (u^T A u) delta = u^T r, where u^T A u is
    // the sum of the diagonal przekatna_ (the springs' products of a shift are exactly 0).
    TWektor<T, D> reszta;
    for (int d = 0; d < D; ++d) reszta(d) = T(SumaPoKolei(bPelne_.row(d) - prace_.q.row(d)));
    if (!WszystkieSkonczone(reszta)) return;  // a non-finite point keeps its NaN to itself
    x.colwise() += reszta / T(SumaPoKolei(przekatna_));
  }

  /// The contacts' impulses lambda = n . (A x - b) [N s] of the solution x. In a Newton
  /// correction b = dt F+ - M dv, so lambda is the whole impulse at the iterate's end, not an
  /// increment (added to the earlier solve's, a resting contact's came out twice the weight's).
  template <typename Iloczyny>
  void UstawImpulsy(Iloczyny& macierz, const Macierz& x) {
    bool kontakt = false;
    for (const Eigen::Index i : kontakty_) kontakt = kontakt || rodzaj_[std::size_t(i)] == kKontakt;
    if (!kontakt) return;
    macierz(x, prace_.q);
    for (const Eigen::Index i : kontakty_)
      if (rodzaj_[std::size_t(i)] == kKontakt)
        impuls_(i) = TWektor<T, D>(normalne_.col(i)).dot(prace_.q.col(i) - bPelne_.col(i));
  }

  /// Constrains free point i to arrive on the first collider that its sphere reaches within the
  /// step at velocity v: g + dt (v - u) . n <= 0, the gap g = d - rho and the normal n at the
  /// start, u the collider's velocity. The constraint is v+ . n = u . n - g / dt with
  /// v+ = podstawa + x_i, and x_i's normal part is set to it. Returns whether it did.
  bool OgraniczDoZderzacza(Eigen::Index i, const TChwila<T, D>& c, const TWektor<T, D>& v,
                           const TWektor<T, D>& podstawa, Macierz& x,
                           const std::vector<T>& promienie,
                           const std::vector<TZderzacz<T, D>>& zderzacze, T dt) {
    const T promien = std::size_t(i) < promienie.size() ? promienie[std::size_t(i)] : T(0);
    for (std::size_t k = 0; k < zderzacze.size(); ++k) {
      const TOdleglosc<T, D> styk = zderzacze[k].Odleglosc(c.polozenie.col(i));
      const T szczelina = styk.odleglosc - promien;
      if (!(szczelina + dt * (v - zderzacze[k].predkosc).dot(styk.normalna) <= T(0))) continue;
      rodzaj_[std::size_t(i)] = kKontakt;
      // Once a step: a Newton correction may constrain again a point let go (each contact's
      // impulse and friction once, and kontakty_ within its n).
      if (zderzacz_[std::size_t(i)] == kBezZderzacza) kontakty_.push_back(i);
      zderzacz_[std::size_t(i)] = std::uint32_t(k);
      normalne_.col(i) = styk.normalna;
      const T vn = (podstawa - zderzacze[k].predkosc).dot(styk.normalna);
      const T dvn = -szczelina / dt - vn;
      x.col(i) += (dvn - x.col(i).dot(styk.normalna)) * styk.normalna;
      return true;
    }
    return false;
  }

  /// After a solve of x (dv, or a Newton correction of dv = baza): the free points that it moves
  /// onto or into a collider, never constrained in this step, are constrained to arrive on it
  /// (OgraniczDoZderzacza at v+ = v + baza + x), for the next solve. The test at the start sees
  /// only a point's own velocity: one resting 1e-12 m above the floor under a falling body was left
  /// free, pushed 3 cm into the floor by the springs, and projected out by the contacts after the
  /// step, with the springs above it compressed by as much (a jelly cube's landing gained 200 times
  /// its energy at k = 10^4 N/m). Returns whether any was.
  bool OgraniczWnikajace(const TChwila<T, D>& c, const Macierz* baza, Macierz& x,
                         const std::vector<T>& promienie,
                         const std::vector<TZderzacz<T, D>>& zderzacze, T dt) {
    bool dodane = false;
    for (Eigen::Index i = 0; i < x.cols(); ++i) {
      if (rodzaj_[std::size_t(i)] != kWolny ||
          (!baza && zderzacz_[std::size_t(i)] != kBezZderzacza))
        continue;
      TWektor<T, D> podstawa = c.predkosc.col(i);
      if (baza) podstawa += baza->col(i);
      dodane = OgraniczDoZderzacza(i, c, TWektor<T, D>(podstawa + x.col(i)), podstawa, x, promienie,
                                   zderzacze, dt) ||
               dodane;
    }
    return dodane;
  }

  /// Frees the contacts whose impulse n . (A dv - b) came out negative (the plane pulling the
  /// point); whether any was freed.
  template <typename Iloczyny>
  bool ZwolnijPrzyciagane(Iloczyny& macierz, const Macierz& dv) {
    bool zwolnione = false;
    for (const Rodzaj r : rodzaj_) zwolnione = zwolnione || r == kKontakt;
    if (!zwolnione) return false;
    macierz(dv, prace_.q);
    zwolnione = false;
    for (Eigen::Index i = 0; i < dv.cols(); ++i) {
      if (rodzaj_[std::size_t(i)] != kKontakt) continue;
      const TWektor<T, D> normalna = normalne_.col(i);
      if (normalna.dot(prace_.q.col(i) - bPelne_.col(i)) < T(0)) {
        rodzaj_[std::size_t(i)] = kWolny;
        zwolnione = true;
      }
    }
    return zwolnione;
  }

  /// What constrains a point's dv: nothing, its path (all of it), a collider (its normal part).
  enum Rodzaj : unsigned char { kWolny, kKinematyczny, kKontakt };

  template <typename S>
  static constexpr bool kSprezyny = std::is_same_v<std::decay_t<S>, TSprezyny<T, D>>;

  /// The springs' blocks of w_K K + w_C C at instant c: from the layout, or a spring at a time.
  void PrzygotujSprezyny(const TSprezyny<T, D>& sprezyny, const TPasmaSprezyn<T>* uklad,
                         const TNumeracja* numeracja, const TChwila<T, D>& c, T wK, T wC) {
    pasmowe_ = uklad != nullptr;
    if (pasmowe_) {
      blokiPasm_.Przygotuj(*uklad, numeracja, sprezyny.Materialy().data(), c.polozenie, wK, wC);
    } else {
      sprezyny.Bloki(c, wK, wC, osie_, izotropowe_, osiowe_);
    }
  }
  /// f(a, b, w, w_a) for every spring's block w_a I + w w^T.
  template <typename F>
  void DlaBlokowSprezyn(const TSprezyny<T, D>& sprezyny, F&& f) const {
    if (pasmowe_) {
      blokiPasm_.DlaKazdego(f);
      return;
    }
    for (std::size_t k = 0; k < sprezyny.Liczba(); ++k) {
      const Eigen::Index j = Eigen::Index(k);
      f(std::size_t(sprezyny.Lista()[k].a), std::size_t(sprezyny.Lista()[k].b),
        TWektor<T, D>(std::sqrt(osiowe_(j)) * osie_.col(j)), izotropowe_(j));
    }
  }

  /// y = (M + dt C + dt^2 K) x: the point forces' diagonal (ZbudujWarunek), then the springs
  /// from their blocks.
  void Iloczyn(const TSprezyny<T, D>& sprezyny, const Macierz& x, Macierz& y) const {
    y = (x.array().rowwise() * przekatna_).matrix();
    if (pasmowe_) {
      blokiPasm_.Dodaj(x, y);
    } else {
      sprezyny.DodajIloczynBlokow(osie_, izotropowe_, osiowe_, x, y);
    }
  }

  /// Block Jacobi: each free point's D x D block of the matrix, inverted; zero on the kinematic
  /// points (the filter). The forces other than the springs act point by point and isotropically
  /// (forces/force.hpp), so their Gershgorin sums (DodajSztywnoscPunktow) are their blocks: with
  /// the mass they are the diagonal przekatna_ = m + dt sum c + dt^2 sum k, exact in products.
  template <typename Sily>
  void ZbudujWarunek(const Sily& sily, const TSprezyny<T, D>& sprezyny, const TWiersz<T>& masa,
                     T dt, const TUstawieniaNiejawnegoEulera<T>& ustawienia) {
    const Eigen::Index n = masa.size();
    sumaK_.setZero(n);
    sumaC_.setZero(n);
    sily.DlaKazdej([&](const auto& s) {
      if constexpr (!kSprezyny<decltype(s)>) {
        if (s.Aktywna()) s.DodajSztywnoscPunktow(sumaK_, sumaC_);
      }
    });
    przekatna_ = masa + dt * sumaC_ + (dt * dt) * sumaK_;
    odwrotne_.setZero(D * D, n);
    if (pasmowe_) {
      blokiPasm_.DodajPrzekatne(odwrotne_);
    } else {
      for (std::size_t k = 0; k < sprezyny.Liczba(); ++k) {
        const Eigen::Index j = Eigen::Index(k);
        Eigen::Matrix<T, D, D> blok = osiowe_(j) * osie_.col(j) * osie_.col(j).transpose();
        blok.diagonal().array() += izotropowe_(j);
        const Eigen::Map<const Eigen::Array<T, D * D, 1>> wspolczynniki(blok.data());
        odwrotne_.col(Eigen::Index(sprezyny.Lista()[k].a)) += wspolczynniki;
        odwrotne_.col(Eigen::Index(sprezyny.Lista()[k].b)) += wspolczynniki;
      }
    }
    for (Eigen::Index i = 0; i < n; ++i) {
      if (rodzaj_[std::size_t(i)] == kKinematyczny) {
        odwrotne_.col(i).setZero();
        continue;
      }
      Eigen::Matrix<T, D, D> blok = Odwrotny(i);
      blok.diagonal().array() += przekatna_(i);
      const Eigen::Matrix<T, D, D> odwrotny = blok.inverse();
      odwrotne_.col(i) = Eigen::Map<const Eigen::Array<T, D * D, 1>>(odwrotny.data());
    }
    wielosiatkowy_ = std::size_t(n) >= ustawienia.wielosiatkaOd;
    if (!wielosiatkowy_) return;
    wielosiatka_.Przygotuj(
        przekatna_, [&](auto&& f) { DlaBlokowSprezyn(sprezyny, f); },
        [&](std::size_t i) { return rodzaj_[i] != kKinematyczny; });
    wielosiatkowy_ = wielosiatka_.Aktywna();
  }

  /// z = the preconditioner on r: the multigrid V-cycle on a set of at least
  /// TUstawieniaNiejawnegoEulera::wielosiatkaOd points that has coarse levels, else block Jacobi.
  template <typename Iloczyny>
  void Przybliz(Iloczyny& macierz, const Macierz& r, Macierz& z) {
    if (!wielosiatkowy_) {
      Warunek(r, z);
      return;
    }
    wielosiatka_.Zastosuj(
        r, z, macierz, [&](const Macierz& x, Macierz& y) { Warunek(x, y); },
        [&](Macierz& m) { Filtruj(m); });
  }
  /// Point i's block of odwrotne_.
  Eigen::Matrix<T, D, D> Odwrotny(Eigen::Index i) const {
    Eigen::Matrix<T, D, D> blok;
    Eigen::Map<Eigen::Array<T, D * D, 1>>(blok.data()) = odwrotne_.col(i);
    return blok;
  }

  /// S m: the kinematic points' columns zeroed, a contact's normal part taken out.
  void Filtruj(Macierz& m) const {
    for (Eigen::Index i = 0; i < m.cols(); ++i) {
      if (rodzaj_[std::size_t(i)] == kKinematyczny) {
        m.col(i).setZero();
      } else if (rodzaj_[std::size_t(i)] == kKontakt) {
        const TWektor<T, D> normalna = normalne_.col(i);
        m.col(i) -= normalna.dot(m.col(i)) * normalna;
      }
    }
  }
  /// z = block Jacobi on r: every point's block inverse at once, coefficient row by coefficient
  /// row (a kinematic point's is zero), then a contact's replaced by its filtered block's.
  void Warunek(const Macierz& r, Macierz& z) const {
    // One pass a row (D passes of a product and a sum each took 12 % of a 10^4-point cloth's
    // step).
    for (int w = 0; w < D; ++w) {
      if constexpr (D == 3) {
        z.row(w).array() = odwrotne_.row(w) * r.row(0).array() +
                           odwrotne_.row(D + w) * r.row(1).array() +
                           odwrotne_.row(2 * D + w) * r.row(2).array();
      } else {
        z.row(w).array() =
            odwrotne_.row(w) * r.row(0).array() + odwrotne_.row(D + w) * r.row(1).array();
      }
    }
    for (const Eigen::Index i : kontakty_) {
      if (rodzaj_[std::size_t(i)] != kKontakt) continue;
      const TWektor<T, D> normalna = normalne_.col(i);
      // S (S D S)^+ S, the filtered block's own inverse: with H = D^-1 and u = H n, it is
      // H - u u^T / (n . u) (the Schur complement). S H S overstates the tangential block
      // where D couples the normal to it: the V-cycle's smoother then overshot, and the cycle
      // was no longer positive definite (r^T z < 0 on a landing cloth).
      const TWektor<T, D> u = RazyBlok<T, D>(Odwrotny(i).data(), normalna);
      TWektor<T, D> wynik = z.col(i);
      wynik -= (u.dot(r.col(i)) / u.dot(normalna)) * u;
      z.col(i) = wynik - normalna.dot(wynik) * normalna;
    }
  }

  Macierz osie_, b_, bPelne_, dv_, poprawka_, skalowane_, normalne_;
  TWiersz<T> izotropowe_, osiowe_, sumaK_, sumaC_, przekatna_;
  TWielosiatka<T, D> wielosiatka_;
  TBlokiPasmowe<T, D> blokiPasm_;  ///< The springs' blocks when laid out (pasmowe_).
  bool pasmowe_ = false, wielosiatkowy_ = false;
  TWiersz<T> impuls_;  ///< A contact's lambda [N s].
  /// Block Jacobi: point i's inverted D x D block, column-major, in column i; stored row by row,
  /// so that Warunek runs along the points.
  Eigen::Array<T, D * D, Eigen::Dynamic, Eigen::RowMajor> odwrotne_;
  std::vector<Eigen::Index> kontakty_;  ///< Points constrained this step, each once (rodzaj_).
  std::vector<Rodzaj> rodzaj_;
  std::vector<std::uint32_t> zderzacz_;  ///< A contact's collider.
  TPraceGradientow<T, D> prace_;
};

}  // namespace pointmass::detail
