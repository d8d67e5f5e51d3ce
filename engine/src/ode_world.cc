// ODE world, spaces, bodies, heightfield and building trimeshes.
#include "ode_world.h"

#include <ode/ode.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <deque>
#include <mutex>
#include <stdexcept>

namespace swarmsim::engine {
namespace {

constexpr int kMaxContactsPerPair = 4;

// The ODE boundary: ODE holds vectors as dReal[3] and quaternions as (w, x, y, z).
Vec3 FromOde(const dReal* v) { return Vec3(v[0], v[1], v[2]); }
Quat QuatFromOde(const dReal* q) { return Quat(q[0], q[1], q[2], q[3]); }
void SetOdePose(dBodyID b, const Vec3& p, const Quat& q) {
  dBodySetPosition(b, p.x(), p.y(), p.z());
  const dQuaternion dq = {q.w(), q.x(), q.y(), q.z()};
  dBodySetQuaternion(b, dq);
}

// ODE's global initialisation, done once per process.
void InitOdeOnce() {
  static std::once_flag flag;
  std::call_once(flag, [] {
    dInitODE2(0);
    dAllocateODEDataForThread(dAllocateMaskAll);
  });
}

// What a geom is, stored as its user data.
struct GeomTag {
  ObstacleKind kind;  // kUav, kTerrain or kBuilding
  int index;          // UAV/building index, -1 for terrain
};

// Static mesh storage that must outlive its geom.
struct Mesh {
  std::vector<double> vertices;
  std::vector<dTriIndex> indices;
  dTriMeshDataID data = nullptr;
};

// Our mirror of one body. Bodies without contacts are integrated here (ODE's
// per-island QuickStep overhead is ~0.24 us per body per step, more than a
// third of the per-UAV budget); bodies with contacts are handed to ODE.
struct BodyData {
  Vec3 p = Vec3::Zero(), v = Vec3::Zero();  // world position, velocity
  Quat q = Quat::Identity();                // attitude
  Vec3 w = Vec3::Zero();                    // world angular velocity
  Vec3 force_world = Vec3::Zero();          // accumulated for the next step (gravity excluded)
  Vec3 torque_body = Vec3::Zero();          // accumulated for the next step
  double mass = 1.0;
  Vec3 inertia = Vec3::Ones();  // principal, body axes
  bool resting = false;         // disabled: not moved by anyone
  bool contact = false;         // has contact joints this step: ODE integrates it
};

// Semi-implicit Euler of a free rigid body, as ODE's stepper: velocities
// first (gyroscopic term implicit, one Newton step in body axes as ODE's
// dBodySetGyroscopicMode), then position and quaternion (dq = w q dt / 2).
void IntegrateFree(BodyData& b, double g, double h) {
  b.v += h * ((1.0 / b.mass) * b.force_world - g * Vec3::UnitZ());
  Vec3 wb = b.q.conjugate() * b.w;
  const Vec3& in = b.inertia;
  const Vec3 l = in.cwiseProduct(wb);
  // J = I + h (skew(wb) I - skew(L)); solve J d = -h (wb x L).
  Mat3 j;
  j << in.x(), h * (-wb.z() * in.y() + l.z()), h * (wb.y() * in.z() - l.y()),  //
      h * (wb.z() * in.x() - l.z()), in.y(), h * (-wb.x() * in.z() + l.x()),   //
      h * (-wb.y() * in.x() + l.y()), h * (wb.x() * in.y() - l.x()), in.z();
  wb += j.inverse() * (-h * wb.cross(l));
  wb += h * b.torque_body.cwiseQuotient(in);
  b.w = b.q * wb;
  b.p += h * b.v;
  const Quat dq = Quat(0.0, b.w.x(), b.w.y(), b.w.z()) * b.q;
  b.q.coeffs() += 0.5 * h * dq.coeffs();
  b.q.normalize();
}

// Twice the signed area of a polygon: > 0 when its vertices run counter-clockwise.
double TwiceSignedArea(const std::vector<Vec2>& polygon) {
  double area2 = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const auto& p = polygon[i];
    const auto& q = polygon[(i + 1) % polygon.size()];
    area2 += p[0] * q[1] - q[0] * p[1];
  }
  return area2;
}

struct RawContact {
  int uav, kind, other;
  int seq;
  dBodyID b1, b2;
  dContactGeom geom;
};

}  // namespace

