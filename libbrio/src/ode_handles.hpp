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

struct ThreadingDeleter {
  void operator()(dxThreadingImplementation* t) const noexcept { dThreadingFreeImplementation(t); }
};

using WorldHandle = std::unique_ptr<dxWorld, WorldDeleter>;
// a world's own stepping "threading" (single-threaded): ODE's built-in default is one object shared by every
// world, which breaks when worlds step on several threads at once
using ThreadingHandle = std::unique_ptr<dxThreadingImplementation, ThreadingDeleter>;
using GeomHandle = std::unique_ptr<dxGeom, GeomDeleter>;
using JointGroupHandle = std::unique_ptr<dxJointGroup, JointGroupDeleter>;

}  // namespace brio::detail
