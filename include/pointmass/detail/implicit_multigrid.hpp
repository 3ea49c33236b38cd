#pragma once
/// \file
/// TWielosiatka: an aggregation multigrid V-cycle, the preconditioner of implicit Euler's
/// conjugate gradients (implicit_solver.hpp) on large sets. Block Jacobi alone needs iterations in
/// proportion to the square root of the condition number, which grows with the square of a body's
/// size in springs (a 100 x 100 cloth at a frame step ran out of 200); a V-cycle's smoothing
/// damps the short waves, its coarse levels the long ones (Vanek, Mandel and Brezina, "Algebraic
/// multigrid by smoothed aggregation", 1996; Tamstorf, Jones and McCormick, "Smoothed aggregation
/// multigrid for cloth simulation", 2015, precondition the same system).
///
/// Unsmoothed aggregation: a coarse point is an aggregate of strongly connected finer points
/// (Vanek's three passes), the prolongation P copies an aggregate's value onto its points (the
/// D translations), and the coarse matrix is Galerkin's P^T A P. The fine matrix is a diagonal
/// plus the springs' blocks B on x_a - x_b, and P^T A P is again of that form: a spring inside an
/// aggregate drops out, one between two aggregates adds its block to the edge between them, one
/// to a kinematic point (no unknown) adds its block to the diagonal. So every level is a list of
/// D x D diagonal blocks and edges. The coarsest level is solved by Cholesky's factorisation.
///
/// The cycle is V(1, 1) with block Jacobi smoothing, damped by kOmega, pre and post: a symmetric
/// positive definite preconditioner, as conjugate gradients need. The aggregates are built when
/// the springs' list or the kinematic points change (that solve allocates); a solve otherwise
/// recomputes only the levels' numbers. Every loop runs in one fixed order and Cholesky is plain
/// loops (Eigen's blocked LLT reduces by the packet width): the same bits from every build.

#ifndef POINTMASS_INCLUDING_PUBLIC_HEADER
#error "pointmass/detail headers are internal: include <pointmass/pointmass.hpp>"
#endif

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <tuple>
#include <utility>
#include <vector>

#include "../types.hpp"

namespace pointmass::detail {

/// blok v for a D x D block given as its D * D coefficients column by column: row w is
/// b_w0 v_0 + b_w1 v_1 + ..., in that order (an Eigen product may fuse or pair them by the
/// packet width: docs/determinism.md).
template <typename T, int D, typename V>
TWektor<T, D> RazyBlok(const T* blok, const V& v) {
  TWektor<T, D> wynik;
  for (int w = 0; w < D; ++w) {
    T suma = blok[w] * v(0);
    for (int k = 1; k < D; ++k) suma += blok[k * D + w] * v(k);
    wynik(w) = suma;
  }
  return wynik;
}

template <typename T, int D>
class TWielosiatka {
 public:
  using Macierz = TMacierz<T, D>;
  using Blok = Eigen::Matrix<T, D, D>;

  static constexpr T kOmega = T(0.8);           ///< Damping of the Jacobi smoother.
  static constexpr std::size_t kNajmniej = 48;  ///< A level this small is solved directly.
  static constexpr std::size_t kPoziomy = 12;   ///< At most this many coarse levels.
  static constexpr T kSilne = T(0.02);          ///< Strength of a connection (Vanek: 0.08).
  static constexpr T kNadkorekta = T(1.5);      ///< Over-correction of the coarse solve.

