#pragma once
// The peers of the speed benchmark (issue 5), written plainly as a user would write them:
//   ArticlePeer - the article's design: one object per point (position, velocity, previous and
//                 next position, next velocity, mass, step number) in a std::vector, springs with
//                 their own k, c, L in a std::vector; forces, then prepare, then commit, point by
//                 point.
//   OdeintPeer  - Boost.Odeint's symplectic_euler over std::vector<double> state, with a plain
//                 force function.
// Both are built from the library's own set (same points, springs, masses, gravity), so that
// they step the same scene; verification against the library is in speed_bench.cpp.
// (Bullet's soft body is in bullet_peer.cpp: it needs BT_USE_DOUBLE_PRECISION in its own unit.)

#include <boost/numeric/odeint/stepper/symplectic_euler.hpp>
#include <cmath>
#include <cstddef>
#include <pointmass/pointmass.hpp>
#include <utility>
#include <vector>

namespace speed {

using Set = pointmass::TZbiorPunktowMaterialnych<double, 3>;
using Vec = Eigen::Vector3d;

/// A spring as a plain program keeps it: both ends and three doubles.
struct PlainSpring {
  std::size_t a, b;
  double k, c, rest;
};

inline std::vector<PlainSpring> PlainSprings(const Set& set) {
  std::vector<PlainSpring> springs;
  springs.reserve(set.LiczbaSprezyn());
  for (std::size_t s = 0; s < set.LiczbaSprezyn(); ++s) {
    const pointmass::TOpisSprezyny<double> d = set.Sprezyna(s);
    springs.push_back(
        {d.a, d.b, d.material.sztywnosc, d.material.tlumienie, d.material.dlugoscSwobodna});
  }
  return springs;
}

/// Damped spring force on end a (the same law as spring.hpp, written out).
inline Vec PlainSpringForce(const Vec& d, const Vec& dv, const PlainSpring& s) {
  const double length = d.norm();
  if (!(length > 0)) return Vec::Zero();
  const Vec axis = d / length;
  return (s.k * (length - s.rest) + s.c * dv.dot(axis)) * axis;
}

/// The article's design. Supports every algorithm with the library's semantics (velocity of the
/// same instant, second-order Verlet start, damping at the predicted velocity) so that all four
/// can be verified; one force evaluation per step for the second-order ones, as in the library.
class ArticlePeer {
 public:
  struct Point {  // the article's TPunktMaterialny, Listing 1
    Vec polozenie, predkosc, poprzedniePolozenie, nastepnePolozenie, nastepnaPredkosc;
    double masa;
    std::size_t numerKroku = 0;
  };

  explicit ArticlePeer(const Set& set) : springs_(PlainSprings(set)), gravity_(set.Grawitacja()) {
    for (std::size_t i = 0; i < set.LiczbaPunktow(); ++i) {
      const Vec r = set.Polozenie(i);
      points_.push_back({r, set.Predkosc(i), r, r, Vec::Zero(), set.Masa(i)});
    }
    force_.assign(points_.size(), Vec::Zero());
    nextForce_.assign(points_.size(), Vec::Zero());
    predicted_.assign(points_.size(), Vec::Zero());
  }

  void Step(double dt, pointmass::Algorytm algorithm) {
    using pointmass::Algorytm;
    if (algorithm == Algorytm::Euler || algorithm == Algorytm::EulerCromer) {
      Forces(Positions(), Velocities(), force_);
      for (std::size_t i = 0; i < points_.size(); ++i) {  // prepare, point by point
        Point& p = points_[i];
        const Vec a = force_[i] / p.masa;
        p.nastepnaPredkosc = p.predkosc + a * dt;
        p.nastepnePolozenie =
            p.polozenie + (algorithm == Algorytm::Euler ? p.predkosc : p.nastepnaPredkosc) * dt;
      }
    } else {
      if (!haveForce_) Forces(Positions(), Velocities(), force_);
      for (std::size_t i = 0; i < points_.size(); ++i) {
        Point& p = points_[i];
        const Vec a = force_[i] / p.masa;
        if (algorithm == Algorytm::Verlet) {
          const Vec previous = verletHistory_
                                   ? p.poprzedniePolozenie
                                   : Vec(p.polozenie - p.predkosc * dt + a * (dt * dt / 2));
          p.nastepnePolozenie = 2 * p.polozenie - previous + a * (dt * dt);
          p.nastepnaPredkosc = (p.nastepnePolozenie - p.polozenie) / dt;  // v(t + dt/2)
        } else {
          p.nastepnaPredkosc = p.predkosc + a * (dt / 2);
          p.nastepnePolozenie = p.polozenie + p.nastepnaPredkosc * dt;
        }
        predicted_[i] = p.nastepnaPredkosc + a * (dt / 2);
      }
      std::vector<Vec>& next = scratch_;
      next.resize(points_.size());
      for (std::size_t i = 0; i < points_.size(); ++i) next[i] = points_[i].nastepnePolozenie;
      Forces(next, predicted_, nextForce_);
      for (std::size_t i = 0; i < points_.size(); ++i)
        points_[i].nastepnaPredkosc += nextForce_[i] / points_[i].masa * (dt / 2);
      force_.swap(nextForce_);
      haveForce_ = true;
      verletHistory_ = algorithm == Algorytm::Verlet;
    }
    for (Point& p : points_) {  // commit, point by point (WykonajRuch)
      p.poprzedniePolozenie = p.polozenie;
      p.polozenie = p.nastepnePolozenie;
      p.predkosc = p.nastepnaPredkosc;
      ++p.numerKroku;
    }
  }

