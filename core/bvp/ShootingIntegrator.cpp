#include "core/bvp/ShootingIntegrator.hpp"

#include "core/bvp/BvpProblem.hpp"

#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <stdexcept>

namespace payload::bvp {

namespace {

// RAII handles, declared in the order SUNDIALS wants them made (context first); members
// are destroyed in reverse, so the solver memory goes before what it refers to.
struct Context {
  SUNContext ctx = nullptr;
  Context() {
    if (SUNContext_Create(nullptr, &ctx) != 0 || !ctx) throw std::runtime_error("SUNContext_Create failed");
  }
  ~Context() {
    if (ctx) SUNContext_Free(&ctx);
  }
};

struct Vector {
  N_Vector v = nullptr;
  ~Vector() {
    if (v) N_VDestroy(v);
  }
  double* data() const { return N_VGetArrayPointer(v); }
};

struct VectorArray {
  N_Vector* v = nullptr;
  int count = 0;
  ~VectorArray() {
    if (v) N_VDestroyVectorArray(v, count);
  }
};

struct DenseMatrix {
  SUNMatrix A = nullptr;
  ~DenseMatrix() {
    if (A) SUNMatDestroy(A);
  }
};

struct LinearSolver {
  SUNLinearSolver LS = nullptr;
  ~LinearSolver() {
    if (LS) SUNLinSolFree(LS);
  }
};

struct CvodeMemory {
  void* mem = nullptr;
  ~CvodeMemory() {
    if (mem) CVodeFree(&mem);
  }
};

void check(int flag, const char* what) {
  if (flag < 0) throw std::runtime_error(std::string(what) + " failed (flag " + std::to_string(flag) + ")");
}

std::string flagName(int flag) {
  char* name = CVodeGetReturnFlagName(flag);
  std::string out = name ? name : std::to_string(flag);
  std::free(name);
  return out;
}

}  // namespace

struct SegmentIntegrator::Impl {
  enum class Abort { None, Cancelled, TimeCap, Exception };

  BvpProblem& problem;
  SegmentSettings settings;
  int d;
  // Order matters (see above).
  Context context;
  Vector y, scratch, absTol;
  VectorArray yS;
  DenseMatrix A;
  LinearSolver LS;
  CvodeMemory cvode;
  bool initialised = false, sensInitialised = false, rootsActive = false;
  // Scratch for the callbacks.
  Eigen::VectorXd yv, fv, gv;
  Eigen::MatrixXd J;
  Eigen::VectorXd cachedY;
  double cachedT = 0.0;
  bool cacheValid = false;
  long rhsCalls = 0;
  Abort abort = Abort::None;
  bool nonFinite = false;
  std::string message, cvodeMessage;
  long steps = 0, switches = 0;

  Impl(BvpProblem& p, SegmentSettings s) : problem(p), settings(std::move(s)), d(p.dimension()) {
    if (settings.absTol.size() != d) settings.absTol = Eigen::VectorXd::Constant(d, 1e-8);
    y.v = N_VNew_Serial(d, context.ctx);
    scratch.v = N_VNew_Serial(d, context.ctx);
    absTol.v = N_VNew_Serial(d, context.ctx);
    if (!y.v || !scratch.v || !absTol.v) throw std::runtime_error("N_VNew_Serial failed");
    Eigen::Map<Eigen::VectorXd>(absTol.data(), d) = settings.absTol;
    yS.v = N_VCloneVectorArray(d, y.v);
    yS.count = d;
    if (!yS.v) throw std::runtime_error("N_VCloneVectorArray failed");
    cvode.mem = CVodeCreate(CV_BDF, context.ctx);
    if (!cvode.mem) throw std::runtime_error("CVodeCreate failed");
    A.A = SUNDenseMatrix(d, d, context.ctx);
    if (!A.A) throw std::runtime_error("SUNDenseMatrix failed");
    LS.LS = SUNLinSol_Dense(y.v, A.A, context.ctx);
    if (!LS.LS) throw std::runtime_error("SUNLinSol_Dense failed");
    yv.resize(d);
    fv.resize(d);
    J.resize(d, d);
    gv.resize(settings.switchingCount);
  }