struct OdeWorld::Impl {
  dWorldID world = nullptr;
  dSpaceID uav_space = nullptr;
  dSpaceID static_space = nullptr;
  dJointGroupID contacts = nullptr;
  ContactParams contact_params;
  std::vector<dBodyID> bodies;
  std::vector<dGeomID> geoms;
  std::vector<BodyData> data;
  double gravity = 9.80665;
  std::deque<GeomTag> tags;
  std::deque<Mesh> meshes;
  std::vector<dHeightfieldDataID> heightfields;
  std::vector<RawContact> raw;
  std::vector<Contact> sorted;
  int seq = 0;
  unsigned long ode_rand_seed =
      0;  // this world's state of ODE's global dRand (QuickStep reorders constraints with it)

  ~Impl() {
    if (contacts) dJointGroupDestroy(contacts);
    if (uav_space) dSpaceDestroy(uav_space);  // destroys its geoms
    if (static_space) dSpaceDestroy(static_space);
    for (auto& m : meshes) dGeomTriMeshDataDestroy(m.data);
    for (auto h : heightfields) dGeomHeightfieldDataDestroy(h);
    if (world) dWorldDestroy(world);
  }

  const GeomTag* Tag(dGeomID g) const { return static_cast<const GeomTag*>(dGeomGetData(g)); }

  void Pair(dGeomID g1, dGeomID g2) {
    const GeomTag* t1 = Tag(g1);
    const GeomTag* t2 = Tag(g2);
    if (t1->kind != ObstacleKind::kUav) {
      std::swap(g1, g2);
      std::swap(t1, t2);
    }
    if (t1->kind != ObstacleKind::kUav) return;  // static-static
    dBodyID b1 = dGeomGetBody(g1);
    dBodyID b2 = (t2->kind == ObstacleKind::kUav) ? dGeomGetBody(g2) : nullptr;
    const bool e1 = !data[t1->index].resting;
    const bool e2 = t2->kind == ObstacleKind::kUav && !data[t2->index].resting;
    if (!e1 && !e2) return;  // nothing moves
    if (t2->kind == ObstacleKind::kUav && t2->index < t1->index) {
      std::swap(g1, g2);
      std::swap(t1, t2);
      std::swap(b1, b2);
    }
    dContactGeom cg[kMaxContactsPerPair];
    const int n = dCollide(g1, g2, kMaxContactsPerPair, cg, sizeof(dContactGeom));
    if (n > 0) {
      // Both parties are integrated by ODE this step; a resting partner wakes up.
      data[t1->index].contact = true;
      data[t1->index].resting = false;
      if (t2->kind == ObstacleKind::kUav) {
        data[t2->index].contact = true;
        data[t2->index].resting = false;
      }
    }
    for (int k = 0; k < n; ++k) {
      // dCollide(g1, g2): moving g1 (the UAV) along the normal separates the pair.
      raw.push_back({t1->index, static_cast<int>(t2->kind), t2->index, seq++, b1, b2, cg[k]});
    }
  }

  static void Callback(void* data, dGeomID o1, dGeomID o2) {
    auto* self = static_cast<Impl*>(data);
    if (dGeomIsSpace(o1) || dGeomIsSpace(o2)) {
      dSpaceCollide2(o1, o2, data, &Callback);
      return;
    }
    self->Pair(o1, o2);
  }
};

