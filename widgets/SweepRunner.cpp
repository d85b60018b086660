#include "widgets/SweepRunner.hpp"

#include "core/direct/LimitTrajectory.hpp"
#include "core/io/ProjectOptions.hpp"
#include "core/io/ProjectProblem.hpp"
#include "core/ocp/OcpResult.hpp"

#include <QThread>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <stdexcept>

namespace payload::widgets {

std::vector<double> sweepValues(double from, double to, int count, Spacing spacing) {
  if (!std::isfinite(from) || !std::isfinite(to)) throw std::invalid_argument("sweep range: not a number");
  if (count < 1) throw std::invalid_argument("sweep count: at least 1");
  if (spacing == Spacing::Log && (from <= 0.0 || to <= 0.0))
    throw std::invalid_argument("sweep range: log spacing needs from and to above 0");
  std::vector<double> out(static_cast<size_t>(count));
  for (int k = 0; k < count; ++k) {
    const double s = count == 1 ? 0.0 : static_cast<double>(k) / (count - 1);
    out[static_cast<size_t>(k)] = spacing == Spacing::Linear
                                      ? from + (to - from) * s
                                      : std::exp(std::log(from) + (std::log(to) - std::log(from)) * s);
  }
  out.back() = count == 1 ? from : to;  // exactly the end the user typed
  return out;
}

Project projectWithValue(const Project& base, const std::string& key, double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.17g", value);
  const std::string folder =
      base.sourceFile.empty() ? std::string() : std::filesystem::path(base.sourceFile).parent_path().string();
  Project p = loadProjectString(projectToJson(base), folder, {key + "=" + text},
                                base.sourceFile.empty() ? "<window project>" : base.sourceFile);
  p.sourceFile = base.sourceFile;
  p.urdfPath = base.urdfPath;
  return p;
}

namespace {

// Orders a queued invokeMethod for ThreadSanitizer. The functor is allocated and filled inside
// QMetaObject::invokeMethod, after anything a tsanRelease before the call could cover, and
// Qt's own locking that hands it to the UI thread is invisible to TSan. So the posting thread
// holds this mutex across the whole invokeMethod call and the functor locks it first, before
// it reads any capture: a real (uncontended, microseconds) ordering that TSan sees. A file
// scope object, so that taking it reads nothing the functor holds.
std::mutex postGate;

// A LimitOptions::progress that posts `post(intervals, iteration, mp)` to `target`'s thread
// at most every 100 ms (IPOPT calls it at every iteration).
template <typename Post>
std::function<void(const direct::LimitProgress&)> throttledLimitProgress(QObject* target, Post post) {
  auto last = std::make_shared<std::chrono::steady_clock::time_point>();
  auto first = std::make_shared<bool>(true);
  return [target, post, last, first](const direct::LimitProgress& p) {
    const auto now = std::chrono::steady_clock::now();
    if (!*first && now - *last < std::chrono::milliseconds(100)) return;
    *first = false;
    *last = now;
    const int intervals = p.intervals, iteration = p.iteration;
    const double mp = p.mp;
    const std::lock_guard posting(postGate);
    QMetaObject::invokeMethod(
        target,
        [post, intervals, iteration, mp] {
          { const std::lock_guard posted(postGate); }
          post(intervals, iteration, mp);
        },
        Qt::QueuedConnection);
  };
}

}  // namespace

bool limitDependsOn(const std::string& key) {
  for (const char* prefix : {"weights.", "solver.", "payload.", "name"})
    if (key.rfind(prefix, 0) == 0) return false;
  return true;
}

SweepRunner::SweepRunner(QObject* parent) : QObject(parent) {}

SweepRunner::~SweepRunner() {
  if (thread_) {
    cancel_->store(true);
    thread_->wait();
    delete thread_;
  }
}

void SweepRunner::cancel() {
  if (cancel_) cancel_->store(true);
}

bool SweepRunner::start(const SweepSpec& spec, QString* error) {
  if (thread_) {
    *error = tr("a sweep is running");
    return false;
  }
  auto jobs = std::make_shared<std::vector<direct::SweepJob>>();
  auto points = std::make_shared<std::vector<SweepPoint>>();
  const bool perValue = limitDependsOn(spec.key);
  try {
    if (!spec.model) throw std::invalid_argument("no arm loaded");
    if (spec.values.empty() || spec.formulations.empty()) throw std::invalid_argument("nothing to sweep");
    for (size_t v = 0; v < spec.values.size(); ++v) {
      for (size_t f = 0; f < spec.formulations.size(); ++f) {
        Project p = projectWithValue(spec.base, spec.key, spec.values[v]);
        p.solver.costates = spec.formulations[f];
        validateForJoints(p, spec.model->dof());
        direct::SweepJob job;
        job.label = spec.key + "=" + std::to_string(spec.values[v]);
        job.problem = problemFromProject(p, spec.model);
        job.search = payloadSearchOptionsFrom(p.solver);
        job.limit = spec.limit && f == 0 && (perValue || v == 0);
        job.limitOptions.timeCap = p.solver.search.timeCap;
        if (job.limit) {
          const int index = static_cast<int>(jobs->size());
          job.limitOptions.progress =
              throttledLimitProgress(this, [this, index](int intervals, int iteration, double mp) {
                emit limitProgress(index, intervals, iteration, mp);
              });
        }
        jobs->push_back(std::move(job));
        SweepPoint point;
        point.model = spec.model;
        point.job = static_cast<int>(points->size());
        point.key = spec.key;
        point.value = spec.values[v];
        point.formulation = spec.formulations[f];
        point.project = std::move(p);
        points->push_back(std::move(point));
      }
    }
  } catch (const std::exception& e) {
    *error = QString::fromUtf8(e.what());
    return false;
  }
  jobs_ = static_cast<int>(jobs->size());
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  auto cancel = cancel_;
  const int threads = spec.threads;
  thread_ = QThread::create([this, jobs, points, cancel, threads] {
    const auto started = std::chrono::steady_clock::now();
    std::atomic<int> done{0};
    QString failure;  // an exception's message: the sweep failed, it was not cancelled
    try {
      direct::runSweep(
          *jobs, threads,
          [&](int i, const direct::SweepOutcome& o) {  // on a worker thread
            auto point = std::make_shared<SweepPoint>((*points)[static_cast<size_t>(i)]);
            point->outcome = o;
            if (o.final) {
              point->project.mp = o.mpMax;
              point->trajectory =
                  std::make_shared<const Trajectory>(sampleTrajectory(*o.final, kPlotSamples));
            }
            ++done;
            SweepPointPtr shared = point;
            const std::lock_guard posting(postGate);
            QMetaObject::invokeMethod(
                this,
                [this, shared] {
                  { const std::lock_guard posted(postGate); }
                  emit pointFinished(shared);
                },
                Qt::QueuedConnection);
          },
          cancel.get());
    } catch (const std::exception& e) {
      failure = QString::fromUtf8(e.what());
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    const bool cancelled = cancel->load() || !failure.isEmpty();
    const int count = done.load();
    const std::lock_guard posting(postGate);
    QMetaObject::invokeMethod(
        this,
        [this, cancelled, count, seconds, failure, cancel] {
          { const std::lock_guard posted(postGate); }
          if (thread_) {
            thread_->wait();
            delete thread_;
            thread_ = nullptr;
          }
          lastError_ = failure;
          emit finished(cancelled, count, seconds);
        },
        Qt::QueuedConnection);
  });
  thread_->start();
  return true;
}

LimitRunner::LimitRunner(QObject* parent) : QObject(parent) {}

LimitRunner::~LimitRunner() {
  if (thread_) {
    cancel_->store(true);
    thread_->wait();
    delete thread_;
  }
}

void LimitRunner::cancel() {
  if (cancel_) cancel_->store(true);
}

bool LimitRunner::start(const OptimalControlProblem& problem, ResultPtr warm, double timeCap) {
  if (thread_) return false;
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  auto cancel = cancel_;
  thread_ = QThread::create([this, problem, warm, timeCap, cancel] {
    auto run = std::make_shared<LimitRun>();
    try {
      direct::LimitOptions options;
      options.timeCap = timeCap;
      options.cancel = cancel.get();
      options.progress = throttledLimitProgress(
          this, [this](int intervals, int iteration, double mp) { emit progress(intervals, iteration, mp); });
      if (warm && warm->converged()) {
        const direct::WarmStart start = direct::warmStartFrom(*warm);
        run->limit = direct::findPayloadLimit(problem, options, &start);
      } else {
        run->limit = direct::findPayloadLimit(problem, options);
      }
      if (run->limit.intervals > 0)
        run->trajectory = std::make_shared<const Trajectory>(
            direct::sampleLimitTrajectory(problem, run->limit, kPlotSamples));
    } catch (const std::exception& e) {
      run->error = QString::fromUtf8(e.what());
    }
    LimitRunPtr shared = run;
    const std::lock_guard posting(postGate);
    QMetaObject::invokeMethod(
        this,
        [this, shared] {
          { const std::lock_guard posted(postGate); }
          if (thread_) {
            thread_->wait();
            delete thread_;
            thread_ = nullptr;
          }
          emit finished(shared);
        },
        Qt::QueuedConnection);
  });
  thread_->start();
  return true;
}

}  // namespace payload::widgets
