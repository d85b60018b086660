#include "app/cli/SweepCommand.hpp"

#include "app/cli/CliProject.hpp"
#include "app/cli/FlagTable.hpp"
#include "app/cli/Shard.hpp"
#include "app/cli/VerbRunner.hpp"

#include "app/cli/LimitCommand.hpp"
#include "core/direct/ParameterSweep.hpp"
#include "core/io/AtomicFile.hpp"
#include "core/io/ProjectOptions.hpp"
#include "core/io/ProjectProblem.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace payload::cli {

namespace {

using nlohmann::json;

struct SweepArguments {
  std::string project;
  std::vector<std::string> overrides;
  std::string param;
  std::vector<std::string> values;
  std::vector<std::string> costates;  // empty: the project's own
  std::string csv;
  int threads = 0;  // 0: hardware concurrency
  bool limit = false;
  int intervals = 20;
  bool json = false;
  Shard shard;           // --shard K/N: only the points i with i mod N = K
  bool noTimes = false;  // --no-times: no wall times in the output
  bool directSeed = true;  // --no-direct-seed: the indirect method's own starts only
};

// Splits at top-level commas, so a JSON array value ([30,-90]) stays whole.
std::vector<std::string> splitList(const std::string& text, const char* flag) {
  std::vector<std::string> out;
  std::string item;
  int depth = 0;
  for (char c : text) {
    if (c == '[' || c == '{') ++depth;
    if (c == ']' || c == '}') --depth;
    if (c == ',' && depth == 0) {
      out.push_back(item);
      item.clear();
    } else {
      item += c;
    }
  }
  out.push_back(item);
  for (const auto& v : out)
    if (v.empty()) throw UsageError(std::string(flag) + ": empty entry in '" + text + "'");
  return out;
}

constexpr const char* kUsage =
    "Usage: payload-cli sweep PROJECT --param KEY --values V1,V2,... [--costates paper,exact]\n"
    "                         [--set KEY=VALUE]... [--threads N] [--limit] [--intervals N]\n"
    "                         [--csv FILE] [--json] [--shard K/N] [--no-times] [--no-direct-seed]\n"
    "  mp_max (the paper's search) for each VALUE of project key KEY (a --set path, e.g.\n"
    "  weights.W2, weights.R, task.tf), each formulation; points are independent and run on\n"
    "  --threads threads (default: all cores), with results identical to --threads 1\n";

void declareFlags(FlagTable& table, SweepArguments& a) {
  table.word(a.project, "project file");
  table.text("--param", "KEY", "the project key swept, by its --set path", a.param);
  table.value("--values", "V1,V2,...",
              "its values, in JSON, comma-separated ([..] and {..} values kept whole);\n"
              "every one is checked before any solve",
              [&a](const std::string& v) { a.values = splitList(v, "--values"); });
  table.value("--costates", "paper,exact", "the formulations of every value (default: the project's)",
              [&a](const std::string& v) {
                a.costates = splitList(v, "--costates");
                for (const auto& c : a.costates)
                  if (!parseCostateFormulation(c))
                    throw UsageError("--costates: '" + c + "' is not " + joinNames(kCostateFormulationNames));
              });
  table.value("--set", "KEY=VALUE", "override a project key at every point (as for solve)",
              [&a](const std::string& v) { a.overrides.push_back(v); });
  table.value("--threads", "N", "points at once (default: all cores)",
              [&a](const std::string& v) { a.threads = wholeNumber("--threads", v, 1, 1024); });
  table.flag("--limit", "also the direct limit mp_limit per value (slow; see payload-cli limit)", a.limit);
  table.value("--intervals", "N", "the first mesh of --limit (default 20)",
              [&a](const std::string& v) { a.intervals = wholeNumber("--intervals", v, 2, 5000); });
  table.text("--csv", "FILE", "write the points' CSV (the text output's rows) to FILE", a.csv);
  table.flag("--json", "one JSON object on stdout", a.json);
  table.note("points: value by value, each value's formulations in --costates order (index 0, 1, ...)");
  table.value("--shard", "K/N", "only the points i with i mod N = K, with what payload-cli merge needs",
              [&a](const std::string& v) { a.shard = parseShard(v); });
  table.flag("--no-times", "leave the wall times out (time_s empty or null), for byte-wise comparisons",
             a.noTimes);
  table.flag("--no-direct-seed",
             "failed attempts are not retried from the direct-seeded start (as in\n"
             "payload-cli maxpayload --no-direct-seed)",
             a.directSeed, false);
}

json valueJson(const std::string& text) {
  try {
    return json::parse(text);
  } catch (const std::exception&) {
    return text;
  }
}

int body(const SweepArguments& a) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<std::string> formulations =
      a.costates.empty() ? std::vector<std::string>{""} : a.costates;
  // Load every point first (serially): a bad key or value fails before any solve.
  std::vector<direct::SweepJob> jobs;
  std::vector<std::string> jobValue, jobCostates;
  // Points that load the URDF alike share the first such point's model: what is kept per arm
  // and task (the direct limit from the path, core/direct/PathLimitCache.hpp) then serves every
  // point of a sweep over weights or formulations. The numbers are those of separate loads.
  std::vector<LoadedProject> arms;
  for (const auto& v : a.values) {
    for (size_t f = 0; f < formulations.size(); ++f) {
      std::vector<std::string> overrides = a.overrides;
      if (!formulations[f].empty()) overrides.push_back("solver.costates=\"" + formulations[f] + "\"");
      overrides.push_back(a.param + "=" + v);
      LoadedProject l = loadProjectForCli(a.project, overrides, jobs.empty());
      bool shared = false;
      for (const LoadedProject& arm : arms) {
        if (!sameUrdfLoad(arm.project, l.project)) continue;
        l.problem = problemFromProject(l.project, arm.urdfModel);
        shared = true;
        break;
      }
      if (!shared && arms.size() < 8) arms.push_back(l);
      direct::SweepJob job;
      job.label = a.param + "=" + v;
      job.problem = l.problem;
      job.search = payloadSearchOptionsFrom(l.project.solver);
      job.directSeed = a.directSeed;
      job.limit = a.limit && f == 0;  // the limit does not depend on the formulation
      job.limitOptions.intervals = a.intervals;
      job.limitOptions.timeCap = l.project.solver.search.timeCap;
      jobs.push_back(job);
      jobValue.push_back(v);
      jobCostates.push_back(std::string(toString(l.project.solver.costates)));
    }
  }
  // This run's points: all, or shard K/N's (index mod N = K), in index order.
  std::vector<size_t> mine;
  std::vector<direct::SweepJob> myJobs;
  for (size_t i = 0; i < jobs.size(); ++i) {
    if (!a.shard.owns(static_cast<long long>(i))) continue;
    mine.push_back(i);
    myJobs.push_back(jobs[i]);
  }
  if (a.shard.active)
    std::fprintf(stderr, "shard %s: %zu of the %zu points\n", a.shard.text().c_str(), mine.size(), jobs.size());
  const int threads =
      a.threads > 0 ? a.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::mutex printMutex;
  const auto outcomes = direct::runSweep(myJobs, threads, [&](int k, const direct::SweepOutcome& o) {
    const size_t i = mine[static_cast<size_t>(k)];
    std::lock_guard<std::mutex> lock(printMutex);
    std::fprintf(stderr, "%s (%s): mp_max %.5g kg, %s, %.2f s\n", jobs[i].label.c_str(), jobCostates[i].c_str(),
                 o.mpMax, o.status.c_str(), o.time_s);
  });
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  json points = json::array();
  std::ostringstream csv;
  csv.precision(10);
  csv << "value,costates,mp_max,status,solves,time_s"
      << (a.limit ? ",mp_limit,limit_status,limit_intervals" : "") << "\n";
  bool allFound = true;
  for (size_t k = 0; k < mine.size(); ++k) {
    const size_t i = mine[k];
    const auto& o = outcomes[k];
    allFound = allFound && o.found && o.status == "found";
    json p = {{"value", valueJson(jobValue[i])},
              {"costates", jobCostates[i]},
              {"mp_max", o.found ? json(o.mpMax) : json(nullptr)},
              {"status", o.status},
              {"solves", o.solves},
              {"time_s", a.noTimes ? json(nullptr) : json(o.time_s)}};
    if (a.shard.active) p["index"] = i;
    csv << '"' << jobValue[i] << "\"," << jobCostates[i] << ',' << (o.found ? std::to_string(o.mpMax) : "")
        << ',' << o.status << ',' << o.solves << ',';
    if (!a.noTimes) csv << o.time_s;
    if (a.limit) {
      if (o.hasLimit) {
        p["mp_limit"] = o.limit.intervals > 0 ? json(o.limit.mpLimit) : json(nullptr);
        p["limit_status"] = o.limit.status;
        p["limit_intervals"] = o.limit.intervals;
        csv << ',' << (o.limit.intervals > 0 ? std::to_string(o.limit.mpLimit) : "") << ',' << o.limit.status
            << ',' << o.limit.intervals;
      } else {
        csv << ",,,";
      }
    }
    csv << "\n";
    points.push_back(p);
  }
  // What payload-cli merge checks the parts of one sweep against: the project with the common
  // --set overrides, the swept key and values, the formulations (as resolved), the limit's mesh.
  json study;
  if (a.shard.active) {
    json values = json::array(), costates = json::array();
    for (const auto& v : a.values) values.push_back(v);
    for (size_t f = 0; f < formulations.size(); ++f) costates.push_back(jobCostates[f]);
    study = {{"verb", "sweep"},
             {"project", projectDigest(loadProjectForCli(a.project, a.overrides, false))},
             {"param", a.param},
             {"values", values},
             {"costates", costates},
             {"limit", a.limit},
             {"intervals", a.intervals},
             {"points", jobs.size()}};
  }
  const std::string trailer = a.shard.active ? shardTrailer(a.shard, study) : "";
  if (!a.csv.empty()) {
    writeFileAtomically(a.csv, csv.str() + trailer);
    std::fprintf(stderr, "wrote %s (%zu points)\n", a.csv.c_str(), mine.size());
  }
  if (a.json) {
    json j = {{"param", a.param}, {"points", points}};
    if (!a.noTimes) {
      j["threads"] = threads;
      j["time_s"] = wall;
    }
    if (a.shard.active) {
      j["shard"] = a.shard.json();
      j["study"] = study;
    }
    std::printf("%s\n", j.dump().c_str());
  } else {
    std::printf("%s%s", csv.str().c_str(), trailer.c_str());
    if (a.noTimes)
      std::printf("# %zu points\n", mine.size());
    else
      std::printf("# %zu points on %d threads in %.3f s\n", mine.size(), threads, wall);
  }
  return allFound ? 0 : 1;
}

}  // namespace

int runSweepCommand(const Arguments& args) {
  SweepArguments a;
  FlagTable table("sweep", kUsage, 15);
  declareFlags(table, a);
  return runVerb(table, args, [&] {
    if (a.project.empty() || a.param.empty() || a.values.empty())
      throw UsageError("usage: payload-cli sweep PROJECT --param KEY --values V1,V2,... (see --help)");
    return body(a);
  });
}

}  // namespace payload::cli
