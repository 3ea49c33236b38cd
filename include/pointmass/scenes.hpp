#pragma once
/// \file
/// Builders of the article's scenes, shared by tests, examples and benchmarks (as Box2D shares its
/// scenes): the oscillator, the jelly cube, a rope (Lara Croft's braid) and a cloth, and the
/// scenarios built on them: the cube over a floor held by the mouse, the squashed spinning cube.

#include <cstddef>
#include <optional>

#include "forces/spring.hpp"
#include "plane_contact.hpp"
#include "point_set.hpp"

namespace pointmass::sceny {

/// One point on a spring to the origin, the article's oscillator, eq. (5): F = -k r,
/// w = sqrt(k/m), conserved 2E = m v^2 + k x^2 (eq. 18).
template <typename T, int D = 3>
TZbiorPunktowMaterialnych<T, D> Oscylator(T masa, T sztywnosc, const TWektor<T, D>& polozenie,
                                          const TWektor<T, D>& predkosc = TWektor<T, D>::Zero()) {
  TZbiorPunktowMaterialnych<T, D> zbior;
  const std::size_t punkt = zbior.DodajPunkt(masa, polozenie, predkosc);
  if (punkt != zbior.NiepoprawnyIndeks) zbior.DodajKotwice(punkt, sztywnosc, TWektor<T, D>::Zero());
  return zbior;
}

/// Settings of the jelly cube, SI units.
template <typename T>
struct TUstawieniaKostki {
  std::size_t liczbaNaKrawedz = 4;  ///< n: points per edge, n^3 points in all (n >= 2).
  T bok = T(1);                     ///< Edge length [m].
  T masaCalkowita = T(1);           ///< Mass of the whole cube [kg], shared equally.
  T sztywnosc = T(1000);            ///< k of every spring [N/m].
  T zeta = T(0.05);                 ///< Fraction of critical damping of every spring.
  TWektor<T, 3> srodek = TWektor<T, 3>::Zero();    ///< Centre at t = 0 [m].
  TWektor<T, 3> predkosc = TWektor<T, 3>::Zero();  ///< Velocity of every point at t = 0 [m/s].
};

/// Index of lattice point (i, j, k) of a cube with n points per edge.
inline std::size_t IndeksKostki(std::size_t n, std::size_t i, std::size_t j, std::size_t k) {
  return i + n * (j + n * k);
}

/// The jelly cube: an n x n x n lattice, every point joined to its 26 neighbours (edges, face
/// diagonals, body diagonals; each pair once: 3n^2(n-1) + 6n(n-1)^2 + 4(n-1)^3 springs).
template <typename T>
TZbiorPunktowMaterialnych<T, 3> Kostka(const TUstawieniaKostki<T>& u) {
  using Wektor = TWektor<T, 3>;
  TZbiorPunktowMaterialnych<T, 3> zbior;
  const std::size_t n = u.liczbaNaKrawedz;
  if (n < 2) {
    detail::Odrzucono("sceny::Kostka", "liczbaNaKrawedz", n, "must be >= 2");
    return zbior;
  }
  const T odstep = u.bok / T(n - 1);
  const T masa = u.masaCalkowita / T(n * n * n);
  const Wektor naroznik = u.srodek - Wektor::Constant(u.bok / T(2));
  // All points in one call (DodajPunkt one by one would copy O(n^6) bytes for large cubes).
  const Eigen::Index liczba = Eigen::Index(n * n * n);
  TMacierz<T, 3> polozenia(3, liczba);
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t j = 0; j < n; ++j)
      for (std::size_t i = 0; i < n; ++i)
        polozenia.col(Eigen::Index(IndeksKostki(n, i, j, k))) =
            naroznik + odstep * Wektor(T(i), T(j), T(k));
  zbior.DodajPunkty(TWiersz<T>::Constant(liczba, masa), polozenia, u.predkosc.replicate(1, liczba));
  const T tlumienie = TlumienieWzgledne(u.sztywnosc, MasaZredukowana(masa, masa), u.zeta);
  // The 13 "forward" neighbour offsets: with their opposites, all 26 neighbours, each pair once.
  constexpr int sasiedzi[13][3] = {{1, 0, 0},  {0, 1, 0},  {0, 0, 1},  {1, 1, 0},  {1, -1, 0},
                                   {1, 0, 1},  {1, 0, -1}, {0, 1, 1},  {0, 1, -1}, {1, 1, 1},
                                   {1, 1, -1}, {1, -1, 1}, {1, -1, -1}};
  const auto wSiatce = [n](std::size_t x, int d) { return !(d < 0 && x == 0) && x + d < n; };
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t j = 0; j < n; ++j)
      for (std::size_t i = 0; i < n; ++i)
        for (const auto& s : sasiedzi) {
          if (!wSiatce(i, s[0]) || !wSiatce(j, s[1]) || !wSiatce(k, s[2])) continue;
          const T dlugosc = odstep * std::sqrt(T(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]));
          zbior.DodajSprezyne(IndeksKostki(n, i, j, k),
                              IndeksKostki(n, i + s[0], j + s[1], k + s[2]), u.sztywnosc, tlumienie,
                              dlugosc);
        }
  return zbior;
}

