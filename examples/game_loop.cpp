// A game's frame loop around pointmass (docs/game_loop.md): a cloth dropped on a ball, swept by
// a moving crate, stepped by implicit Euler at a fixed 60 Hz from frames of uneven length, drawn
// each frame from positions interpolated into a float vertex buffer, its impacts counted by the
// contact callback. Also a test (ctest -R game_loop): it fails when the cloth ends up inside a
// collider, goes non-finite, or the crate never touches it.
#include <cmath>
#include <cstdio>
#include <pointmass/pointmass.hpp>
#include <random>
#include <vector>

int main() {
  using namespace pointmass;
  using V = Eigen::Vector3d;

  sceny::TUstawieniaTkaniny<double> cloth;
  cloth.liczbaX = cloth.liczbaZ = 24;
  cloth.naroznik = V(-0.6, 1.2, -0.6);
  cloth.szerokosc = cloth.glebokosc = 1.2;
  TZbiorPunktowMaterialnych<double> set = sceny::Tkanina(cloth);
  set.UstawGrawitacje(V(0, -9.81, 0));
  const double radius = 0.01;  // each point's sphere [m]
  for (std::size_t i = 0; i < set.LiczbaPunktow(); ++i) set.UstawPromien(i, radius);
  set.DodajZderzacz({TPlaszczyzna<double>{}});  // the floor y = 0
  const std::size_t ball = set.DodajZderzacz({TKula<double>{V(0, 0.5, 0), 0.4}});
  TZderzacz<double> crate{TProstopadloscian<double>{V(-1.6, 0.25, 0), V(0.15, 0.25, 0.3)}};
  crate.predkosc = V(0.5, 0, 0);  // kinematic: the set moves it by u dt a step
  crate.tarcie = 0.8;
  const std::size_t box = set.DodajZderzacz(crate);

  // Impacts: contacts whose impulse exceeds a resting point's weight over a step; and the
  // crate's contacts.
  std::size_t impacts = 0, crateContacts = 0;
  const double restingImpulse = 9.81 * set.Masa(0) / 60;
  set.UstawObslugeKontaktow([&](const std::vector<TKontakt<double>>& contacts) {
    for (const TKontakt<double>& c : contacts) {
      if (c.impuls.norm() > 2 * restingImpulse) ++impacts;
      if (c.zderzacz == box) ++crateContacts;
    }
  });

  // The cloth's springs need dt < 0.6 ms explicitly; implicit Euler takes the frame's 1/60 s.
  TStalyKrok<double> loop(1.0 / 60, Algorytm::NiejawnyEuler);
  std::vector<float> vertexBuffer(3 * set.LiczbaPunktow());  // what a renderer uploads
  Eigen::Map<Eigen::Matrix<float, 3, Eigen::Dynamic>> vertices(vertexBuffer.data(), 3,
                                                               Eigen::Index(set.LiczbaPunktow()));
  std::mt19937 random(1);
  std::uniform_real_distribution<double> frameTime(0.8 / 60, 1.25 / 60);  // a jittery 60 Hz

  std::printf("%5s %6s %8s %6s %9s %8s %8s\n", "t [s]", "steps", "impacts", "crate", "lowest y",
              "crate x", "dropped");
  std::size_t steps = 0;
  for (int frame = 1; frame <= 240; ++frame) {
    steps += loop.Klatka(set, frameTime(random));
    loop.Interpoluj(set, vertices);  // no allocation: into the buffer
    if (frame % 60 == 0) {
      const auto& moved = std::get<TProstopadloscian<double>>(set.Zderzacze()[box].ksztalt);
      std::printf("%5.2f %6zu %8zu %6zu %9.4f %8.3f %8.4f\n", set.Czas(), steps, impacts,
                  crateContacts, double(vertices.row(1).minCoeff()), moved.srodek.x(),
                  loop.Porzucone());
    }
  }
  // Every point's sphere outside every collider (to 1 mm: contacts resolve at the step's end,
  // springs then pull for a step), and the state finite.
  double worst = 0;
  for (std::size_t i = 0; i < set.LiczbaPunktow(); ++i)
    for (const TZderzacz<double>& c : set.Zderzacze())
      worst = std::max(worst, radius - c.Odleglosc(set.Polozenie(i)).odleglosc);
  const bool finite = set.Diagnoza().stanSkonczony;
  std::printf("deepest overlap %.2e m, ball %zu, finite %s\n", worst, ball, finite ? "yes" : "no");
  return finite && worst < 1e-3 && impacts > 0 && crateContacts > 0 ? 0 : 1;
}