OdeWorld::OdeWorld(double gravity_m_s2, int iterations, ContactParams contact, int expected_bodies)
    : impl_(std::make_unique<Impl>()) {
  InitOdeOnce();
  impl_->world = dWorldCreate();
  impl_->gravity = gravity_m_s2;
  dWorldSetGravity(impl_->world, 0, 0, -gravity_m_s2);
  dWorldSetQuickStepNumIterations(impl_->world, iterations);
  dWorldSetERP(impl_->world, 0.2);
  dWorldSetCFM(impl_->world, 1e-5);
  dWorldSetContactSurfaceLayer(impl_->world, 0.001);
  dWorldSetAutoDisableFlag(impl_->world, 0);
  impl_->uav_space = dSweepAndPruneSpaceCreate(nullptr, dSAP_AXES_XYZ);
  dSpaceSetCleanup(impl_->uav_space, 1);
  impl_->static_space = dSimpleSpaceCreate(nullptr);
  dSpaceSetCleanup(impl_->static_space, 1);
  impl_->contacts = dJointGroupCreate(0);
  impl_->contact_params = contact;
  impl_->bodies.reserve(static_cast<std::size_t>(expected_bodies));
  impl_->geoms.reserve(static_cast<std::size_t>(expected_bodies));
}

OdeWorld::~OdeWorld() = default;

int OdeWorld::AddBody(double mass_kg, const Vec3& inertia, double radius_m, const Vec3& p,
                      const Quat& q) {
  const int index = static_cast<int>(impl_->bodies.size());
  dBodyID b = dBodyCreate(impl_->world);
  dMass m;
  dMassSetZero(&m);
  dMassSetParameters(&m, mass_kg, 0, 0, 0, inertia.x(), inertia.y(), inertia.z(), 0, 0, 0);
  dBodySetMass(b, &m);
  SetOdePose(b, p, q);
  dBodySetGyroscopicMode(b, 1);
  dGeomID g = dCreateSphere(impl_->uav_space, radius_m);
  dGeomSetBody(g, b);
  impl_->tags.push_back({ObstacleKind::kUav, index});
  dGeomSetData(g, &impl_->tags.back());
  impl_->bodies.push_back(b);
  impl_->geoms.push_back(g);
  BodyData d;
  d.p = p;
  d.q = q.normalized();
  d.mass = mass_kg;
  d.inertia = inertia;
  impl_->data.push_back(d);
  dBodyDisable(b);  // ODE steps a body only while it has contacts
  return index;
}

void OdeWorld::AddGroundPlane(double height_m) {
  dGeomID g = dCreatePlane(impl_->static_space, 0, 0, 1, height_m);
  impl_->tags.push_back({ObstacleKind::kTerrain, -1});
  dGeomSetData(g, &impl_->tags.back());
}

void OdeWorld::AddHeightfield(const DemGrid& dem) {
  const double w = (dem.ncols - 1) * dem.cell_size_m;
  const double d = (dem.nrows - 1) * dem.cell_size_m;
  dHeightfieldDataID h = dGeomHeightfieldDataCreate();
  // Row 0 of the grid (north) is local z = -d/2, which the rotation below maps to world +y.
  double hmin = dem.heights_m[0], hmax = dem.heights_m[0];
  for (double v : dem.heights_m) {
    hmin = std::min(hmin, v);
    hmax = std::max(hmax, v);
  }
  dGeomHeightfieldDataBuildDouble(h, dem.heights_m.data(), 1, w, d, dem.ncols, dem.nrows, 1.0, 0.0,
                                  1.0, 0);
  dGeomHeightfieldDataSetBounds(h, hmin - 1.0, hmax + 1.0);
  impl_->heightfields.push_back(h);
  dGeomID g = dCreateHeightfield(impl_->static_space, h, 1);
  dGeomSetPosition(g, dem.xll_m + 0.5 * w, dem.yll_m + 0.5 * d, 0.0);
  dMatrix3 r = {1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0};  // local y -> world z, local z -> world -y
  dGeomSetRotation(g, r);
  impl_->tags.push_back({ObstacleKind::kTerrain, -1});
  dGeomSetData(g, &impl_->tags.back());
  AddGroundPlane(hmin);  // outside the grid the terrain continues at its minimum
}

