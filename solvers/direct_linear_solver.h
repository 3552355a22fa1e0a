#pragma once
// The SUNLinearSolver plumbing shared by rlvsim's own direct linear solvers
// (solvers/eigen_dense_linear_solver.h, solvers/block_triangular_linear_solver.h):
// a solver object whose content is a C++ object, with the operations every
// direct solver has in the same way (type, id, initialize, last flag, free)
// and the three that differ (setup, solve, space) given by the solver.
//
// Protocol (SUNDIALS 6.4 user guide, "The SUNLinearSolver API"): type
// SUNLINEARSOLVER_DIRECT, id SUNLINEARSOLVER_CUSTOM; initialize clears the
// last flag; free deletes the content and the object. Content must have a
// member `sunindextype last_flag`.

#include <exception>
#include <utility>

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>

namespace rlvsim::direct_linear_solver {

template <class Content>
Content* content_of(SUNLinearSolver s) {
  return static_cast<Content*>(s->content);
}

/// A new solver with content Content(args...) and the given setup, solve and
/// space operations; nullptr if SUNDIALS or the content's constructor fails
/// (e.g. std::bad_alloc for a size too large).
template <class Content, class... Args>
SUNLinearSolver make(SUNContext context, int (*setup)(SUNLinearSolver, SUNMatrix),
                     int (*solve)(SUNLinearSolver, SUNMatrix, N_Vector, N_Vector, sunrealtype),
                     int (*space)(SUNLinearSolver, long*, long*), Args&&... args) {
  SUNLinearSolver s = SUNLinSolNewEmpty(context);
  if (s == nullptr) return nullptr;
  try {
    s->content = new Content(std::forward<Args>(args)...);
  } catch (const std::exception&) {
    SUNLinSolFreeEmpty(s);
    return nullptr;
  }
  s->ops->gettype = [](SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; };
  s->ops->getid = [](SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; };
  s->ops->initialize = [](SUNLinearSolver solver) {
    content_of<Content>(solver)->last_flag = SUNLS_SUCCESS;
    return SUNLS_SUCCESS;
  };
  s->ops->setup = setup;
  s->ops->solve = solve;
  s->ops->lastflag = [](SUNLinearSolver solver) { return content_of<Content>(solver)->last_flag; };
  s->ops->space = space;
  s->ops->free = [](SUNLinearSolver solver) {
    if (solver == nullptr) return SUNLS_SUCCESS;
    delete content_of<Content>(solver);
    solver->content = nullptr;
    SUNLinSolFreeEmpty(solver);
    return SUNLS_SUCCESS;
  };
  return s;
}

}  // namespace rlvsim::direct_linear_solver
