#include "hstdyn/solver/cvode_integrator.hpp"

#include <cmath>
#include <cstdlib>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_config.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "serial_vector_ops.hpp"

namespace hstdyn {

// One owner per SUNDIALS handle: the deleters run in reverse order of creation.
struct CvodeIntegrator::Handles {
  struct CtxDel { void operator()(SUNContext c) const { SUNContext_Free(&c); } };
  struct VecDel { void operator()(N_Vector v) const { N_VDestroy(v); } };
  struct MemDel { void operator()(void* m) const { CVodeFree(&m); } };
  struct MatDel { void operator()(SUNMatrix a) const { SUNMatDestroy(a); } };
  struct LsDel { void operator()(SUNLinearSolver s) const { SUNLinSolFree(s); } };
  struct NlsDel { void operator()(SUNNonlinearSolver s) const { SUNNonlinSolFree(s); } };
  std::unique_ptr<std::remove_pointer_t<SUNContext>, CtxDel> ctx;
  std::unique_ptr<std::remove_pointer_t<N_Vector>, VecDel> y, atol, work;
  std::unique_ptr<void, MemDel> mem;
  std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatDel> A;
  std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LsDel> ls;
  std::unique_ptr<std::remove_pointer_t<SUNNonlinearSolver>, NlsDel> nls;
  // Destruction order: solvers and memory before vectors, context last.
  ~Handles() {
    mem.reset();
    nls.reset();
    ls.reset();
    A.reset();
    work.reset();
    atol.reset();
    y.reset();
    ctx.reset();
  }
};

int cvode_rhs_trampoline(double t, void* y, void* ydot, void* user) {
  auto* self = static_cast<CvodeIntegrator*>(user);
  try {
    self->f_(t, N_VGetArrayPointer(static_cast<N_Vector>(y)),
             N_VGetArrayPointer(static_cast<N_Vector>(ydot)));
    return 0;
  } catch (...) {
    self->pending_ = std::current_exception();
    return -1;  // unrecoverable: CVODE stops and step() rethrows
  }
}

namespace {

extern "C" int rhs_c(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
  return cvode_rhs_trampoline(t, y, ydot, user);
}

void append_message(std::string* out, const std::string& where, const char* msg) {
  if (out->size() < 4096) *out += where + ": " + msg + "\n";
}

// SUNDIALS 7 replaced each package's error handler by the context's stack of handlers.
#if SUNDIALS_VERSION_MAJOR >= 7
extern "C" void error_handler_c(int, const char* function, const char*, const char* msg,
                                SUNErrCode, void* user, SUNContext) {
  append_message(static_cast<std::string*>(user), function, msg);
}
#else
extern "C" void error_handler_c(int, const char* module, const char* function, char* msg,
                                void* user) {
  append_message(static_cast<std::string*>(user), std::string(module) + "/" + function, msg);
}
#endif

std::string flag_name(int flag) {
  char* s = CVodeGetReturnFlagName(flag);
  std::string r = s ? s : "unknown";
  std::free(s);
  return r;
}

}  // namespace

CvodeIntegrator::CvodeIntegrator(Method method, double rtol, const Eigen::VectorXd& atol, Rhs f,
                                 double t0, const Eigen::VectorXd& y0)
    : n_(static_cast<int>(y0.size())), f_(std::move(f)), h_(std::make_unique<Handles>()) {
  SUNContext ctx = nullptr;
#if SUNDIALS_VERSION_MAJOR >= 7
  if (SUNContext_Create(SUN_COMM_NULL, &ctx) != 0)
    throw std::runtime_error("SUNContext_Create failed");
  h_->ctx.reset(ctx);
  // Errors go to our handler alone (the default one prints them to stderr as well). Warnings go to
  // the context's logger, which would print them to stdout: without one they are dropped, as 6.4
  // dropped them unless the run failed.
  if (SUNContext_ClearErrHandlers(ctx) != 0 ||
      SUNContext_PushErrHandler(ctx, error_handler_c, &messages_) != 0 ||
      SUNContext_SetLogger(ctx, nullptr) != 0)
    throw std::runtime_error("SUNDIALS context set-up failed");
#else
  if (SUNContext_Create(nullptr, &ctx) != 0) throw std::runtime_error("SUNContext_Create failed");
  h_->ctx.reset(ctx);
#endif
  h_->y.reset(N_VNew_Serial(n_, ctx));
  h_->atol.reset(N_VNew_Serial(n_, ctx));
  h_->work.reset(N_VNew_Serial(n_, ctx));
  if (!h_->y || !h_->atol || !h_->work) throw std::runtime_error("N_VNew_Serial failed");
  // Fused vector operations let CVODE update its Nordsieck history in one pass per step; the four
  // most used kernels are ours (serial_vector_ops.hpp says why). CVODE's vectors are clones of y.
  N_VEnableFusedOps_Serial(h_->y.get(), SUNTRUE);
  detail::install_optimised_ops(h_->y.get());
  for (int i = 0; i < n_; ++i) {
    NV_Ith_S(h_->y.get(), i) = y0[i];
    NV_Ith_S(h_->atol.get(), i) = atol[i];
  }
  h_->mem.reset(CVodeCreate(method == Method::adams ? CV_ADAMS : CV_BDF, ctx));
  if (!h_->mem) throw std::runtime_error("CVodeCreate failed");
  void* mem = h_->mem.get();
#if SUNDIALS_VERSION_MAJOR < 7
  CVodeSetErrHandlerFn(mem, error_handler_c, &messages_);
#endif
  int flag = CVodeInit(mem, rhs_c, t0, h_->y.get());
  if (flag == CV_SUCCESS) flag = CVodeSVtolerances(mem, rtol, h_->atol.get());
  if (flag == CV_SUCCESS) flag = CVodeSetUserData(mem, this);
  if (flag == CV_SUCCESS) flag = CVodeSetMaxNumSteps(mem, 100000000L);
  if (flag != CV_SUCCESS) fail(flag, "CVODE set-up");
  if (method == Method::adams) {
    h_->nls.reset(SUNNonlinSol_FixedPoint(h_->y.get(), 0, ctx));
    flag = CVodeSetNonlinearSolver(mem, h_->nls.get());
  } else {
    h_->A.reset(SUNDenseMatrix(n_, n_, ctx));
    h_->ls.reset(SUNLinSol_Dense(h_->y.get(), h_->A.get(), ctx));
    flag = CVodeSetLinearSolver(mem, h_->ls.get(), h_->A.get());
  }
  if (flag != CV_SUCCESS) fail(flag, "CVODE solver set-up");
}

CvodeIntegrator::~CvodeIntegrator() = default;

void CvodeIntegrator::fail(int flag, const char* where) {
  if (pending_) {
    auto e = pending_;
    pending_ = nullptr;
    std::rethrow_exception(e);
  }
  int worst = -1;
  void* mem = h_->mem.get();
  double t = 0;
  if (mem) {
    CVodeGetCurrentTime(mem, &t);
    // The component with the largest weighted local error is what was diverging.
    if (CVodeGetEstLocalErrors(mem, h_->work.get()) == CV_SUCCESS) {
      N_Vector w = N_VClone(h_->work.get());
      if (w && CVodeGetErrWeights(mem, w) == CV_SUCCESS) {
        // The first non-finite component, else the largest.
        double best = -1;
        for (int i = 0; i < n_ && std::isfinite(best); ++i) {
          const double e = std::abs(NV_Ith_S(h_->work.get(), i) * NV_Ith_S(w, i));
          if (!std::isfinite(e) || e > best) best = e, worst = i;
        }
      }
      if (w) N_VDestroy(w);
    }
  }
  std::string msg = std::string(where) + " failed at t = " + std::to_string(t) + " s with " +
                    flag_name(flag);
  if (!messages_.empty()) msg += ": " + messages_.substr(0, messages_.find_last_not_of('\n') + 1);
  throw SolverError(msg, t, flag_name(flag), worst);
}

void CvodeIntegrator::set_max_step(double h) {
  if (h > 0) CVodeSetMaxStep(h_->mem.get(), h);
}

void CvodeIntegrator::set_stop_time(double t_stop) {
  const int flag = CVodeSetStopTime(h_->mem.get(), t_stop);
  if (flag != CV_SUCCESS) fail(flag, "CVodeSetStopTime");
}

double CvodeIntegrator::step(double t_out) {
  double t = 0;
  const int flag = CVode(h_->mem.get(), t_out, h_->y.get(), &t, CV_ONE_STEP);
  if (flag < 0 || pending_) fail(flag, "CVode");
  return t;
}

void CvodeIntegrator::interpolate(double t, double* y, int k) const {
  N_Vector out = h_->work.get();
  const int flag = CVodeGetDky(h_->mem.get(), t, k, out);
  if (flag != CV_SUCCESS)
    throw SolverError("CVodeGetDky failed at t = " + std::to_string(t) + " s with " + flag_name(flag),
                      t, flag_name(flag), -1);
  const double* src = N_VGetArrayPointer(out);
  std::copy(src, src + n_, y);
}

double CvodeIntegrator::time() const {
  double t = 0;
  CVodeGetCurrentTime(h_->mem.get(), &t);
  return t;
}

void CvodeIntegrator::restart(double t, const double* y) {
  before_ = stats();
  std::copy(y, y + n_, N_VGetArrayPointer(h_->y.get()));
  const int flag = CVodeReInit(h_->mem.get(), t, h_->y.get());
  if (flag != CV_SUCCESS) fail(flag, "CVodeReInit");
}

SolverStats CvodeIntegrator::stats() const {
  SolverStats s;
  void* mem = h_->mem.get();
  CVodeGetNumSteps(mem, &s.steps);
  CVodeGetNumRhsEvals(mem, &s.rhs_evals);
  CVodeGetNumErrTestFails(mem, &s.err_test_fails);
  CVodeGetNonlinSolvStats(mem, &s.nonlin_iters, &s.nonlin_conv_fails);
  CVodeGetLastStep(mem, &s.last_step);
  if (h_->ls) {
    CVodeGetNumJacEvals(mem, &s.jac_evals);
    CVodeGetNumLinSolvSetups(mem, &s.lin_setups);
    long fe_ls = 0;
    CVodeGetNumLinRhsEvals(mem, &fe_ls);
    s.rhs_evals += fe_ls;
  }
  s.steps += before_.steps, s.rhs_evals += before_.rhs_evals, s.jac_evals += before_.jac_evals;
  s.lin_setups += before_.lin_setups, s.err_test_fails += before_.err_test_fails;
  s.nonlin_iters += before_.nonlin_iters, s.nonlin_conv_fails += before_.nonlin_conv_fails;
  return s;
}

}  // namespace hstdyn