/// Settings of a rope (or a braid), SI units.
template <typename T, int D = 3>
struct TUstawieniaLiny {
  std::size_t liczbaPunktow = 20;  ///< Points along the rope (>= 2).
  T dlugosc = T(1);                ///< Rest length [m].
  T masaCalkowita = T(0.2);        ///< [kg].
  T sztywnosc = T(2000);           ///< k of the segment springs [N/m].
  T sztywnoscZginania = T(20);     ///< k of the springs over two segments [N/m]; 0: none.
  T zeta = T(0.3);                 ///< Fraction of critical damping.
  TWektor<T, D> poczatek = TWektor<T, D>::Zero();   ///< First point [m] (pinned).
  TWektor<T, D> kierunek = TWektor<T, D>::UnitX();  ///< Direction the rope is laid in.
};

/// A rope laid straight from its pinned first point, segment springs plus bending springs.
template <typename T, int D = 3>
TZbiorPunktowMaterialnych<T, D> Lina(const TUstawieniaLiny<T, D>& u) {
  TZbiorPunktowMaterialnych<T, D> zbior;
  if (u.liczbaPunktow < 2) {
    detail::Odrzucono("sceny::Lina", "liczbaPunktow", u.liczbaPunktow, "must be >= 2");
    return zbior;
  }
  const T odstep = u.dlugosc / T(u.liczbaPunktow - 1);
  const T masa = u.masaCalkowita / T(u.liczbaPunktow);
  const TWektor<T, D> kierunek = u.kierunek.normalized();
  for (std::size_t i = 0; i < u.liczbaPunktow; ++i)
    zbior.DodajPunkt(masa, u.poczatek + T(i) * odstep * kierunek);
  const T mRed = MasaZredukowana(masa, masa);
  for (std::size_t i = 0; i + 1 < u.liczbaPunktow; ++i)
    zbior.DodajSprezyne(i, i + 1, u.sztywnosc, TlumienieWzgledne(u.sztywnosc, mRed, u.zeta),
                        odstep);
  if (u.sztywnoscZginania > T(0)) {
    const T c = TlumienieWzgledne(u.sztywnoscZginania, mRed, u.zeta);
    for (std::size_t i = 0; i + 2 < u.liczbaPunktow; ++i)
      zbior.DodajSprezyne(i, i + 2, u.sztywnoscZginania, c, T(2) * odstep);
  }
  zbior.PrzypnijPunkt(0);
  return zbior;
}

/// Settings of a cloth, SI units. It lies in the horizontal x-z plane at t = 0.
template <typename T>
struct TUstawieniaTkaniny {
  std::size_t liczbaX = 16, liczbaZ = 16;  ///< Points along x and z (each >= 2).
  T szerokosc = T(1), glebokosc = T(1);    ///< Extent along x and z [m].
  T masaCalkowita = T(0.5);                ///< [kg].
  T sztywnosc = T(200);                    ///< Structural and shear springs [N/m].
  T sztywnoscZginania = T(10);             ///< Springs over two cells [N/m]; 0: none.
  T zeta = T(0.2);                         ///< Fraction of critical damping.
  TWektor<T, 3> naroznik = TWektor<T, 3>(T(-0.5), T(1), T(-0.5));  ///< Point (0, 0) [m].
};

/// Index of cloth point (i along x, j along z).
inline std::size_t IndeksTkaniny(std::size_t liczbaX, std::size_t i, std::size_t j) {
  return i + liczbaX * j;
}