void OdeWorld::AddBuilding(const Building& b, int index) {
  auto poly = b.footprint_m;
  if (TwiceSignedArea(poly) < 0.0) std::reverse(poly.begin(), poly.end());
  const int n = static_cast<int>(poly.size());
  impl_->meshes.emplace_back();
  Mesh& m = impl_->meshes.back();
  const double z0 = b.base_m, z1 = b.base_m + b.height_m;
  for (int i = 0; i < n; ++i) m.vertices.insert(m.vertices.end(), {poly[i][0], poly[i][1], z0});
  for (int i = 0; i < n; ++i) m.vertices.insert(m.vertices.end(), {poly[i][0], poly[i][1], z1});
  auto tri = [&m](int a, int c, int d) {
    m.indices.insert(m.indices.end(), {static_cast<dTriIndex>(a), static_cast<dTriIndex>(c),
                                       static_cast<dTriIndex>(d)});
  };
  for (int i = 0; i < n; ++i) {  // walls, outward normals
    const int j = (i + 1) % n;
    tri(i, j, n + j);
    tri(i, n + j, n + i);
  }
  const std::vector<int> roof = TriangulatePolygon(poly);
  for (std::size_t k = 0; k < roof.size(); k += 3) {
    tri(n + roof[k], n + roof[k + 1], n + roof[k + 2]);  // roof, normal +z
    tri(roof[k], roof[k + 2], roof[k + 1]);              // floor, normal -z
  }
  m.data = dGeomTriMeshDataCreate();
  dGeomTriMeshDataBuildDouble(m.data, m.vertices.data(), 3 * sizeof(double),
                              static_cast<int>(m.vertices.size() / 3), m.indices.data(),
                              static_cast<int>(m.indices.size()), 3 * sizeof(dTriIndex));
  dGeomID g = dCreateTriMesh(impl_->static_space, m.data, nullptr, nullptr, nullptr);
  impl_->tags.push_back({ObstacleKind::kBuilding, index});
  dGeomSetData(g, &impl_->tags.back());
}

BodyState OdeWorld::State(int i) const {
  const BodyData& d = impl_->data[i];
  return {d.p, d.v, d.q, d.w};
}

void OdeWorld::SetState(int i, const BodyState& s) {
  BodyData& d = impl_->data[i];
  d.p = s.position_m;
  d.v = s.velocity_m_s;
  d.q = s.attitude.normalized();
  d.w = s.angular_rate_rad_s;
  SetOdePose(impl_->bodies[i], d.p, d.q);
}

void OdeWorld::AddForces(int i, const Vec3& fb, const Vec3& tb, const Vec3& fw) {
  BodyData& d = impl_->data[i];
  d.force_world += d.q * fb + fw;
  d.torque_body += tb;
}

void OdeWorld::SetEnabled(int i, bool enabled) {
  BodyData& d = impl_->data[i];
  d.resting = !enabled;
  if (!enabled) {
    d.v.setZero();
    d.w.setZero();
    d.force_world.setZero();
    d.torque_body.setZero();
  }
}

bool OdeWorld::Enabled(int i) const { return !impl_->data[i].resting; }

const std::vector<Contact>& OdeWorld::Collide() {
  // ODE's colliders need per-thread data; a Swarm may be stepped from another
  // thread than the one that built it (one thread at a time).
  thread_local bool thread_data = false;
  if (!thread_data) {
    dAllocateODEDataForThread(dAllocateMaskAll);
    thread_data = true;
  }
  auto& im = *impl_;
  im.raw.clear();
  im.sorted.clear();
  im.seq = 0;
  for (BodyData& d : im.data) d.contact = false;
  dSpaceCollide(im.uav_space, impl_.get(), &Impl::Callback);
  dSpaceCollide2(reinterpret_cast<dGeomID>(im.uav_space),
                 reinterpret_cast<dGeomID>(im.static_space), impl_.get(), &Impl::Callback);
  // Contacts are created in (uav, kind, other, order found for that pair): a
  // stable order independent of how the spaces enumerate pairs.
  std::stable_sort(im.raw.begin(), im.raw.end(), [](const RawContact& a, const RawContact& b) {
    if (a.uav != b.uav) return a.uav < b.uav;
    if (a.kind != b.kind) return a.kind < b.kind;
    return a.other < b.other;
  });
  for (const RawContact& r : im.raw) {
    dContact c{};
    c.surface.mode =
        dContactBounce | dContactSoftERP | dContactSoftCFM | dContactApprox1 | dContactRolling;
    c.surface.mu = im.contact_params.friction;
    c.surface.rho = im.contact_params.rolling_m;
    c.surface.rhoN = im.contact_params.rolling_m;
    c.surface.bounce = im.contact_params.bounce;
    c.surface.bounce_vel = 0.1;
    c.surface.soft_erp = 0.5;
    c.surface.soft_cfm = 1e-4;
    c.geom = r.geom;
    dJointID j = dJointCreateContact(im.world, im.contacts, &c);
    dJointAttach(j, r.b1, r.b2);
    im.sorted.push_back({r.uav, static_cast<ObstacleKind>(r.kind), r.other, FromOde(r.geom.normal),
                         FromOde(r.geom.pos)});
  }
  return im.sorted;
}

