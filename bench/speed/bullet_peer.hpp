#pragma once
// Bullet's soft body (the game-engine choice) on the same lattice: nodes at the points, a link
// for every spring. Kept behind this interface so that BT_USE_DOUBLE_PRECISION (Debian's
// -float64 libraries) stays inside bullet_peer.cpp.

#include <cstddef>
#include <memory>
#include <pointmass/pointmass.hpp>

namespace speed {

class BulletPeer {
 public:
  /// A soft body with the set's points (masses, positions) as nodes and its springs as links,
  /// in a soft-rigid world with the set's gravity.
  explicit BulletPeer(const pointmass::TZbiorPunktowMaterialnych<double, 3>& set);
  ~BulletPeer();
  BulletPeer(const BulletPeer&) = delete;
  BulletPeer& operator=(const BulletPeer&) = delete;

  /// One fixed world step of dt (stepSimulation(dt, 0)).
  void Step(double dt);
  /// Centre of the nodes [m] (to show that the body moves and stays finite).
  double CentreY() const;

 private:
  struct World;
  std::unique_ptr<World> world_;
};

}  // namespace speed
