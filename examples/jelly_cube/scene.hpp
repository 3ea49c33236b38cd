#pragma once
/// \file
/// The scenes of the jelly_cube program (the jelly cube, a rope, a cloth, and two game scenes:
/// two jelly cubes thrown at each other, a cloth torn by a falling crate) and their scripts: what
/// is grabbed or moved, when and where. Physics only; picture.hpp turns a scene into a frame.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <pointmass/pointmass.hpp>
#include <string>
#include <string_view>
#include <vector>

// The program's one configuration of the set, compiled once, in scene.cpp: the other TUs and the
// tests only call it (docs/compile_time.md).
POINTMASS_EXTERN(double, 3);

namespace jelly {

using Set = pointmass::TZbiorPunktowMaterialnych<double, 3>;
using Vec = pointmass::TWektor<double, 3>;

/// Cubes and Tear are the game scenes (docs/game_loop.md): colliders, collisions between points,
/// tearing, stepped by the fixed-step driver (pointmass::TStalyKrok) a 60 Hz frame at a time.
enum class SceneKind { Cube, Rope, Cloth, Cubes, Tear };

/// Whether a scene is a game scene (stepped a frame at a time by the frame loop).
bool IsGameScene(SceneKind scene);

/// "cube", "rope", "cloth", "cubes", "tear".
std::string_view SceneName(SceneKind scene);
/// Inverse of SceneName; nullopt for an unknown name.
std::optional<SceneKind> SceneFromName(std::string_view name);

/// What a user may choose, SI units. DefaultSettings gives each scene's values.
struct Settings {
  SceneKind scene = SceneKind::Cube;
  std::size_t points = 5;  ///< Cube(s): per edge; rope: along it; cloth, tear: per side.
  pointmass::Algorytm algorithm = pointmass::Algorytm::VelocityVerlet;
  double stiffness = 80;  ///< k of the structural springs [N/m]; bending springs scale with it.
  double zeta = 0.15;     ///< Fraction of critical damping of every spring.
  double duration = 7;    ///< Simulated time [s].
  double timeStep = 0;    ///< [s]; 0 picks AutomaticTimeStep(StableStepLimit).
  bool gravity = true;    ///< g = 9.81 m/s^2 down (-y).
  bool floor = true;      ///< The plane y = 0, with restitution and friction.
  bool script = true;     ///< Grab, drag and release (cube, cloth), move the head (rope).
};

/// The defaults of one scene: the settings behind the default picture.
Settings DefaultSettings(SceneKind scene);

/// Smallest and largest accepted Settings::points of a scene.
std::size_t MinPoints(SceneKind scene);
std::size_t MaxPoints(SceneKind scene);

/// The largest time step considered stable for an algorithm, and what sets it.
struct StepLimit {
  double seconds = 0;
  std::string reason;
};

/// Stability limit of `set` stepped with `algorithm`: the library's linear limit
/// (TZbiorPunktowMaterialnych::GranicaStabilnosci: the highest mode and its damping under the
/// algorithm's own step map), of which the program keeps 60 %: contact and large strains stiffen
/// the set (measured blow-ups came at 0.65-1.16 times the linear limit).
StepLimit StableStepLimit(const Set& set, pointmass::Algorytm algorithm);

/// The step used when the user gives none: 1 ms, or 1 ms / n for the smallest n that puts it
/// below 40 % of the limit (a margin for the grab and for contact). For a game scene, a whole
/// part of a 60 Hz frame: 1/240 s, or 1/(60 n) below 40 % of the limit.
double AutomaticTimeStep(double limitSeconds, bool gameScene = false);

/// A game scene's frame [s]: the frame loop takes the steps of one per Step().
constexpr double kGameFrame = 1.0 / 60;

/// Kinetic, potential (springs, gravity, grab) and total energy at one instant [J].
struct Energies {
  double kinetic = 0, springs = 0, gravity = 0, grab = 0, total = 0;
};
Energies EnergiesOf(const Set& set);

/// A scene being simulated: the set of points, its script, the chosen step.
class Simulation {
 public:
  /// Builds the scene at t = 0. Throws std::invalid_argument naming the bad setting; a
  /// timeStep above StableStepLimit is accepted here (the program decides whether to refuse it).
  explicit Simulation(const Settings& settings);

  /// One time step (a game scene: one 60 Hz frame through the frame loop): applies the script at
  /// the current time, then steps every point. Does nothing once the state has stopped being
  /// finite.
  void Step();
  /// Steps while the next step ends no later than t (within half a step). Returns false when the
  /// state stopped being finite (BlownUpAt() says when).
  bool AdvanceTo(double t);
  /// Real time (the viewer): adds `seconds` of wall time to a frame loop (pointmass::TStalyKrok)
  /// of the scene's fixed step, which takes the whole steps due, at most kMaxFrame's worth (a
  /// slower machine sees slow motion, not a spiral of death); the script and the ledger see
  /// every step. Returns the steps taken.
  std::size_t AdvanceFrame(double seconds);
  /// The most simulated time one AdvanceFrame takes [s].
  static constexpr double kMaxFrame = 0.1;
  /// The simulated time AdvanceFrame dropped so far, over kMaxFrame [s].
  double DroppedTime() const { return realTime_ ? realTime_->Porzucone() : 0.0; }