void OdeWorld::Step(double dt_s) {
  auto& im = *impl_;
  bool any_contact = false;
  const std::size_t n = im.data.size();
  for (std::size_t i = 0; i < n; ++i) {
    BodyData& d = im.data[i];
    dBodyID b = im.bodies[i];
    if (d.resting) continue;
    if (d.contact) {
      // Hand the body to ODE for this step: state in, forces in.
      any_contact = true;
      dBodyEnable(b);
      SetOdePose(b, d.p, d.q);
      dBodySetLinearVel(b, d.v.x(), d.v.y(), d.v.z());
      dBodySetAngularVel(b, d.w.x(), d.w.y(), d.w.z());
      dBodySetForce(b, d.force_world.x(), d.force_world.y(), d.force_world.z());
      dBodySetTorque(b, 0, 0, 0);
      dBodyAddRelTorque(b, d.torque_body.x(), d.torque_body.y(), d.torque_body.z());
    } else {
      if (dBodyIsEnabled(b)) dBodyDisable(b);
      IntegrateFree(d, im.gravity, dt_s);
      SetOdePose(b, d.p, d.q);  // moves the geom for the next collision pass
    }
    d.force_world.setZero();
    d.torque_body.setZero();
  }
  if (any_contact) {
    // ODE's QuickStep shuffles constraints with a process-global generator; give
    // every world its own sequence so results do not depend on other worlds.
    dRandSetSeed(im.ode_rand_seed);
    dWorldQuickStep(im.world, dt_s);
    im.ode_rand_seed = dRandGetSeed();
    for (std::size_t i = 0; i < n; ++i) {
      BodyData& d = im.data[i];
      if (d.resting || !d.contact) continue;
      dBodyID b = im.bodies[i];
      d.p = FromOde(dBodyGetPosition(b));
      d.v = FromOde(dBodyGetLinearVel(b));
      d.q = QuatFromOde(dBodyGetQuaternion(b));
      d.w = FromOde(dBodyGetAngularVel(b));
    }
  }
  dJointGroupEmpty(im.contacts);
}

std::vector<int> TriangulatePolygon(const std::vector<Vec2>& in) {
  std::vector<int> idx(in.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<int>(i);
  if (TwiceSignedArea(in) < 0.0) std::reverse(idx.begin(), idx.end());
  auto cross = [&](int a, int b, int c) {
    return (in[b][0] - in[a][0]) * (in[c][1] - in[a][1]) -
           (in[b][1] - in[a][1]) * (in[c][0] - in[a][0]);
  };
  auto inside = [&](int p, int a, int b, int c) {
    return cross(a, b, p) >= 0 && cross(b, c, p) >= 0 && cross(c, a, p) >= 0;
  };
  std::vector<int> out;
  while (idx.size() > 3) {
    bool clipped = false;
    const std::size_t n = idx.size();
    for (std::size_t i = 0; i < n; ++i) {
      const int a = idx[(i + n - 1) % n], b = idx[i], c = idx[(i + 1) % n];
      if (cross(a, b, c) <= 0) continue;  // reflex
      bool empty = true;
      for (int p : idx) {
        if (p != a && p != b && p != c && inside(p, a, b, c)) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      out.insert(out.end(), {a, b, c});
      idx.erase(idx.begin() + static_cast<long>(i));
      clipped = true;
      break;
    }
    if (!clipped) throw std::invalid_argument("building footprint is not a simple polygon");
  }
  if (idx.size() == 3) out.insert(out.end(), {idx[0], idx[1], idx[2]});
  return out;
}

}  // namespace swarmsim::engine