  bool stopRequested() {
    if (settings.cancel && settings.cancel->load(std::memory_order_relaxed)) {
      abort = Abort::Cancelled;
      return true;
    }
    if ((++rhsCalls & 31) == 0 && std::chrono::steady_clock::now() > settings.deadline) {
      abort = Abort::TimeCap;
      return true;
    }
    return false;
  }

  // f (and J) at (t, y) into fv (and J); 0, 1 (recoverable: non-finite) or −1 (stop).
  int evaluate(double t, N_Vector yvec, bool withJacobian) {
    if (stopRequested()) return -1;
    yv = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(yvec), d);
    if (!yv.allFinite()) {
      nonFinite = true;
      return 1;
    }
    if (withJacobian && cacheValid && t == cachedT && yv == cachedY) return 0;
    try {
      problem.evaluate(t, yv, fv, withJacobian ? &J : nullptr);
    } catch (const std::exception& error) {
      abort = Abort::Exception;
      message = error.what();
      return -1;
    }
    if (!fv.allFinite() || (withJacobian && !J.allFinite())) {
      nonFinite = true;
      cacheValid = false;
      return 1;
    }
    if (withJacobian) {
      cachedT = t;
      cachedY = yv;
      cacheValid = true;
    }
    return 0;
  }

  static int rhs(realtype t, N_Vector yvec, N_Vector ydot, void* data) {
    Impl& self = *static_cast<Impl*>(data);
    const int flag = self.evaluate(t, yvec, false);
    if (flag != 0) return flag;
    Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(ydot), self.d) = self.fv;
    return 0;
  }

  static int jacobian(realtype t, N_Vector yvec, N_Vector, SUNMatrix Jac, void* data, N_Vector, N_Vector,
                      N_Vector) {
    Impl& self = *static_cast<Impl*>(data);
    const int flag = self.evaluate(t, yvec, true);
    if (flag != 0) return flag;
    // SUNDIALS dense matrices are column-major, as Eigen's default.
    Eigen::Map<Eigen::MatrixXd>(SUNDenseMatrix_Data(Jac), self.d, self.d) = self.J;
    return 0;
  }

  // Sensitivity RHS: ṡᵢ = J(t, y) sᵢ (the seeds are initial values, no parameters).
  static int sensitivityRhs(int Ns, realtype t, N_Vector yvec, N_Vector, N_Vector* yS, N_Vector* ySdot,
                            void* data, N_Vector, N_Vector) {
    Impl& self = *static_cast<Impl*>(data);
    const int flag = self.evaluate(t, yvec, true);
    if (flag != 0) return flag;
    for (int i = 0; i < Ns; ++i) {
      Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(ySdot[i]), self.d).noalias() =
          self.J * Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(yS[i]), self.d);
    }
    return 0;
  }

  static int root(realtype t, N_Vector yvec, realtype* gout, void* data) {
    Impl& self = *static_cast<Impl*>(data);
    self.yv = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(yvec), self.d);
    try {
      self.settings.switching(t, self.yv, self.gv);
    } catch (const std::exception& error) {
      self.abort = Abort::Exception;
      self.message = error.what();
      return -1;
    }
    for (int i = 0; i < self.settings.switchingCount; ++i)
      gout[i] = std::isfinite(self.gv(i)) ? self.gv(i) : 1.0;
    return 0;
  }

  static void errorHandler(int, const char*, const char* function, char* msg, void* data) {
    Impl& self = *static_cast<Impl*>(data);
    self.cvodeMessage = std::string(function) + ": " + msg;
  }

  void setUp(double t0) {
    void* mem = cvode.mem;
    check(CVodeInit(mem, rhs, t0, y.v), "CVodeInit");
    check(CVodeSetUserData(mem, this), "CVodeSetUserData");
    check(CVodeSetErrHandlerFn(mem, errorHandler, this), "CVodeSetErrHandlerFn");
    check(CVodeSVtolerances(mem, settings.relTol, absTol.v), "CVodeSVtolerances");
    check(CVodeSetLinearSolver(mem, LS.LS, A.A), "CVodeSetLinearSolver");
    check(CVodeSetJacFn(mem, jacobian), "CVodeSetJacFn");
    check(CVodeSetMaxNumSteps(mem, settings.maxSteps), "CVodeSetMaxNumSteps");
    initialised = true;
  }

  void setRoots(bool on) {
    if (on == rootsActive) return;
    check(CVodeRootInit(cvode.mem, on ? settings.switchingCount : 0, on ? root : nullptr), "CVodeRootInit");
    if (on) check(CVodeSetNoInactiveRootWarn(cvode.mem), "CVodeSetNoInactiveRootWarn");
    rootsActive = on;
  }

  // Restarts at (t, y, yS) (after a switch, or at a segment's start).
  void restart(double t, bool sensitivities) {
    check(CVodeReInit(cvode.mem, t, y.v), "CVodeReInit");
    if (sensitivities) check(CVodeSensReInit(cvode.mem, CV_SIMULTANEOUS, yS.v), "CVodeSensReInit");
  }

  void accumulateSteps() {
    long n = 0;
    if (CVodeGetNumSteps(cvode.mem, &n) >= 0) steps += n;
  }

  void recordPoint(double t, const Eigen::Map<const Eigen::VectorXd>& value, SegmentRecord& record) {
    Eigen::VectorXd f(d);
    try {
      problem.evaluate(t, value, f, nullptr);
    } catch (const std::exception&) {
      f.setConstant(std::nan(""));
    }
    record.t.push_back(t);
    record.y.emplace_back(value);
    record.f.push_back(std::move(f));
  }

  SegmentOutcome fail(int flag) {
    if (abort == Abort::Cancelled) {
      message = "cancelled";
      return SegmentOutcome::Cancelled;
    }
    if (abort == Abort::TimeCap) {
      message = "the time cap was reached";
      return SegmentOutcome::TimeCap;
    }
    if (abort == Abort::Exception) return SegmentOutcome::Failed;
    message = "CVODES " + flagName(flag) + (cvodeMessage.empty() ? "" : " (" + cvodeMessage + ")");
    return nonFinite ? SegmentOutcome::NonFinite : SegmentOutcome::Failed;
  }

  SegmentOutcome integrate(double t0, double t1, const Eigen::VectorXd& y0, Eigen::VectorXd& y1,
                           Eigen::MatrixXd* Phi, SegmentRecord* record) {
    abort = Abort::None;
    nonFinite = false;
    cacheValid = false;
    message.clear();
    cvodeMessage.clear();
    if (y0.size() != d || !y0.allFinite()) {
      message = "non-finite initial value";
      return SegmentOutcome::NonFinite;
    }
    Eigen::Map<Eigen::VectorXd>(y.data(), d) = y0;
    const bool sens = Phi != nullptr;
    if (sens) {
      for (int i = 0; i < d; ++i) {
        Eigen::Map<Eigen::VectorXd> s(N_VGetArrayPointer(yS.v[i]), d);
        s.setZero();
        s(i) = 1.0;
      }
    }
    if (!initialised) {
      setUp(t0);
    } else {
      restart(t0, false);
    }
    void* mem = cvode.mem;
    if (sens) {
      if (!sensInitialised) {
        check(CVodeSensInit(mem, d, CV_SIMULTANEOUS, sensitivityRhs, yS.v), "CVodeSensInit");
        std::vector<N_Vector> tolerances(d, absTol.v);
        check(CVodeSensSVtolerances(mem, settings.relTol, tolerances.data()), "CVodeSensSVtolerances");
        check(CVodeSetSensErrCon(mem, settings.sensitivityErrorControl ? SUNTRUE : SUNFALSE),
              "CVodeSetSensErrCon");
        sensInitialised = true;
      } else {
        check(CVodeSensReInit(mem, CV_SIMULTANEOUS, yS.v), "CVodeSensReInit");
      }
    } else if (sensInitialised) {
      check(CVodeSensToggleOff(mem), "CVodeSensToggleOff");
    }
    setRoots(bool(settings.switching) && settings.switchingCount > 0);
    check(CVodeSetStopTime(mem, t1), "CVodeSetStopTime");

    const double span = t1 - t0;
    int segmentSwitches = 0;
    double t = t0;
    const int task = record ? CV_ONE_STEP : CV_NORMAL;
    while (t < t1) {
      realtype tret = t;
      const int flag = CVode(mem, t1, y.v, &tret, task);
      if (flag < 0) {
        accumulateSteps();
        return fail(flag);
      }
      if (record) {
        const double gap = settings.maxOutputGap;
        if (gap > 0.0 && tret - t > gap) {
          const int pieces = static_cast<int>(std::ceil((tret - t) / gap));
          for (int j = 1; j < pieces; ++j) {
            const double tj = t + (tret - t) * j / pieces;
            if (CVodeGetDky(mem, tj, 0, scratch.v) == CV_SUCCESS)
              recordPoint(tj, Eigen::Map<const Eigen::VectorXd>(scratch.data(), d), *record);
          }
        }
        recordPoint(tret, Eigen::Map<const Eigen::VectorXd>(y.data(), d), *record);
      }
      t = tret;
      if (flag == CV_TSTOP_RETURN || t >= t1) break;
      if (flag == CV_ROOT_RETURN) {
        ++segmentSwitches;
        ++switches;
        if (segmentSwitches >= settings.maxSwitches) setRoots(false);
        // Restart at the switch unless it is at the very end of the segment.
        if (t1 - t > 1e-10 * span) {
          accumulateSteps();
          if (sens) {
            realtype ts = t;
            check(CVodeGetSens(mem, &ts, yS.v), "CVodeGetSens");
          }
          restart(t, sens);
          check(CVodeSetStopTime(mem, t1), "CVodeSetStopTime");
        }
      }
    }
    accumulateSteps();
    y1 = Eigen::Map<const Eigen::VectorXd>(y.data(), d);
    if (sens) {
      realtype ts = t;
      check(CVodeGetSens(mem, &ts, yS.v), "CVodeGetSens");
      Phi->resize(d, d);
      for (int i = 0; i < d; ++i)
        Phi->col(i) = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(yS.v[i]), d);
      if (!Phi->allFinite()) {
        message = "non-finite transition matrix";
        return SegmentOutcome::NonFinite;
      }
    }
    if (!y1.allFinite()) {
      message = "non-finite solution";
      return SegmentOutcome::NonFinite;
    }
    return SegmentOutcome::Ok;
  }
};

SegmentIntegrator::SegmentIntegrator(BvpProblem& problem, SegmentSettings settings)
    : impl_(std::make_unique<Impl>(problem, std::move(settings))) {}

SegmentIntegrator::~SegmentIntegrator() = default;

SegmentOutcome SegmentIntegrator::integrate(double t0, double t1, const Eigen::VectorXd& y0,
                                            Eigen::VectorXd& y1, Eigen::MatrixXd* Phi,
                                            SegmentRecord* record) {
  try {
    return impl_->integrate(t0, t1, y0, y1, Phi, record);
  } catch (const std::runtime_error& error) {
    impl_->message = error.what();
    return SegmentOutcome::Failed;
  }
}

const std::string& SegmentIntegrator::message() const { return impl_->message; }
long SegmentIntegrator::totalSteps() const { return impl_->steps; }
long SegmentIntegrator::totalSwitches() const { return impl_->switches; }

}  // namespace payload::bvp