  /// The user's hand (the viewer): grabs `point` with the scene's grab spring (the article's
  /// strongly damped one: critically damped for the point alone), its target at `target` [m].
  /// Replaces a grab held, and ends the script's grab for good. Throws std::invalid_argument for
  /// a point out of range or a non-finite target.
  void GrabPoint(std::size_t point, const Vec& target);
  /// Moves the hand's target to `target`, moving at `velocity` [m, m/s].
  void MoveGrab(const Vec& target, const Vec& velocity);
  /// Lets go of the point the hand holds (nothing if it holds none).
  void ReleaseGrab();
  /// Stiffness of the grab spring [N/m].
  double GrabStiffness() const { return grabStiffness_; }

  /// Starts an energy ledger (pointmass::TBilansEnergii) at the current state, updated after
  /// every step from now on; Ledger() is null until then.
  void KeepLedger();
  const pointmass::TBilansEnergii<double, 3>* Ledger() const {
    return ledger_ ? &*ledger_ : nullptr;
  }

  const Set& Points() const { return set_; }
  const Settings& Used() const { return settings_; }  ///< With the time step filled in.
  double TimeStep() const { return settings_.timeStep; }
  const StepLimit& Limit() const { return limit_; }
  /// Time of the first step that left a non-finite state, if any [s].
  std::optional<double> BlownUpAt() const { return blownUpAt_; }

  /// The point held by the grab spring now, and the spring's target [m].
  std::optional<std::size_t> GrabbedPoint() const;
  std::optional<Vec> GrabTarget() const;
  const std::vector<std::size_t>& PinnedPoints() const { return pinned_; }
  /// The springs a picture shows by default: those lying in the cubes' faces (the inner ones
  /// would hide them), the structural springs of the rope and cloth (not the bending ones).
  /// Of the springs there are now (the tear scene's break).
  std::vector<std::size_t> MainSprings() const;
  /// The skin (picture.hpp's Look::Skin): three point indices a triangle, counter-clockwise seen
  /// from outside. The cubes' outer faces, the cloths' cells (those of the tear scene whose
  /// springs all still hold); empty for the rope, which is drawn as a tube along its points.
  std::vector<std::uint32_t> SkinTriangles() const;
  /// Whether the skin closes a body (a cube: translucent jelly) or is a sheet (a cloth).
  bool SkinIsClosed() const {
    return settings_.scene == SceneKind::Cube || settings_.scene == SceneKind::Cubes;
  }
  /// The springs broken so far (the tear scene).
  std::size_t BrokenSprings() const { return springsAtStart_ - set_.LiczbaSprezyn(); }
  /// Radius a point is drawn with [m]: about a quarter of the lattice spacing.
  double PointRadius() const { return pointRadius_; }
  /// A box the scene keeps to over its script [m], for a camera that does not move.
  void StageBox(Vec& lo, Vec& hi) const { lo = stageLo_, hi = stageHi_; }
  /// Total mass of the points [kg] and the length scale of the scene (cube edge, rope length) [m].
  double TotalMass() const { return set_.Masy().sum(); }
  double Size() const { return size_; }
  /// One line on the scene and one on the script, for the program's report.
  std::string Describe() const;
  std::string DescribeScript() const;

  /// The grab of the script (cube and cloth): when, which point, how far it is dragged.
  struct Grab {
    std::size_t point = 0;
    double grabAt = 0, dragUntil = 0, releaseAt = 0;  ///< [s]
    Vec offset = Vec::Zero();           ///< Target moves from the point's position by this [m].
    double stiffness = 0, damping = 0;  ///< The article's strongly damped grab spring [N/m, N s/m].
  };
  const std::optional<Grab>& ScriptedGrab() const { return grab_; }

 private:
  void Build();
  void BuildCubes();
  void BuildTear();
  void ApplyScript(double t);
  void AfterStep();  // the ledger, then the script for the next step

  Settings settings_;
  Set set_;
  StepLimit limit_;
  std::optional<Grab> grab_;
  Vec grabStart_ = Vec::Zero();
  bool grabbed_ = false, released_ = false, dragDone_ = false;
  std::vector<std::size_t> pinned_;
  std::optional<pointmass::TStalyKrok<double, 3>> frameLoop_;  ///< Of a game scene.
  std::optional<pointmass::TStalyKrok<double, 3>> realTime_;   ///< Of AdvanceFrame.
  std::optional<pointmass::TBilansEnergii<double, 3>> ledger_;
  double grabStiffness_ = 0;
  std::optional<std::size_t> handPoint_;  ///< Held by the user's hand, not the script.
  Vec handTarget_ = Vec::Zero();
  std::size_t springsAtStart_ = 0;
  std::vector<std::uint32_t> skin_;  ///< SkinTriangles() of the scene as built
  double pointRadius_ = 0.05, size_ = 1;
  Vec stageLo_ = Vec::Zero(), stageHi_ = Vec::Ones();
  std::optional<double> blownUpAt_;
};

}  // namespace jelly
