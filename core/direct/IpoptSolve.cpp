#include "core/direct/IpoptSolve.hpp"

#include <mutex>
#include <stdexcept>

namespace payload::direct {

namespace {

std::mutex& ipoptMutex() {
  static std::mutex m;
  return m;
}

}  // namespace

Ipopt::ApplicationReturnStatus solveWithIpopt(const Ipopt::SmartPtr<HermiteSimpsonNlp>& nlp,
                                              const IpoptSettings& settings) {
  std::lock_guard<std::mutex> lock(ipoptMutex());
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetStringValue("hessian_approximation", settings.exactHessian ? "exact" : "limited-memory");
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  app->Options()->SetNumericValue("tol", settings.tol);
  app->Options()->SetNumericValue("constr_viol_tol", 1e-9);
  app->Options()->SetNumericValue("acceptable_tol", 1e-6);
  app->Options()->SetIntegerValue("max_iter", settings.maxIterations);
  // MUMPS's working space beyond its own estimate, in percent (IPOPT's default is 1000):
  // the tenfold reserve is zeroed at every factorisation, a third of an iteration's time
  // at 160 intervals; IPOPT enlarges it by itself when a factorisation runs short.
  app->Options()->SetIntegerValue("mumps_mem_percent", 100);
  // MUMPS ordering: approximate minimum degree. The default (automatic choice) made the cost
  // of one iteration grow faster than the mesh (UR5, 320 intervals: 417 ms against 121 ms
  // with AMD, which grows about linearly: docs/performance.md).
  app->Options()->SetIntegerValue("mumps_pivot_order", 0);
  app->Options()->SetNumericValue("max_cpu_time", settings.maxCpuTime_s);
  if (nlp->hasStartMultipliers()) {
    // A start from the previous mesh's solution, primal and dual (IPOPT's warm start).
    app->Options()->SetStringValue("warm_start_init_point", "yes");
    app->Options()->SetNumericValue("warm_start_bound_push", settings.warmPush);
    app->Options()->SetNumericValue("warm_start_bound_frac", settings.warmPush);
    app->Options()->SetNumericValue("warm_start_slack_bound_push", settings.warmPush);
    app->Options()->SetNumericValue("warm_start_slack_bound_frac", settings.warmPush);
    app->Options()->SetNumericValue("warm_start_mult_bound_push", settings.warmPush);
    app->Options()->SetNumericValue("mu_init", settings.warmMu);
    app->Options()->SetStringValue("mu_strategy", "monotone");  // from mu_init down (IpoptSolve.hpp)
  }
  if (settings.timingStatistics) {  // IPOPT's summary and timing table on stdout
    app->Options()->SetIntegerValue("print_level", 3);
    app->Options()->SetStringValue("print_timing_statistics", "yes");
  }
  if (app->Initialize() != Ipopt::Solve_Succeeded)
    throw std::runtime_error("direct transcription: IPOPT failed to start");
  return app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
}

const char* ipoptStatusName(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
      return "solved";
    case Ipopt::Solved_To_Acceptable_Level:
      return "acceptable";
    case Ipopt::Infeasible_Problem_Detected:
      return "infeasible";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "iteration_cap";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "time_cap";
    case Ipopt::User_Requested_Stop:
      return "cancelled";
    case Ipopt::Restoration_Failed:
      return "restoration_failed";
    case Ipopt::Error_In_Step_Computation:
      return "step_error";
    default:
      return "failed";
  }
}

}  // namespace payload::direct