  /// The levels for this solve. The fine matrix is diag(przekatna) I plus the springs' blocks:
  /// krawedzie(f) calls f(a, b, w, w_a) for each block w_a I + w w^T on x_a - x_b, always in one
  /// order; point i has an unknown when wolny(i). Rebuilds the aggregates when the springs or
  /// the free points differ from the last call's.
  template <typename Krawedzie, typename Wolny>
  void Przygotuj(const TWiersz<T>& przekatna, Krawedzie&& krawedzie, Wolny&& wolny) {
    const std::size_t n = std::size_t(przekatna.size());
    bool takieSame = n == wolne_.size();
    for (std::size_t i = 0; takieSame && i < n; ++i) takieSame = wolne_[i] == wolny(i);
    std::size_t k = 0;
    krawedzie([&](std::size_t a, std::size_t b, const TWektor<T, D>&, T) {
      takieSame = takieSame && k < konce_.size() &&
                  konce_[k] == std::make_pair(std::uint32_t(a), std::uint32_t(b));
      ++k;
    });
    if (!takieSame || k != konce_.size()) Zbuduj(przekatna, krawedzie, wolny);
    if (poziomy_.empty()) return;
    Oblicz(przekatna, krawedzie);
  }

  /// Whether the set has coarse levels (else the preconditioner is block Jacobi alone).
  bool Aktywna() const { return !poziomy_.empty(); }

  /// z = B r, the V(1, 1)-cycle, with the fine level's product A(x, y): y = A x, its block Jacobi
  /// W(r, z): z = S D^-1 S r and its filter S(m) (implicit_solver.hpp).
  template <typename Iloczyn, typename Jacobi, typename Filtr>
  void Zastosuj(const Macierz& r, Macierz& z, Iloczyn&& iloczyn, Jacobi&& jacobi, Filtr&& filtr) {
    TPoziom& pierwszy = poziomy_.front();
    jacobi(r, z);
    z *= kOmega;
    iloczyn(z, reszta_);
    reszta_ = r - reszta_;
    filtr(reszta_);
    pierwszy.b.setZero();
    for (std::size_t i = 0; i < wolne_.size(); ++i)
      if (wolne_[i]) pierwszy.b.col(pierwszy.agregat[i]) += reszta_.col(Eigen::Index(i));
    Cykl(0);
    for (std::size_t i = 0; i < wolne_.size(); ++i)
      reszta_.col(Eigen::Index(i)) =
          wolne_[i] ? TWektor<T, D>(pierwszy.x.col(pierwszy.agregat[i])) : TWektor<T, D>::Zero();
    filtr(reszta_);
    z += kNadkorekta * reszta_;
    iloczyn(z, reszta_);
    reszta_ = r - reszta_;
    jacobi(reszta_, poprawka_);
    z += kOmega * poprawka_;
  }

 private:
  /// A coarse level: its points are the aggregates of the finer level's.
  struct TPoziom {
    std::vector<Eigen::Index> agregat;            ///< Of each finer point (with an unknown).
    std::vector<std::uint32_t> poczatek, koniec;  ///< Its edges' ends.
    std::vector<std::int32_t> cel;  ///< The finer level's edge k goes onto edge cel[k] (or -1).
    Eigen::Array<T, D * D, Eigen::Dynamic> bloki, diagonala, odwrotne;  ///< Column-major blocks.
    Macierz x, b, t;
    Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> cholesky;  ///< The coarsest level's L.
    Eigen::Index Liczba() const { return diagonala.cols(); }
  };

  static Blok BlokKrawedzi(const TWektor<T, D>& w, T wa) {
    Blok blok = w * w.transpose();
    blok.diagonal().array() += wa;
    return blok;
  }
  static auto Kolumna(const Blok& blok) {
    return Eigen::Map<const Eigen::Array<T, D * D, 1>>(blok.data());
  }
  template <typename K>
  static Blok ZKolumny(const K& kolumna) {
    Blok blok;
    Eigen::Map<Eigen::Array<T, D * D, 1>>(blok.data()) = kolumna;
    return blok;
  }

