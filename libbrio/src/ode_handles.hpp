#pragma once
// move-only owners of ODE handles; ODE types never leave the library's private sources.

#include <memory>
#include <ode/ode.h>

namespace brio::detail {

struct WorldDeleter {
  void operator()(dxWorld* w) const noexcept { dWorldDestroy(w); }
};
struct GeomDeleter {
  void operator()(dxGeom* g) const noexcept { dGeomDestroy(g); }
};
struct JointGroupDeleter {
  void operator()(dxJointGroup* g) const noexcept { dJointGroupDestroy(g); }
};

using WorldHandle = std::unique_ptr<dxWorld, WorldDeleter>;
using GeomHandle = std::unique_ptr<dxGeom, GeomDeleter>;
using JointGroupHandle = std::unique_ptr<dxJointGroup, JointGroupDeleter>;

// initialises ODE once per process and its per-thread data once per thread
void ensure_ode_ready();

}  // namespace brio::detail
