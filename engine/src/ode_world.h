// RAII wrapper of the one ODE world, its collision spaces, bodies and static
// geometry. The only place (with ode_world.cc) that sees <ode/ode.h>.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "swarmsim/core/vec.h"
#include "swarmsim/engine/event.h"
#include "swarmsim/engine/world_params.h"

namespace swarmsim::engine {

// Position, velocity and rates of one body, as ODE holds them.
struct BodyState {
  Vec3 position_m = Vec3::Zero();          // ENU, m
  Vec3 velocity_m_s = Vec3::Zero();        // ENU, m/s
  Quat attitude = Quat::Identity();        // body -> world
  Vec3 angular_rate_rad_s = Vec3::Zero();  // world frame, rad/s
};

// One UAV contact found by the collision pass (UAV always the first party).
struct Contact {
  int uav = 0;                                 // UAV index
  ObstacleKind kind = ObstacleKind::kTerrain;  // partner kind
  int other = -1;                              // partner UAV or building index, -1 for terrain
  Vec3 normal = Vec3::Zero();                  // unit normal, direction that separates the UAV
  Vec3 position_m = Vec3::Zero();              // contact point
};

// Contact surface parameters.
struct ContactParams {
  double friction = 1.0;   // Coulomb mu
  double bounce = 0.1;     // restitution
  double rolling_m = 0.1;  // rolling and spinning friction (ODE rho, rhoN), m: the landing gear's
                           // footprint that keeps a landed sphere body from rolling in the wind
};

class OdeWorld {
 public:
  OdeWorld(double gravity_m_s2, int iterations, ContactParams contact, int expected_bodies);
  ~OdeWorld();
  OdeWorld(const OdeWorld&) = delete;
  OdeWorld& operator=(const OdeWorld&) = delete;

  // Adds a rigid body with a collision sphere; returns its index (0, 1, ...).
  int AddBody(double mass_kg, const Vec3& inertia_kg_m2, double radius_m, const Vec3& position_m,
              const Quat& attitude);
  // Static geometry.
  void AddGroundPlane(double height_m);
  void AddHeightfield(const DemGrid& dem);
  void AddBuilding(const Building& building, int index);

  BodyState State(int body) const;
  void SetState(int body, const BodyState& state);
  // Accumulates force/torque in the body frame and force in the world frame for the next step.
  void AddForces(int body, const Vec3& force_body_n, const Vec3& torque_body_nm,
                 const Vec3& force_world_n);
  void SetEnabled(int body, bool enabled);
  bool Enabled(int body) const;

  // Runs collision detection, creates contact joints for the next Step (in a
  // stable order) and returns the contacts sorted by (uav, kind, other).
  const std::vector<Contact>& Collide();
  // One dWorldQuickStep of dt_s, then clears the contact joints.
  void Step(double dt_s);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Triangulates a simple polygon (ear clipping); returns index triples into
// `polygon`, counter-clockwise. Exposed for tests.
std::vector<int> TriangulatePolygon(const std::vector<Vec2>& polygon);

}  // namespace swarmsim::engine