  /// The aggregates of a level's points (wolny: has an unknown) over its edges, with the traces
  /// of the edges' blocks (sila) and of the points' own (uziemienie); returns their number.
  static Eigen::Index Agreguj(std::size_t n, const std::vector<unsigned char>& wolny,
                              const std::vector<std::pair<std::uint32_t, std::uint32_t>>& krawedzie,
                              const std::vector<T>& sila, const std::vector<T>& uziemienie,
                              std::vector<Eigen::Index>& agregat) {
    // The strong neighbours of each point, CSR: tr B_ab >= kSilne sqrt(tr A_aa tr A_bb).
    std::vector<T> przekatna = uziemienie;
    for (std::size_t k = 0; k < krawedzie.size(); ++k) {
      przekatna[krawedzie[k].first] += sila[k];
      przekatna[krawedzie[k].second] += sila[k];
    }
    std::vector<std::size_t> pierwszy(n + 1, 0), sasiad;
    const auto silna = [&](std::size_t k) {
      const auto [a, b] = krawedzie[k];
      return wolny[a] && wolny[b] && sila[k] >= kSilne * std::sqrt(przekatna[a] * przekatna[b]);
    };
    for (std::size_t k = 0; k < krawedzie.size(); ++k)
      if (silna(k)) {
        ++pierwszy[krawedzie[k].first + 1];
        ++pierwszy[krawedzie[k].second + 1];
      }
    for (std::size_t i = 0; i < n; ++i) pierwszy[i + 1] += pierwszy[i];
    sasiad.resize(pierwszy[n]);
    std::vector<std::size_t> zapis(pierwszy.begin(), pierwszy.end() - 1);
    for (std::size_t k = 0; k < krawedzie.size(); ++k)
      if (silna(k)) {
        sasiad[zapis[krawedzie[k].first]++] = krawedzie[k].second;
        sasiad[zapis[krawedzie[k].second]++] = krawedzie[k].first;
      }
    constexpr Eigen::Index kBrak = -1;
    agregat.assign(n, kBrak);
    Eigen::Index liczba = 0;
    // 1: a point whose strong neighbours are all free of aggregates roots one with them.
    for (std::size_t i = 0; i < n; ++i) {
      if (!wolny[i] || agregat[i] != kBrak) continue;
      bool wolne = true;
      for (std::size_t s = pierwszy[i]; s < pierwszy[i + 1]; ++s)
        wolne = wolne && agregat[sasiad[s]] == kBrak;
      if (!wolne) continue;
      agregat[i] = liczba;
      for (std::size_t s = pierwszy[i]; s < pierwszy[i + 1]; ++s) agregat[sasiad[s]] = liczba;
      ++liczba;
    }
    // 2: the rest join a neighbouring aggregate of pass 1; 3: what is left roots its own.
    std::vector<Eigen::Index> pierwszaFaza = agregat;
    for (std::size_t i = 0; i < n; ++i) {
      if (!wolny[i] || agregat[i] != kBrak) continue;
      for (std::size_t s = pierwszy[i]; s < pierwszy[i + 1]; ++s)
        if (pierwszaFaza[sasiad[s]] != kBrak) {
          agregat[i] = pierwszaFaza[sasiad[s]];
          break;
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (!wolny[i] || agregat[i] != kBrak) continue;
      agregat[i] = liczba;
      for (std::size_t s = pierwszy[i]; s < pierwszy[i + 1]; ++s)
        if (agregat[sasiad[s]] == kBrak) agregat[sasiad[s]] = liczba;
      ++liczba;
    }
    return liczba;
  }

  /// The levels' structure: aggregates, edges and where each finer edge goes.
  template <typename Krawedzie, typename Wolny>
  void Zbuduj(const TWiersz<T>& przekatna, Krawedzie&& krawedzie, Wolny&& wolny) {
    const std::size_t n = std::size_t(przekatna.size());
    wolne_.resize(n);
    for (std::size_t i = 0; i < n; ++i) wolne_[i] = wolny(i);
    konce_.clear();
    std::vector<T> sila, uziemienie(przekatna.data(), przekatna.data() + n);
    for (T& u : uziemienie) u *= T(D);
    krawedzie([&](std::size_t a, std::size_t b, const TWektor<T, D>& w, T wa) {
      konce_.emplace_back(std::uint32_t(a), std::uint32_t(b));
      const T slad = T(D) * wa + w.squaredNorm();
      sila.push_back(slad);
      // A spring to a point without an unknown grounds the other end.
      if (!wolne_[a]) uziemienie[b] += slad;
      if (!wolne_[b]) uziemienie[a] += slad;
    });
    poziomy_.clear();
    reszta_.resize(D, Eigen::Index(n));
    poprawka_.resize(D, Eigen::Index(n));
    std::vector<std::pair<std::uint32_t, std::uint32_t>> krawedzieNizsze = konce_;
    std::vector<unsigned char> wolnyNizszy = wolne_;
    std::size_t liczbaNizsza = n;
    while (poziomy_.size() < kPoziomy && liczbaNizsza > kNajmniej) {
      TPoziom poziom;
      const Eigen::Index liczba =
          Agreguj(liczbaNizsza, wolnyNizszy, krawedzieNizsze, sila, uziemienie, poziom.agregat);
      if (liczba == 0 || double(liczba) > 0.7 * double(liczbaNizsza)) break;  // no coarsening
      // The edges between aggregates, merged, and the strengths summed onto them.
      std::vector<std::tuple<std::uint32_t, std::uint32_t, std::size_t>> miedzy;
      for (std::size_t k = 0; k < krawedzieNizsze.size(); ++k) {
        const auto [a, b] = krawedzieNizsze[k];
        if (!wolnyNizszy[a] || !wolnyNizszy[b]) continue;
        const Eigen::Index i = poziom.agregat[a], j = poziom.agregat[b];
        if (i != j)
          miedzy.emplace_back(std::uint32_t((std::min)(i, j)), std::uint32_t((std::max)(i, j)), k);
      }
      std::sort(miedzy.begin(), miedzy.end());
      poziom.cel.assign(krawedzieNizsze.size(), -1);
      std::vector<T> silaWyzsza, uziemienieWyzsze(std::size_t(liczba), T(0));
      for (std::size_t i = 0; i < liczbaNizsza; ++i)
        if (wolnyNizszy[i]) uziemienieWyzsze[std::size_t(poziom.agregat[i])] += uziemienie[i];
      for (std::size_t e = 0; e < miedzy.size(); ++e) {
        const auto [i, j, k] = miedzy[e];
        if (e == 0 || i != std::get<0>(miedzy[e - 1]) || j != std::get<1>(miedzy[e - 1])) {
          poziom.poczatek.push_back(i);
          poziom.koniec.push_back(j);
          silaWyzsza.push_back(T(0));
        }
        poziom.cel[k] = std::int32_t(poziom.poczatek.size() - 1);
        silaWyzsza.back() += sila[k];
      }
      const Eigen::Index krawedzi = Eigen::Index(poziom.poczatek.size());
      poziom.bloki.resize(D * D, krawedzi);
      poziom.diagonala.resize(D * D, liczba);
      poziom.odwrotne.resize(D * D, liczba);
      poziom.x.resize(D, liczba);
      poziom.b.resize(D, liczba);
      poziom.t.resize(D, liczba);
      krawedzieNizsze.clear();
      for (Eigen::Index e = 0; e < krawedzi; ++e)
        krawedzieNizsze.emplace_back(poziom.poczatek[std::size_t(e)],
                                     poziom.koniec[std::size_t(e)]);
      wolnyNizszy.assign(std::size_t(liczba), 1);
      liczbaNizsza = std::size_t(liczba);
      sila.swap(silaWyzsza);
      uziemienie.swap(uziemienieWyzsze);
      poziomy_.push_back(std::move(poziom));
    }
    if (!poziomy_.empty()) {
      const Eigen::Index m = D * poziomy_.back().Liczba();
      poziomy_.back().cholesky.resize(m, m);
    }
  }

  /// The levels' numbers from the fine matrix: Galerkin's P^T A P level by level, then each
  /// level's Jacobi blocks and the coarsest's Cholesky factor.
  template <typename Krawedzie>
  void Oblicz(const TWiersz<T>& przekatna, Krawedzie&& krawedzie) {
    TPoziom& pierwszy = poziomy_.front();
    pierwszy.diagonala.setZero();
    pierwszy.bloki.setZero();
    for (std::size_t i = 0; i < wolne_.size(); ++i)
      if (wolne_[i])
        pierwszy.diagonala.col(pierwszy.agregat[i]) +=
            Kolumna(Blok(przekatna(Eigen::Index(i)) * Blok::Identity()));
    std::size_t k = 0;
    krawedzie([&](std::size_t a, std::size_t b, const TWektor<T, D>& w, T wa) {
      const std::size_t e = k++;
      if (!wolne_[a] && !wolne_[b]) return;
      if (pierwszy.cel[e] >= 0) {
        pierwszy.bloki.col(pierwszy.cel[e]) += Kolumna(BlokKrawedzi(w, wa));
      } else if (!wolne_[a] || !wolne_[b]) {  // onto the free end's aggregate
        pierwszy.diagonala.col(pierwszy.agregat[wolne_[a] ? a : b]) += Kolumna(BlokKrawedzi(w, wa));
      }
    });
    for (std::size_t l = 1; l < poziomy_.size(); ++l) {
      const TPoziom& nizszy = poziomy_[l - 1];
      TPoziom& poziom = poziomy_[l];
      poziom.diagonala.setZero();
      poziom.bloki.setZero();
      for (Eigen::Index i = 0; i < nizszy.Liczba(); ++i)
        poziom.diagonala.col(poziom.agregat[std::size_t(i)]) += nizszy.diagonala.col(i);
      for (std::size_t e = 0; e < nizszy.poczatek.size(); ++e)
        if (poziom.cel[e] >= 0)
          poziom.bloki.col(poziom.cel[e]) += nizszy.bloki.col(Eigen::Index(e));
    }
    for (TPoziom& poziom : poziomy_) {
      poziom.odwrotne = poziom.diagonala;
      for (std::size_t e = 0; e < poziom.poczatek.size(); ++e) {
        poziom.odwrotne.col(poziom.poczatek[e]) += poziom.bloki.col(Eigen::Index(e));
        poziom.odwrotne.col(poziom.koniec[e]) += poziom.bloki.col(Eigen::Index(e));
      }
      for (Eigen::Index i = 0; i < poziom.Liczba(); ++i)
        poziom.odwrotne.col(i) = Kolumna(Blok(ZKolumny(poziom.odwrotne.col(i)).inverse()));
    }
    Rozloz(poziomy_.back());
  }

  /// y = A x on a coarse level.
  static void Iloczyn(const TPoziom& poziom, const Macierz& x, Macierz& y) {
    for (Eigen::Index i = 0; i < poziom.Liczba(); ++i)
      y.col(i) = RazyBlok<T, D>(poziom.diagonala.col(i).data(), x.col(i));
    for (std::size_t e = 0; e < poziom.poczatek.size(); ++e) {
      const Eigen::Index a = poziom.poczatek[e], b = poziom.koniec[e];
      const TWektor<T, D> f =
          RazyBlok<T, D>(poziom.bloki.col(Eigen::Index(e)).data(), x.col(a) - x.col(b));
      y.col(a) += f;
      y.col(b) -= f;
    }
  }
  /// x += kOmega D^-1 (b - A x) on a coarse level (x = kOmega D^-1 b when zero).
  static void Wygladz(TPoziom& poziom, bool zero) {
    if (zero) {
      poziom.t = poziom.b;
    } else {
      Iloczyn(poziom, poziom.x, poziom.t);
      poziom.t = poziom.b - poziom.t;
    }
    for (Eigen::Index i = 0; i < poziom.Liczba(); ++i) {
      const TWektor<T, D> krok =
          kOmega * RazyBlok<T, D>(poziom.odwrotne.col(i).data(), poziom.t.col(i));
      if (zero) {
        poziom.x.col(i) = krok;
      } else {
        poziom.x.col(i) += krok;
      }
    }
  }
  /// poziomy_[l].x from poziomy_[l].b: a V(1, 1)-cycle, the coarsest level solved.
  void Cykl(std::size_t l) {
    TPoziom& poziom = poziomy_[l];
    if (l + 1 == poziomy_.size()) {
      RozwiazNajnizszy(poziom);
      return;
    }
    TPoziom& wyzszy = poziomy_[l + 1];
    Wygladz(poziom, true);
    Iloczyn(poziom, poziom.x, poziom.t);
    poziom.t = poziom.b - poziom.t;
    wyzszy.b.setZero();
    for (Eigen::Index i = 0; i < poziom.Liczba(); ++i)
      wyzszy.b.col(wyzszy.agregat[std::size_t(i)]) += poziom.t.col(i);
    Cykl(l + 1);
    for (Eigen::Index i = 0; i < poziom.Liczba(); ++i)
      poziom.x.col(i) += wyzszy.x.col(wyzszy.agregat[std::size_t(i)]);
    Wygladz(poziom, false);
  }

  /// The coarsest level's matrix assembled and factorised, L L^T, in place (plain loops).
  static void Rozloz(TPoziom& poziom) {
    auto& l = poziom.cholesky;
    l.setZero();
    const auto dodaj = [&l](Eigen::Index i, Eigen::Index j, const Blok& blok) {
      l.template block<D, D>(D * i, D * j) += blok;
    };
    for (Eigen::Index i = 0; i < poziom.Liczba(); ++i)
      dodaj(i, i, ZKolumny(poziom.diagonala.col(i)));
    for (std::size_t e = 0; e < poziom.poczatek.size(); ++e) {
      const Blok blok = ZKolumny(poziom.bloki.col(Eigen::Index(e)));
      const Eigen::Index a = poziom.poczatek[e], b = poziom.koniec[e];
      dodaj(a, a, blok);
      dodaj(b, b, blok);
      dodaj(a, b, -blok);
      dodaj(b, a, -blok);
    }
    const Eigen::Index m = l.rows();
    for (Eigen::Index j = 0; j < m; ++j) {
      T d = l(j, j);
      for (Eigen::Index k = 0; k < j; ++k) d -= l(j, k) * l(j, k);
      l(j, j) = std::sqrt((std::max)(d, (std::numeric_limits<T>::min)()));
      for (Eigen::Index i = j + 1; i < m; ++i) {
        T s = l(i, j);
        for (Eigen::Index k = 0; k < j; ++k) s -= l(i, k) * l(j, k);
        l(i, j) = s / l(j, j);
      }
    }
  }
  /// x = A^-1 b on the coarsest level: L y = b, L^T x = y (plain loops).
  static void RozwiazNajnizszy(TPoziom& poziom) {
    const auto& l = poziom.cholesky;
    const Eigen::Index m = l.rows();
    const auto wsp = [](Macierz& v, Eigen::Index k) -> T& { return v(k % D, k / D); };
    for (Eigen::Index i = 0; i < m; ++i) {
      T s = wsp(poziom.b, i);
      for (Eigen::Index k = 0; k < i; ++k) s -= l(i, k) * wsp(poziom.x, k);
      wsp(poziom.x, i) = s / l(i, i);
    }
    for (Eigen::Index i = m - 1; i >= 0; --i) {
      T s = wsp(poziom.x, i);
      for (Eigen::Index k = i + 1; k < m; ++k) s -= l(k, i) * wsp(poziom.x, k);
      wsp(poziom.x, i) = s / l(i, i);
    }
  }

  std::vector<TPoziom> poziomy_;
  std::vector<unsigned char> wolne_;                            ///< Fine points with an unknown.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> konce_;  ///< The fine edges' ends at build.
  Macierz reszta_, poprawka_;
};

}  // namespace pointmass::detail
