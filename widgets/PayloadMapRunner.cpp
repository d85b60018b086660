#include "widgets/PayloadMapRunner.hpp"

#include "core/direct/DirectLimit.hpp"
#include "core/ocp/MaxPayloadSearch.hpp"
#include "core/io/ProjectOptions.hpp"
#include "core/io/ProjectProblem.hpp"
#include "core/ocp/OcpResult.hpp"

#include <QThread>

#include <chrono>
#include <mutex>
#include <stdexcept>

namespace payload::widgets {

namespace {

// Orders a queued invokeMethod for ThreadSanitizer, as in SweepRunner.cpp: the posting thread
// holds it across the call and the functor takes it before it reads a capture.
std::mutex postGate;

template <typename F>
void post(QObject* target, F f) {
  const std::lock_guard posting(postGate);
  QMetaObject::invokeMethod(
      target,
      [f] {
        { const std::lock_guard posted(postGate); }
        f();
      },
      Qt::QueuedConnection);
}

}  // namespace

PayloadMapRunner::PayloadMapRunner(QObject* parent) : QObject(parent) {
  qRegisterMetaType<MapCellsPtr>();
  qRegisterMetaType<MapCellResultPtr>();
}

PayloadMapRunner::~PayloadMapRunner() {
  if (thread_) {
    cancel_->store(true);
    thread_->wait();
    delete thread_;
  }
}

void PayloadMapRunner::cancel() {
  if (cancel_) cancel_->store(true);
}

bool PayloadMapRunner::start(const MapSpec& spec, QString* error) {
  if (thread_) {
    *error = tr("a map is being computed");
    return false;
  }
  auto info = std::make_shared<MapRunInfo>();
  try {
    if (!spec.model) throw std::invalid_argument("no arm loaded");
    if (const std::string why = gridProblem(spec.grid); !why.empty()) throw std::invalid_argument(why);
    validateForJoints(spec.project, spec.model->dof());
    info->spec = spec;
    info->problem = problemFromProject(spec.project, spec.model);
  } catch (const std::exception& e) {
    *error = QString::fromUtf8(e.what());
    return false;
  }
  info_ = info;
  lastError_.clear();
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  auto cancel = cancel_;
  thread_ = QThread::create([this, info, cancel] {
    const auto started = std::chrono::steady_clock::now();
    const MapSpec& spec = info->spec;
    int done = 0;     // cells finished (this thread's count, under `lock`)
    QString failure;  // an exception's message: the map failed, it was not cancelled
    try {
      MapOptions mapOptions;
      mapOptions.vary = spec.vary;
      mapOptions.branch = spec.branch;
      mapOptions.cancel = cancel.get();
      auto cells = std::make_shared<const std::vector<MapCell>>(mapCells(info->problem, spec.grid, mapOptions));
      if (!cancel->load()) {
        post(this, [this, cells] { emit cellsReady(cells); });
        // Per cell the limit's columns, written by the cell's worker in afterSearch and read
        // by `done` after it on the same worker.
        struct Limit {
          bool has = false;
          double mp = 0.0;  // kg
          std::string status;
        };
        std::vector<Limit> limits(cells->size());
        std::mutex lock;
        MapRunOptions run;
        run.threads = spec.threads > 0 ? spec.threads : QThread::idealThreadCount();
        run.cancel = cancel.get();
        if (spec.limit) {
          run.afterSearch = [&](const MapCell& cell, const OptimalControlProblem& p, const PayloadSearchResult& r) {
            direct::LimitOptions lo;  // as payload-cli map --limit: 20 intervals first
            lo.timeCap = spec.project.solver.search.timeCap;
            lo.cancel = cancel.get();
            direct::LimitResult limit;
            if (const auto final = r.final()) {
              const direct::WarmStart warm = direct::warmStartFrom(*final);
              limit = direct::findPayloadLimit(p, lo, &warm);
            } else {
              limit = direct::findPayloadLimit(p, lo);
            }
            limits[static_cast<size_t>(cell.index)] = {limit.intervals > 0, limit.mpLimit, limit.status};
            return limit.status != "cancelled";
          };
        }
        run.done = [&](const MapCell& cell, const MapCellOutcome& o) {
          auto result = std::make_shared<MapCellResult>();
          result->cell = cell;
          result->outcome = o;
          std::vector<std::string> extra;
          if (spec.limit) {
            const Limit& l = limits[static_cast<size_t>(cell.index)];
            result->hasLimit = cell.reachable && l.has;
            result->mpLimit = l.mp;
            result->limitStatus = cell.reachable ? l.status : "";
            extra = {result->hasLimit ? shortestText(l.mp) : "", result->limitStatus};
          }
          result->csvFields = mapCsvFields(cell, o, extra);
          MapCellResultPtr shared = std::move(result);
          const std::lock_guard counting(lock);
          ++done;
          post(this, [this, shared] { emit cellFinished(shared); });
        };
        runPayloadMap(info->problem, *cells, spec.vary, payloadSearchOptionsFrom(spec.project.solver), run);
      }
    } catch (const std::exception& e) {
      failure = QString::fromUtf8(e.what());
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    const bool cancelled = cancel->load() || !failure.isEmpty();
    post(this, [this, cancelled, done, seconds, failure] {
      if (thread_) {
        thread_->wait();
        delete thread_;
        thread_ = nullptr;
      }
      lastError_ = failure;
      emit finished(cancelled, done, seconds);
    });
  });
  thread_->start();
  return true;
}

}  // namespace payload::widgets
