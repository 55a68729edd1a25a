#pragma once
/// @file
/// Position analysis of a suspension linkage (book Sect. 3.6): the closure equations of linkage_model.hpp
/// solved by Newton's method with their analytic Jacobian, warm-started from a nearby solution, and the
/// velocity analysis that follows from the same Jacobian (J qdot = -dPhi/du for an input u), which gives
/// every rate (camber gain, bump steer, motion ratios, instant centres) without numerical differencing.
///
/// Coordinates: the body pose is the position p of its reference point and its rotation R, so that a point at
/// design X0 is now x = p + R (X0 - o). Newton corrects p by dp and R by a small rotation dw (R <- exp([dw])
/// R); the Jacobian is taken in those increments (columns dp_x, dp_y, dp_z, dw_x, dw_y, dw_z, then dtheta of
/// a crank).

#include <array>
#include <vector>

#include "chassis/suspension/linkage_model.hpp"
#include "chassis/suspension/vec3.hpp"

namespace chassis::suspension {

/// Pose of the linkage's body and the extra coordinate of a Watt's crank.
struct Pose {
  Vec3 position;                                              ///< p: where the reference point o is now, m
  std::array<double, 9> rotation{1, 0, 0, 0, 1, 0, 0, 0, 1};  ///< R, row-major, proper orthogonal
  double crank_angle = 0.0;                                   ///< theta of a Watt's crank from design, rad
};

/// The motion inputs: wheel travel (wheel-centre height change, up positive) and rack travel (+y).
struct KinematicInputs {
  double travel = 0.0;        ///< m: the left wheel; a solid axle's left wheel
  double travel_right = 0.0;  ///< m: a solid axle's right wheel (ignored for an independent corner)
  double rack = 0.0;          ///< m of rack travel to the left (+y) of the steered links' inner joints
};

/// Velocity of the body per unit rate of one input: the reference point's velocity and the angular velocity.
struct Twist {
  Vec3 velocity;          ///< dp/du (m/m or m/m of rack)
  Vec3 angular_velocity;  ///< omega per unit input, rad/m
  double crank_rate = 0.0;
  /// Velocity of a body point now at `point` (m): v + omega x (point - p).
  Vec3 At(Vec3 point, Vec3 position) const { return velocity + Cross(angular_velocity, point - position); }
};

/// Which input a Twist is taken for.
enum class RateInput {
  kTravel,       ///< the left wheel's travel (independent corner: the only one)
  kTravelRight,  ///< a solid axle's right wheel
  kHeave,        ///< a solid axle: both wheels up together (independent: as kTravel)
  kRoll,         ///< a solid axle: left up, right down, each per unit (independent: as kTravel)
  kRack,         ///< rack travel
};

struct SolveStats {
  int iterations = 0;
  double residual = 0.0;  ///< largest |equation| at the end, m
};

class KinematicSolver {
 public:
  /// Checks that the linkage has one degree of freedom per travel input at design (the Jacobian is regular).
  /// @throws chassis::SolverError naming the members when the design position is locked or free to move
  explicit KinematicSolver(LinkageModel model);

  const LinkageModel& model() const { return model_; }
  /// Number of coordinates: 6, or 7 with a Watt's crank. The equations are as many.
  int size() const { return size_; }
  Pose DesignPose() const;

  /// Newton's method from `pose` (a nearby solution), overwriting it with the solution for `in`. No
  /// allocation.
  /// @return false when it does not converge in 25 iterations or meets a singular Jacobian; `pose` is then
  /// unusable
  bool Solve(const KinematicInputs& in, Pose& pose, SolveStats* stats = nullptr) const;

  /// Solves for `in` by continuation from `start` (solved for `from`) in steps of at most 5 mm of travel and
  /// 2 mm of rack, halving a step that fails, so that the solution stays on the assembly branch of the
  /// design.
  /// @throws chassis::SolverError naming the travel reached, the travel asked for and the members that lock
  Pose SolveFrom(const KinematicInputs& from, const Pose& start, const KinematicInputs& in) const;
  /// SolveFrom the design position.
  Pose SolveFromDesign(const KinematicInputs& in) const { return SolveFrom({}, DesignPose(), in); }

  /// The closure equations Phi(q, u) at a pose: size() values in m.
  void Residual(const Pose& pose, const KinematicInputs& in, double* residual) const;
  /// dPhi/dq in the increments of the file comment: size() x size() values, row-major.
  void Jacobian(const Pose& pose, const KinematicInputs& in, double* jacobian) const;
  /// The pose after the increment `delta` (size() values: dp, dw, dtheta).
  Pose Perturb(const Pose& pose, const double* delta) const;

  /// Velocity analysis at a solved pose: J qdot = -dPhi/du.
  /// @throws chassis::SolverError when the Jacobian is singular there
  Twist Rate(const Pose& pose, const KinematicInputs& in, RateInput which) const;

  /// Where a body point (design position, m) is at a pose.
  Vec3 Point(const Pose& pose, Vec3 design_point) const;
  /// A body-fixed direction (design) at a pose.
  Vec3 Direction(const Pose& pose, Vec3 design_direction) const;
  /// The chassis point of a constraint at a rack travel.
  Vec3 ChassisPoint(const Constraint& c, double rack) const;

  /// The members whose equations are most involved in the (near) singularity of the Jacobian at a pose, from
  /// its smallest singular vector, e.g. "upper wishbone, front leg and track rod".
  std::string LockingMembers(const Pose& pose, const KinematicInputs& in) const;

 private:
  LinkageModel model_;
  int size_ = 6;
};

}  // namespace chassis::suspension