  std::vector<Vec> Positions() const {
    std::vector<Vec> r;
    r.reserve(points_.size());
    for (const Point& p : points_) r.push_back(p.polozenie);
    return r;
  }
  std::vector<Vec> Velocities() const {
    std::vector<Vec> v;
    v.reserve(points_.size());
    for (const Point& p : points_) v.push_back(p.predkosc);
    return v;
  }

 private:
  void Forces(const std::vector<Vec>& r, const std::vector<Vec>& v, std::vector<Vec>& f) const {
    for (std::size_t i = 0; i < points_.size(); ++i) f[i] = points_[i].masa * gravity_;
    for (const PlainSpring& s : springs_) {
      const Vec fs = PlainSpringForce(r[s.b] - r[s.a], v[s.b] - v[s.a], s);
      f[s.a] += fs;
      f[s.b] -= fs;
    }
  }

  std::vector<Point> points_;
  std::vector<PlainSpring> springs_;
  Vec gravity_;
  std::vector<Vec> force_, nextForce_, predicted_, scratch_;
  bool haveForce_ = false, verletHistory_ = false;
};

/// Boost.Odeint's symplectic_euler, the generic C++ choice, over std::vector<double>.
///
/// Odeint's symplectic Euler drifts first, q' = q + dt p, then kicks with the force at q',
/// p' = p + dt a(q'). Its momentum function sees only q; damping needs v, which it reads from the
/// state (still the old p when odeint calls it). Started from q = r0 - dt v0, that is exactly the
/// library's Euler-Cromer on a staggered grid: after k steps p = v_k and q + dt p = r_k.
class OdeintPeer {
 public:
  using State = std::vector<double>;

  explicit OdeintPeer(const Set& set)
      : springs_(PlainSprings(set)), gravity_(set.Grawitacja()), dt_(0) {
    const std::size_t n = set.LiczbaPunktow();
    q_.resize(3 * n);
    p_.resize(3 * n);
    inverseMass_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      for (int d = 0; d < 3; ++d) {
        q_[3 * i + d] = set.Polozenie(i)(d);
        p_[3 * i + d] = set.Predkosc(i)(d);
      }
      inverseMass_[i] = 1.0 / set.Masa(i);
    }
  }

  /// Shifts q half a grid back for a run with step dt (call once before stepping).
  void Start(double dt) {
    dt_ = dt;
    for (std::size_t j = 0; j < q_.size(); ++j) q_[j] -= dt * p_[j];
  }

  void Step() {
    auto coordinates = [](const State& p, State& dqdt) { dqdt = p; };
    auto momenta = [this](const State& q, State& dpdt) { Acceleration(q, p_, dpdt); };
    stepper_.do_step(std::make_pair(coordinates, momenta), q_, p_, 0.0, dt_);
  }

  /// The library's r_k and v_k.
  Vec Position(std::size_t i) const {
    return Vec(q_[3 * i], q_[3 * i + 1], q_[3 * i + 2]) + dt_ * Velocity(i);
  }
  Vec Velocity(std::size_t i) const { return Vec(p_[3 * i], p_[3 * i + 1], p_[3 * i + 2]); }

 private:
  void Acceleration(const State& q, const State& v, State& a) const {
    const std::size_t n = inverseMass_.size();
    for (std::size_t i = 0; i < n; ++i)
      for (int d = 0; d < 3; ++d) a[3 * i + d] = gravity_(d);  // m g / m
    for (const PlainSpring& s : springs_) {
      const Vec d(q[3 * s.b] - q[3 * s.a], q[3 * s.b + 1] - q[3 * s.a + 1],
                  q[3 * s.b + 2] - q[3 * s.a + 2]);
      const Vec dv(v[3 * s.b] - v[3 * s.a], v[3 * s.b + 1] - v[3 * s.a + 1],
                   v[3 * s.b + 2] - v[3 * s.a + 2]);
      const Vec f = PlainSpringForce(d, dv, s);
      for (int k = 0; k < 3; ++k) {
        a[3 * s.a + k] += f(k) * inverseMass_[s.a];
        a[3 * s.b + k] -= f(k) * inverseMass_[s.b];
      }
    }
  }

  std::vector<PlainSpring> springs_;
  Vec gravity_;
  double dt_;
  State q_, p_;
  std::vector<double> inverseMass_;
  boost::numeric::odeint::symplectic_euler<State> stepper_;
};

}  // namespace speed
