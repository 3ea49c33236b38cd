// Physics of the jelly_cube scenes, through the program's own Simulation: the cube comes to rest
// on the floor, never sinks through it, the grab pulls, free flight keeps momentum; the game
// scenes' bodies collide without passing through each other, and the crate tears the cloth.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <variant>
#include <vector>

#include "scene.hpp"

namespace jelly {
namespace {

using pointmass::Algorytm;

constexpr double kG = 9.81;

std::string Name(const testing::TestParamInfo<Algorytm>& info) {
  std::string name(pointmass::NazwaAlgorytmu(info.param));
  for (char& c : name) c = c == '-' ? '_' : c;
  return name;
}

class EveryAlgorithm : public testing::TestWithParam<Algorytm> {};

class StableAlgorithm : public testing::TestWithParam<Algorytm> {};

// The default script, run on until t = 10 s: the cube must lie still on a face. Bound: what
// resting contact leaves, each point bouncing off the floor by at most one step of gravity, so
// K < M (g dt)^2 / 2 (measured: ~0.4 of it; with undamped springs K stays ~1e-1 J). Explicit
// Euler is not held to it: on the floor it keeps jittering at ~2e-4 J (docs/jelly_cube.md).
TEST_P(StableAlgorithm, CubeComesToRestOnTheFloor) {
  Settings s = DefaultSettings(SceneKind::Cube);
  s.algorithm = GetParam();
  s.duration = 10;
  Simulation simulation(s);
  ASSERT_TRUE(simulation.AdvanceTo(s.duration));
  const Set& set = simulation.Points();
  const double gdt = kG * simulation.TimeStep();
  EXPECT_LT(set.EnergiaKinetyczna(), 0.5 * simulation.TotalMass() * gdt * gdt);
  // On a face: the centre of mass half an edge up (less the sag), the bottom layer on the floor.
  EXPECT_NEAR(set.SrodekMasy().y(), 0.5 * simulation.Size(), 0.03 * simulation.Size());
  EXPECT_LT(set.Polozenia().row(1).minCoeff(), 1e-9);
  EXPECT_LT(set.EnergiaPotencjalnaSprezyn(),
            0.01 * simulation.TotalMass() * kG * simulation.Size());
}

INSTANTIATE_TEST_SUITE_P(JellyCube, StableAlgorithm,
                         testing::Values(Algorytm::EulerCromer, Algorytm::Verlet,
                                         Algorytm::VelocityVerlet),
                         Name);

// Every step of every algorithm: no point below the floor by more than 1e-12 m (the library
// projects penetrating points onto the plane, exactly for a floor through the origin).
TEST_P(EveryAlgorithm, NoPointEverBelowTheFloor) {
  Settings s = DefaultSettings(SceneKind::Cube);
  s.algorithm = GetParam();
  s.duration = 4;  // the fall, the bounce, the drag and the drop after the release
  Simulation simulation(s);
  double lowest = 1;
  std::size_t contacts = 0;
  while (simulation.Points().Czas() < s.duration) {
    simulation.Step();
    lowest = std::min(lowest, simulation.Points().Polozenia().row(1).minCoeff());
    contacts += simulation.Points().LiczbaKontaktow();
  }
  EXPECT_GE(lowest, -1e-12);
  EXPECT_GT(contacts, 0u);  // it did reach the floor
}

INSTANTIATE_TEST_SUITE_P(JellyCube, EveryAlgorithm,
                         testing::ValuesIn(pointmass::WszystkieAlgorytmy), Name);

// The script's grab: during the drag the point follows its moving target, and while the target
// rests (after the drag) the distance falls to the static sag of the grab spring, at most the
// whole weight over its stiffness, M g / k.
TEST(JellyCube, GrabPullsThePointToItsTarget) {
  const Settings s = DefaultSettings(SceneKind::Cube);
  Simulation simulation(s);
  ASSERT_TRUE(simulation.ScriptedGrab().has_value());
  const Simulation::Grab grab = *simulation.ScriptedGrab();
  const double sag = simulation.TotalMass() * kG / grab.stiffness;
  auto distance = [&] {
    return (simulation.Points().Polozenie(grab.point) - *simulation.GrabTarget()).norm();
  };
  simulation.AdvanceTo(grab.grabAt + 0.01);
  ASSERT_EQ(simulation.GrabbedPoint(), grab.point);
  const Vec start = simulation.Points().Polozenie(grab.point);
  double farthest = 0;
  while (simulation.Points().Czas() < grab.dragUntil) {
    simulation.Step();
    farthest = std::max(farthest, distance());
  }
  EXPECT_LT(farthest, 2 * sag);  // it kept up with a target that moved 0.84 m
  EXPECT_GT((simulation.Points().Polozenie(grab.point) - start).norm(),
            grab.offset.norm() - 2 * sag);
  simulation.AdvanceTo(grab.releaseAt - 0.01);
  ASSERT_EQ(simulation.GrabbedPoint(), grab.point);
  EXPECT_LT(distance(), 1.2 * sag);
  simulation.AdvanceTo(grab.releaseAt + 0.01);
  EXPECT_FALSE(simulation.GrabbedPoint().has_value());
}

// A grab on a cube resting on the floor, target 0.3 m straight above its top corner: the
// distance shrinks from 0.3 m and ends within the static sag M g / k.
TEST(JellyCube, GrabLiftsTheCornerTowardsTheTarget) {
  Settings s = DefaultSettings(SceneKind::Cube);
  s.script = false;
  Simulation simulation(s);
  simulation.AdvanceTo(2.0);  // fallen and settled
  Set set = simulation.Points();
  const std::size_t corner = set.LiczbaPunktow() - 1;
  const Vec target = set.Polozenie(corner) + Vec(0, 0.3, 0);
  const double k = 120, c = 2 * std::sqrt(k * set.Masa(corner));
  set.ChwycPunkt(corner, target, k, c);
  double previous = (set.Polozenie(corner) - target).norm();
  EXPECT_NEAR(previous, 0.3, 0.01);
  int decreasing = 0, steps = 0;
  for (; set.Czas() < 4.0; ++steps) {
    set.Krok(simulation.TimeStep(), s.algorithm);
    const double d = (set.Polozenie(corner) - target).norm();
    decreasing += d < previous;
    previous = d;
  }
  EXPECT_LT(previous, simulation.TotalMass() * kG / k);
  EXPECT_GT(decreasing, steps / 2);  // mostly approaching, with a little overshoot allowed
}

// The undamped cube in free flight (no gravity, no floor), thrown spinning and deformed: the
// springs' forces cancel in pairs, so the momentum stays what it was to rounding.
TEST_P(EveryAlgorithm, UndampedCubeInFreeFlightKeepsItsMomentum) {
  Settings s = DefaultSettings(SceneKind::Cube);
  s.algorithm = GetParam();
  s.zeta = 0, s.gravity = false, s.floor = false, s.script = false;
  s.timeStep = 2e-4, s.duration = 1;
  if (GetParam() == Algorytm::Euler) s.duration = 0.2;  // before undamped Euler runs away
  if (GetParam() == Algorytm::NiejawnyEuler) s.timeStep = 1.0 / 60;  // its frame step
  Simulation simulation(s);
  Set set = simulation.Points();
  const Vec spin(0.3, 2.0, -1.0), drift(1.0, -0.5, 2.0);
  const Vec centre = set.SrodekMasy();
  for (std::size_t i = 0; i < set.LiczbaPunktow(); ++i) {
    const Vec r = set.Polozenie(i) - centre;
    set.UstawPredkosc(
        i, Vec(drift + spin.cross(r) + 0.3 * Vec(std::sin(7.0 * i), std::cos(3.0 * i), 0)));
  }
  const Vec p0 = set.Ped();
  double scale = 0;  // sum of |m v|: what rounding acts on
  for (std::size_t i = 0; i < set.LiczbaPunktow(); ++i)
    scale += set.Masa(i) * set.Predkosc(i).norm();
  double springs = 0;
  while (set.Czas() < s.duration) {
    set.Krok(s.timeStep, s.algorithm);
    springs = std::max(springs, set.EnergiaPotencjalnaSprezyn());
  }
  ASSERT_TRUE(set.Predkosci().allFinite());
  EXPECT_GT(springs, 1e-3);  // the springs did work
  const double steps = s.duration / s.timeStep;
  EXPECT_LT((set.Ped() - p0).norm(), 1e-15 * scale * steps) << "p0 = " << p0.transpose();
}

// The stability limit: explicit Euler with no damping has none; damping lowers the limit of the
// Verlet family; every reported limit is one the scene survives.
TEST(StepLimit, EulerNeedsDampingAndDampingLowersVerletsLimit) {
  Settings s = DefaultSettings(SceneKind::Cube);
  s.zeta = 0;
  s.timeStep = 1e-3;
  s.algorithm = Algorytm::Euler;
  EXPECT_EQ(Simulation(s).Limit().seconds, 0.0);
  s.algorithm = Algorytm::VelocityVerlet;
  const double undamped = Simulation(s).Limit().seconds;
  s.zeta = 0.3;
  const double damped = Simulation(s).Limit().seconds;
  EXPECT_GT(undamped, 0.0);
  EXPECT_LT(damped, 0.8 * undamped);
}

TEST_P(EveryAlgorithm, RunsAtItsReportedLimitAndBlowsUpAtThreeTimesIt) {
  Settings s = DefaultSettings(SceneKind::Cube);
  s.algorithm = GetParam();
  s.zeta = 0.05;
  s.duration =
      8;  // the whole script: weakly damped Verlet fails late (5.5 s at 70 % of the linear limit)
  const double limit = Simulation(s).Limit().seconds;
  if (GetParam() == Algorytm::NiejawnyEuler) {  // no limit: it runs the script at a frame step
    EXPECT_EQ(limit, std::numeric_limits<double>::infinity());
    s.timeStep = 1.0 / 60;
    EXPECT_TRUE(Simulation(s).AdvanceTo(s.duration));
    return;
  }
  ASSERT_GT(limit, 0.0);
  s.timeStep = limit;
  EXPECT_TRUE(Simulation(s).AdvanceTo(s.duration));
  s.timeStep = 3 * limit;
  Simulation unstable(s);
  EXPECT_FALSE(unstable.AdvanceTo(s.duration));
  EXPECT_TRUE(unstable.BlownUpAt().has_value());
}

TEST(Scenes, RopeAndClothSettleWithTheirPinsInPlace) {
  for (SceneKind scene : {SceneKind::Rope, SceneKind::Cloth}) {
    Settings s = DefaultSettings(scene);
    s.duration = 15;
    Simulation simulation(s);
    const Vec pinned = simulation.Points().Polozenie(simulation.PinnedPoints().back());
    ASSERT_TRUE(simulation.AdvanceTo(s.duration)) << SceneName(scene);
    const Set& set = simulation.Points();
    EXPECT_LT(set.EnergiaKinetyczna(), 0.5 * simulation.TotalMass() * 1e-2 * 1e-2)
        << SceneName(scene);
    EXPECT_LT((set.Polozenie(simulation.PinnedPoints().back()) - pinned).norm(), 1e-12);
    EXPECT_GE(set.Polozenia().row(1).minCoeff(), -1e-12);
  }
}

TEST(Settings, BadValuesAreRefusedWithTheirName) {
  Settings s = DefaultSettings(SceneKind::Cube);
  s.points = 1;
  try {
    Simulation simulation(s);
    FAIL() << "points = 1 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("points"), std::string::npos) << e.what();
  }
  s = DefaultSettings(SceneKind::Cube);
  s.stiffness = -1;
  EXPECT_THROW(Simulation{s}, std::invalid_argument);
  s = DefaultSettings(SceneKind::Cube);
  s.algorithm = Algorytm::Euler, s.zeta = 0;  // no automatic step exists
  EXPECT_THROW(Simulation{s}, std::invalid_argument);
}

// The two cubes meet in the air: their points' spheres never sink into the other cube's by more
// than a quarter of a radius (a step's travel at their speed is a fifth of one), each bounces
// back (its x velocity changes sign before they land), and in flight the pair keeps its momentum
// but for gravity's (M g t) to the collisions' rounding.
TEST(GameScenes, TwoCubesCollideInsteadOfPassingThroughEachOther) {
  Settings s = DefaultSettings(SceneKind::Cubes);
  s.points = 4;
  Simulation simulation(s);
  const Set& set = simulation.Points();
  const double r = simulation.PointRadius();
  const Vec momentum = set.Ped();
  const double mass = simulation.TotalMass();
  const Eigen::Index half = Eigen::Index(set.LiczbaPunktow() / 2);
  double closest = 1e9, leftSpeed = 0, rightSpeed = 0;
  bool touched = false;
  while (set.Czas() < 1.0) {
    ASSERT_TRUE(simulation.AdvanceTo(set.Czas() + kGameFrame));
    const auto& p = set.Polozenia();
    for (Eigen::Index i = 0; i < half; ++i)
      for (Eigen::Index j = half; j < p.cols(); ++j)
        closest = std::min(closest, (p.col(i) - p.col(j)).norm());
    touched = touched || set.LiczbaKontaktow() > 0;
    if (p.row(1).minCoeff() < r + 1e-9) break;  // on the floor: friction acts
    const Vec expected = momentum + mass * Vec(0, -kG * set.Czas(), 0);
    EXPECT_LT((set.Ped() - expected).norm(), 1e-9 * mass) << "t = " << set.Czas();
    leftSpeed = set.Predkosci().leftCols(half).row(0).mean();
    rightSpeed = set.Predkosci().rightCols(half).row(0).mean();
  }
  EXPECT_TRUE(touched);
  EXPECT_GT(closest, 1.5 * r);
  EXPECT_LT(leftSpeed, -0.1);  // thrown right at 2.6 m/s, the left cube now moves left
  EXPECT_GT(rightSpeed, 0.1);
}

// The cloth drapes over the ball without a point inside it (more than a fifth of a point's radius)
// or below the floor; nothing breaks until the crate falls; then the crate tears it.
TEST(GameScenes, TheFallingCrateTearsTheClothDrapedOverTheBall) {
  Settings s = DefaultSettings(SceneKind::Tear);
  s.points = 20;
  Simulation simulation(s);
  const Set& set = simulation.Points();
  const auto& ball = std::get<pointmass::TKula<double, 3>>(set.Zderzacze()[0].ksztalt);
  const double r = simulation.PointRadius();
  double intoBall = 0, intoFloor = 0;
  while (set.Czas() < s.duration) {
    ASSERT_TRUE(simulation.AdvanceTo(set.Czas() + kGameFrame));
    const auto& p = set.Polozenia();
    for (Eigen::Index i = 0; i < p.cols(); ++i) {
      intoBall = std::max(intoBall, ball.promien + r - (Vec(p.col(i)) - ball.srodek).norm());
      intoFloor = std::max(intoFloor, r - p(1, i));
    }
    if (set.Czas() < 1.6) {
      ASSERT_EQ(simulation.BrokenSprings(), 0u) << "t = " << set.Czas();
    }
  }
  EXPECT_LT(intoBall, 0.2 * r);
  EXPECT_LT(intoFloor, 0.2 * r);
  EXPECT_GT(simulation.BrokenSprings(), 10u);
}

// The skin of Look::Skin, checked against the divergence theorem: a closed surface whose
// triangles all turn counter-clockwise outwards encloses V = sum (a x b) . c / 6 > 0, and every
// edge is walked once each way.
double EnclosedVolume(const Set& set, const std::vector<std::uint32_t>& triangles) {
  double volume = 0;
  for (std::size_t t = 0; t + 2 < triangles.size(); t += 3)
    volume += set.Polozenie(triangles[t])
                  .cross(set.Polozenie(triangles[t + 1]))
                  .dot(set.Polozenie(triangles[t + 2])) /
              6;
  return volume;
}

bool EveryEdgeWalkedOnceEachWay(const std::vector<std::uint32_t>& triangles) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> walked;
  for (std::size_t t = 0; t + 2 < triangles.size(); t += 3)
    for (int e = 0; e < 3; ++e) ++walked[{triangles[t + e], triangles[t + (e + 1) % 3]}];
  for (const auto& [edge, times] : walked)
    if (times != 1 || walked.count({edge.second, edge.first}) == 0) return false;
  return true;
}

TEST(Skin, TheCubesSkinIsClosedFacesOutwardsAndEnclosesItsVolume) {
  for (std::size_t n : {2, 3, 5}) {
    Settings s = DefaultSettings(SceneKind::Cube);
    s.points = n;
    const Simulation simulation(s);
    const std::vector<std::uint32_t> skin = simulation.SkinTriangles();
    EXPECT_EQ(skin.size(), 3 * 12 * (n - 1) * (n - 1));
    EXPECT_TRUE(EveryEdgeWalkedOnceEachWay(skin));
    EXPECT_NEAR(EnclosedVolume(simulation.Points(), skin), 1.0, 1e-12);  // the 1 m cube
    EXPECT_TRUE(simulation.SkinIsClosed());
  }
  const Simulation cubes(DefaultSettings(SceneKind::Cubes));  // two cubes of 0.5 m
  EXPECT_TRUE(EveryEdgeWalkedOnceEachWay(cubes.SkinTriangles()));
  EXPECT_NEAR(EnclosedVolume(cubes.Points(), cubes.SkinTriangles()), 2 * 0.125, 1e-12);
}

TEST(Skin, TheClothIsASheetAndTheTornClothLosesTheCellsOfItsBrokenSprings) {
  const Simulation cloth(DefaultSettings(SceneKind::Cloth));
  const std::size_t n = cloth.Used().points;
  EXPECT_EQ(cloth.SkinTriangles().size(), 3 * 2 * (n - 1) * (n - 1));
  EXPECT_FALSE(cloth.SkinIsClosed());
  Simulation tear(DefaultSettings(SceneKind::Tear));
  const std::size_t whole = tear.SkinTriangles().size();
  tear.AdvanceTo(2.2);
  ASSERT_GT(tear.BrokenSprings(), 10u);
  const std::vector<std::uint32_t> torn = tear.SkinTriangles();
  EXPECT_LT(torn.size(), whole);
  // What is kept is not stretched past the tearing limit (1.12) along an edge of its cell.
  const double cell = 1.4 / double(tear.Used().points - 1);
  for (std::size_t t = 0; t + 2 < torn.size(); t += 3)
    for (int e = 0; e < 3; ++e) {
      const double d =
          (tear.Points().Polozenie(torn[t + e]) - tear.Points().Polozenie(torn[t + (e + 1) % 3]))
              .norm();
      EXPECT_LT(d, 1.12 * std::sqrt(2.0) * cell);
    }
}

// The viewer's hand: held by the scene's grab spring, the cube hangs from its corner and swings.
// Oracle, the momentum theorem: over a long hold the mean of the hand's force k (target - r)
// equals the weight M g, to within the change of momentum over the hold (the cube keeps
// swinging: the spring is damped for one point only). Released, the cube falls freely: its
// momentum gains M g t exactly (less the air drag).
TEST(Hand, HoldsTheCubesWeightAndLetsGo) {
  Settings s = DefaultSettings(SceneKind::Cube);
  Simulation simulation(s);
  const std::size_t corner = pointmass::sceny::NaroznikGornyKostki(s.points);
  EXPECT_THROW(simulation.GrabPoint(simulation.Points().LiczbaPunktow(), Vec::Zero()),
               std::invalid_argument);
  EXPECT_THROW(simulation.GrabPoint(corner, Vec::Constant(std::nan(""))), std::invalid_argument);
  simulation.AdvanceTo(1.0);  // the script would grab at 1.5 s: the hand comes first
  const Vec start = simulation.Points().Polozenie(corner), lift(0, 2.0, 0);
  simulation.GrabPoint(corner, start);
  for (int i = 1; i <= 100; ++i) {  // 2 m up in 2 s, clear of the floor
    simulation.MoveGrab(start + lift * (i / 100.0), lift / 2.0);
    simulation.AdvanceTo(1.0 + 0.02 * i);
  }
  simulation.MoveGrab(start + lift, Vec::Zero());
  const auto momentum = [&] {
    const Set& set = simulation.Points();
    return Vec(set.Predkosci() * set.Masy().matrix().transpose());
  };
  const double k = simulation.GrabStiffness(), dt = simulation.TimeStep();
  const Vec p0 = momentum();
  Vec impulse = Vec::Zero();
  const double hold = 10.0;
  while (simulation.Points().Czas() < 3.0 + hold - 0.5 * dt) {
    simulation.Step();
    impulse += k * (*simulation.GrabTarget() - simulation.Points().Polozenie(corner)) * dt;
  }
  ASSERT_EQ(simulation.GrabbedPoint(), corner);  // the script's grab never came
  const Vec weight(0, simulation.TotalMass() * kG, 0);
  const double slack = (momentum() - p0).norm() / hold + 0.02 * weight.norm();  // + drag, damping
  EXPECT_LT((impulse / hold - weight).norm(), slack);
  EXPECT_LT(slack, 0.1 * weight.norm());  // the bound says something
  simulation.ReleaseGrab();
  EXPECT_FALSE(simulation.GrabbedPoint().has_value());
  const Vec before = momentum();
  simulation.AdvanceTo(simulation.Points().Czas() + 0.1);
  EXPECT_NEAR((momentum() - before).y(), -weight.y() * 0.1, 0.03 * weight.y() * 0.1);
}

// Real time: frames of wall time become whole steps, at most kMaxFrame of them a frame, and the
// ledger and the script see every step: the very bits of the same steps taken one by one.
TEST(RealTime, FramesBecomeStepsCappedAndTheLedgerSeesEveryOne) {
  Simulation framed(DefaultSettings(SceneKind::Cube)), stepped(DefaultSettings(SceneKind::Cube));
  framed.KeepLedger(), stepped.KeepLedger();
  const double dt = framed.TimeStep();
  std::size_t steps = 0;
  for (int frame = 0; frame < 180; ++frame) steps += framed.AdvanceFrame(1.0 / 60);  // the grab too
  EXPECT_NEAR(double(steps) * dt, 3.0, dt);
  const std::size_t capped = framed.AdvanceFrame(1.0);  // a one-second hitch
  EXPECT_EQ(capped, std::size_t(std::floor(Simulation::kMaxFrame / dt)));
  EXPECT_NEAR(framed.DroppedTime(), 1.0 - double(capped) * dt, dt);
  steps += capped;
  EXPECT_EQ(framed.Points().NumerKroku(), steps);
  for (std::size_t k = 0; k < steps; ++k) stepped.Step();
  EXPECT_EQ(framed.Points().Polozenia(), stepped.Points().Polozenia());
  EXPECT_TRUE(framed.Ledger()->CzyCiagly());
  EXPECT_EQ(framed.Ledger()->Niedomkniecie(), stepped.Ledger()->Niedomkniecie());
}
}  // namespace
}  // namespace jelly