/// A cloth: a grid with structural, shear and bending springs, pinned at corners (0, 0) and
/// (liczbaX - 1, 0).
template <typename T>
TZbiorPunktowMaterialnych<T, 3> Tkanina(const TUstawieniaTkaniny<T>& u) {
  using Wektor = TWektor<T, 3>;
  TZbiorPunktowMaterialnych<T, 3> zbior;
  if (u.liczbaX < 2 || u.liczbaZ < 2) {
    detail::Odrzucono("sceny::Tkanina", "liczbaX * liczbaZ", u.liczbaX * u.liczbaZ,
                      "needs at least 2 points along each side");
    return zbior;
  }
  const std::size_t nx = u.liczbaX, nz = u.liczbaZ;
  const T dx = u.szerokosc / T(nx - 1), dz = u.glebokosc / T(nz - 1);
  const T masa = u.masaCalkowita / T(nx * nz);
  for (std::size_t j = 0; j < nz; ++j)
    for (std::size_t i = 0; i < nx; ++i)
      zbior.DodajPunkt(masa, u.naroznik + Wektor(T(i) * dx, T(0), T(j) * dz));
  const T mRed = MasaZredukowana(masa, masa);
  const auto polacz = [&](std::size_t i, std::size_t j, std::size_t i2, std::size_t j2, T k) {
    zbior.DodajSprezyne(IndeksTkaniny(nx, i, j), IndeksTkaniny(nx, i2, j2), k,
                        TlumienieWzgledne(k, mRed, u.zeta));
  };
  for (std::size_t j = 0; j < nz; ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      if (i + 1 < nx) polacz(i, j, i + 1, j, u.sztywnosc);
      if (j + 1 < nz) polacz(i, j, i, j + 1, u.sztywnosc);
      if (i + 1 < nx && j + 1 < nz) {
        polacz(i, j, i + 1, j + 1, u.sztywnosc);
        polacz(i + 1, j, i, j + 1, u.sztywnosc);
      }
      if (u.sztywnoscZginania > T(0) && i + 2 < nx) polacz(i, j, i + 2, j, u.sztywnoscZginania);
      if (u.sztywnoscZginania > T(0) && j + 2 < nz) polacz(i, j, i, j + 2, u.sztywnoscZginania);
    }
  zbior.PrzypnijPunkt(IndeksTkaniny(nx, 0, 0));
  zbior.PrzypnijPunkt(IndeksTkaniny(nx, nx - 1, 0));
  return zbior;
}

/// Index of the cube's top corner (n - 1, n - 1, n - 1), the one the mouse grabs.
inline std::size_t NaroznikGornyKostki(std::size_t n) {
  return IndeksKostki(n, n - 1, n - 1, n - 1);
}

/// Settings of the jelly cube over a floor, SI units: the article's demo.
template <typename T>
struct TUstawieniaKostkiNadPodloga {
  TUstawieniaKostki<T> kostka;  ///< The cube; put its centre above the floor.
  TWektor<T, 3> grawitacja = TWektor<T, 3>(T(0), T(-9.81), T(0));    ///< g [m/s^2].
  T oporLiniowy = T(0);                                              ///< Air drag gamma [N s/m].
  std::optional<TPlaszczyzna<T, 3>> podloga = TPlaszczyzna<T, 3>{};  ///< The floor; none: nullopt.
  /// The mouse's grab spring on the top corner, its target at the corner: k [N/m], c [N s/m];
  /// k = 0: nothing is grabbed.
  T sztywnoscChwytu = T(0), tlumienieChwytu = T(0);
};

/// The jelly cube under gravity and drag over a floor, optionally grabbed by its top corner.
template <typename T>
TZbiorPunktowMaterialnych<T, 3> KostkaNadPodloga(const TUstawieniaKostkiNadPodloga<T>& u) {
  TZbiorPunktowMaterialnych<T, 3> zbior = Kostka(u.kostka);
  zbior.UstawGrawitacje(u.grawitacja);
  zbior.UstawOporLiniowy(u.oporLiniowy);
  if (u.podloga) zbior.DodajPlaszczyzne(*u.podloga);
  if (u.sztywnoscChwytu > T(0) && zbior.LiczbaPunktow() > 0) {
    const std::size_t naroznik = NaroznikGornyKostki(u.kostka.liczbaNaKrawedz);
    zbior.ChwycPunkt(naroznik, zbior.Polozenie(naroznik), u.sztywnoscChwytu, u.tlumienieChwytu);
  }
  return zbior;
}

/// The jelly cube squashed (each coordinate of every point scaled by skala) and spinning at omega
/// [rad/s] about the origin: v = omega x r. With the undamped cube of default settings, the
/// energy benchmark's test of energy and angular momentum.
template <typename T, typename S, typename W>
TZbiorPunktowMaterialnych<T, 3> WirujacaKostka(const TUstawieniaKostki<T>& u,
                                               const Eigen::MatrixBase<S>& skala,
                                               const Eigen::MatrixBase<W>& omega) {
  TZbiorPunktowMaterialnych<T, 3> zbior = Kostka(u);
  for (std::size_t i = 0; i < zbior.LiczbaPunktow(); ++i) {
    const TWektor<T, 3> r = zbior.Polozenie(i).cwiseProduct(TWektor<T, 3>(skala));
    zbior.UstawPolozenie(i, r);
    zbior.UstawPredkosc(i, TWektor<T, 3>(omega).cross(r));
  }
  return zbior;
}

}  // namespace pointmass::sceny
