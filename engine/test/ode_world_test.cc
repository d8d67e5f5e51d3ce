// The ODE wrapper: free rigid-body invariants, heightfield orientation,
// building meshes, DEM files.
#include "ode_world.h"

#include <gtest/gtest.h>
#include <ode/ode.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "terrain.h"
#include "test_util.h"

namespace swarmsim::engine {
namespace {
using testing::SampledDem;

constexpr double kDt = 0.004;
const Vec3 kInertia(0.029, 0.029, 0.055);

Vec3 AngularMomentumWorld(const BodyState& s) {
  const Vec3 wb = s.attitude.conjugate() * s.angular_rate_rad_s;
  return s.attitude * kInertia.cwiseProduct(wb);
}

double RotationalEnergy(const BodyState& s) {
  const Vec3 wb = s.attitude.conjugate() * s.angular_rate_rad_s;
  return 0.5 * wb.dot(kInertia.cwiseProduct(wb));
}

TEST(OdeWorld, FreeBodyConservesMomentumAndEnergyWithoutGravity) {
  OdeWorld w(0.0, 10, {}, 1);
  w.AddBody(1.5, kInertia, 0.25, {0, 0, 100}, Quat::Identity());
  BodyState s = w.State(0);
  s.velocity_m_s = Vec3(1.0, -2.0, 0.5);
  s.angular_rate_rad_s = Vec3(0.3, 2.0, 0.7);  // spin mostly about an unstable axis: tumbles
  w.SetState(0, s);
  const Vec3 l0 = AngularMomentumWorld(w.State(0));
  const double e0 = RotationalEnergy(w.State(0));
  double worst_l = 0, worst_e = 0;
  for (int k = 0; k < 2500; ++k) {  // 10 s
    w.Step(kDt);
    const BodyState b = w.State(0);
    ASSERT_EQ(b.velocity_m_s.x(), 1.0);  // no force: linear momentum exactly constant
    ASSERT_EQ(b.velocity_m_s.y(), -2.0);
    worst_l = std::max(worst_l, (AngularMomentumWorld(b) - l0).norm() / (l0).norm());
    worst_e = std::max(worst_e, std::fabs(RotationalEnergy(b) - e0) / e0);
  }
  std::printf("free tumbling body 10 s: max |dL|/|L| %.4g, max |dE|/E %.4g\n", worst_l, worst_e);
  EXPECT_NEAR(w.State(0).position_m.x(), 10.0, 1e-9);
  EXPECT_LT(worst_l, 0.01);
  EXPECT_LT(worst_e, 0.02);
}

// Angular-velocity difference after 1 s between OdeWorld's own free-flight
// integrator and ODE's dWorldQuickStep, same force, torque and initial spin.
double OwnVersusOde(double dt, double* dp) {
  OdeWorld ours(9.80665, 10, {}, 1);
  ours.AddBody(1.5, kInertia, 0.25, {0, 0, 100}, Quat::Identity());
  BodyState s0 = ours.State(0);
  s0.velocity_m_s = Vec3(3, 1, -2);
  s0.angular_rate_rad_s = Vec3(0.5, 1.5, -0.8);
  ours.SetState(0, s0);
  dWorldID w = dWorldCreate();
  dWorldSetGravity(w, 0, 0, -9.80665);
  dBodyID b = dBodyCreate(w);
  dMass m;
  dMassSetZero(&m);
  dMassSetParameters(&m, 1.5, 0, 0, 0, kInertia.x(), kInertia.y(), kInertia.z(), 0, 0, 0);
  dBodySetMass(b, &m);
  dBodySetPosition(b, 0, 0, 100);
  dBodySetLinearVel(b, 3, 1, -2);
  dBodySetAngularVel(b, 0.5, 1.5, -0.8);
  const int steps = static_cast<int>(std::lround(1.0 / dt));
  for (int k = 0; k < steps; ++k) {
    ours.AddForces(0, {0, 0, 10}, {0.01, -0.02, 0.005}, {0.5, 0, 0});
    dBodyAddRelForce(b, 0, 0, 10);
    dBodyAddRelTorque(b, 0.01, -0.02, 0.005);
    dBodyAddForce(b, 0.5, 0, 0);
    ours.Step(dt);
    dWorldQuickStep(w, dt);
  }
  const BodyState s = ours.State(0);
  const dReal* p = dBodyGetPosition(b);
  const dReal* av = dBodyGetAngularVel(b);
  *dp = (s.position_m - Vec3(p[0], p[1], p[2])).norm();
  const double dw = (s.angular_rate_rad_s - Vec3(av[0], av[1], av[2])).norm();
  dWorldDestroy(w);
  return dw;
}

TEST(OdeWorld, OwnFreeFlightIntegratorConvergesToOdeQuickStep) {
  // Bodies without contacts are integrated by OdeWorld itself (cheaper than
  // ODE's per-island step); both are first-order semi-implicit schemes, so they
  // differ by O(dt) and the difference halves with the step.
  double dp1, dp2;
  const double dw1 = OwnVersusOde(kDt, &dp1);
  const double dw2 = OwnVersusOde(kDt / 2, &dp2);
  std::printf(
      "own integrator vs ODE after 1 s: dt 4 ms: dp %.3g m dw %.3g rad/s; dt 2 ms: dp %.3g m dw "
      "%.3g rad/s\n",
      dp1, dw1, dp2, dw2);
  EXPECT_LT(dp1, 5e-3);
  EXPECT_LT(dw1, 1e-2);
  EXPECT_LT(dw2, 0.6 * dw1);
  EXPECT_LT(dp2, 0.6 * dp1);
}

TEST(OdeWorld, FreeFallConservesEnergy) {
  const double g = 9.80665;
  OdeWorld w(g, 10, {}, 1);
  w.AddBody(1.5, kInertia, 0.25, {0, 0, 1000}, Quat::Identity());
  double e = 0, ke = 0;
  for (int k = 1; k <= 750; ++k) {  // 3 s
    w.Step(kDt);
    const BodyState b = w.State(0);
    ke = 0.5 * b.velocity_m_s.z() * b.velocity_m_s.z();
    e = ke + g * (b.position_m.z() - 1000.0);
    ASSERT_NEAR(b.velocity_m_s.z(), -g * k * kDt, 1e-9);
  }
  std::printf("free fall 3 s: energy error / KE %.4g (semi-implicit Euler theory dt/t = %.4g)\n",
              std::fabs(e) / ke, kDt / 3.0);
  EXPECT_LT(std::fabs(e) / ke, 0.005);
  EXPECT_NEAR(std::fabs(e) / ke, kDt / 3.0, 1e-4);  // the integrator is the one we think it is
}

TEST(OdeWorld, BodyRestsOnASlopedHeightfieldWhereTheTerrainSaysItIs) {
  // Rises to the east and to the north.
  const DemGrid dem = SampledDem(21, 11, -50, 100, 10,
                                 [](double x, double y) { return 0.05 * x + 0.1 * (y - 100); });
  WorldParams wp;
  wp.dem = dem;
  Terrain terrain(wp);
  EXPECT_NEAR(terrain.HeightM(30, 150), 1.5 + 5.0, 1e-9);
  OdeWorld w(9.80665, 20, {1.0, 0.0}, 1);
  w.AddHeightfield(dem);
  w.AddBody(1.5, kInertia, 0.25, {30, 150, 20}, Quat::Identity());
  for (int k = 0; k < 1500; ++k) {
    w.Collide();
    w.Step(kDt);
  }
  const BodyState b = w.State(0);
  const double slope_norm_z = 1.0 / std::sqrt(1 + 0.05 * 0.05 + 0.1 * 0.1);
  std::printf("sphere on DEM at (%.2f, %.2f, %.3f), terrain %.3f\n", b.position_m.x(),
              b.position_m.y(), b.position_m.z(),
              terrain.HeightM(b.position_m.x(), b.position_m.y()));
  EXPECT_NEAR(b.position_m.z() - terrain.HeightM(b.position_m.x(), b.position_m.y()),
              0.25 / slope_norm_z, 0.05);
}

TEST(OdeWorld, BuildingMeshStopsABody) {
  OdeWorld w(9.80665, 20, {1.0, 0.0}, 1);
  w.AddGroundPlane(0.0);
  Building b;
  b.footprint_m = {{0, 0}, {10, 0}, {10, 10}, {5, 10}, {5, 5}, {0, 5}};  // L shape, CCW
  b.height_m = 12;
  w.AddBuilding(b, 3);
  w.AddBody(1.5, kInertia, 0.25, {2.5, 2.5, 20}, Quat::Identity());  // above the L's lower arm
  bool hit = false;
  for (int k = 0; k < 1000; ++k) {
    for (const Contact& c : w.Collide())
      if (c.kind == ObstacleKind::kBuilding && c.other == 3) hit = true;
    w.Step(kDt);
  }
  EXPECT_TRUE(hit);
  EXPECT_NEAR(w.State(0).position_m.z(), 12.25, 0.05);  // resting on the roof
}

TEST(OdeWorld, TriangulatesNonConvexFootprints) {
  const std::vector<Vec2> l = {{0, 0}, {10, 0}, {10, 10}, {5, 10}, {5, 5}, {0, 5}};
  const std::vector<int> t = TriangulatePolygon(l);
  ASSERT_EQ(t.size(), 3u * 4u);
  double area = 0;
  for (std::size_t k = 0; k < t.size(); k += 3) {
    const auto &a = l[t[k]], &b = l[t[k + 1]], &c = l[t[k + 2]];
    const double cr = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    EXPECT_GT(cr, 0.0);  // counter-clockwise
    area += 0.5 * cr;
  }
  EXPECT_NEAR(area, 75.0, 1e-9);
}

// The reader itself is tested in dem/test; here: the engine samples what it read.
TEST(Dem, TerrainSamplesTheLoadedGrid) {
  const std::string path = ::testing::TempDir() + "/dem_test.asc";
  {
    std::ofstream f(path);
    f << "ncols 3\nnrows 2\nxllcenter 10\nyllcenter 20\ncellsize 5\nNODATA_value -9999\n1 2 3\n4 "
         "-9999 6\n";
  }
  const DemGrid g = world::LoadEsriAsciiGrid(path);
  EXPECT_EQ(g.ncols, 3);
  EXPECT_EQ(g.nrows, 2);
  EXPECT_DOUBLE_EQ(g.heights_m[4], 1.0);  // NODATA -> minimum
  WorldParams wp;
  wp.dem = g;
  EXPECT_DOUBLE_EQ(Terrain(wp).HeightM(10, 20), 4.0);  // south-west sample is row 1
  EXPECT_DOUBLE_EQ(Terrain(wp).HeightM(20, 25), 3.0);  // north-east
  EXPECT_DOUBLE_EQ(Terrain(wp).HeightM(100, 100),
                   1.0);  // outside: the minimum, as the ground plane
}

}  // namespace
}  // namespace swarmsim::engine
