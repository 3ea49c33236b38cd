#include "bullet_peer.hpp"

#include <BulletSoftBody/btSoftBody.h>
#include <BulletSoftBody/btSoftBodyRigidBodyCollisionConfiguration.h>
#include <BulletSoftBody/btSoftRigidDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>

#include <vector>

namespace speed {

struct BulletPeer::World {
  btSoftBodyRigidBodyCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btSoftRigidDynamicsWorld world{&dispatcher, &broadphase, &solver, &configuration};
  std::unique_ptr<btSoftBody> body;
  ~World() {
    if (body) world.removeSoftBody(body.get());
  }
};

BulletPeer::BulletPeer(const pointmass::TZbiorPunktowMaterialnych<double, 3>& set)
    : world_(std::make_unique<World>()) {
  const std::size_t n = set.LiczbaPunktow();
  std::vector<btVector3> x(n);
  std::vector<btScalar> m(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d r = set.Polozenie(i);
    x[i] = btVector3(r.x(), r.y(), r.z());
    m[i] = set.Masa(i);
  }
  const Eigen::Vector3d g = set.Grawitacja();
  btSoftBodyWorldInfo& info = world_->world.getWorldInfo();
  info.m_gravity = btVector3(g.x(), g.y(), g.z());
  world_->world.setGravity(info.m_gravity);
  info.m_sparsesdf.Initialize();
  world_->body = std::make_unique<btSoftBody>(&info, int(n), x.data(), m.data());
  btSoftBody* body = world_->body.get();
  body->m_materials[0]->m_kLST = 1;  // stiffest links Bullet offers
  for (std::size_t s = 0; s < set.LiczbaSprezyn(); ++s) {
    const pointmass::TOpisSprezyny<double> d = set.Sprezyna(s);
    body->appendLink(int(d.a), int(d.b), body->m_materials[0], false);
  }
  body->m_cfg.piterations = 1;  // Bullet's default: one position-solver sweep over the links
  body->m_cfg.kDP = 0.005;      // a little damping, as the library's springs have
  world_->world.addSoftBody(body);
}

BulletPeer::~BulletPeer() = default;

void BulletPeer::Step(double dt) { world_->world.stepSimulation(btScalar(dt), 0, btScalar(dt)); }

double BulletPeer::CentreY() const {
  const btSoftBody& body = *world_->body;
  double sum = 0;
  for (int i = 0; i < body.m_nodes.size(); ++i) sum += body.m_nodes[i].m_x.y();
  return body.m_nodes.size() ? sum / body.m_nodes.size() : 0;
}

}  // namespace speed
