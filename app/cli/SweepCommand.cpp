#include "app/cli/SweepCommand.hpp"

#include "app/cli/CliProject.hpp"
#include "app/cli/Shard.hpp"

#include "app/cli/LimitCommand.hpp"
#include "core/direct/ParameterSweep.hpp"
#include "core/io/AtomicFile.hpp"
#include "core/io/ProjectOptions.hpp"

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

SweepArguments parse(const Arguments& args) {
  SweepArguments out;
  for (size_t k = 0; k < args.size(); ++k) {
    const std::string& a = args[k];
    auto value = [&](const char* flag) -> std::string {
      if (k + 1 >= args.size()) throw UsageError(std::string(flag) + " needs a value");
      return args[++k];
    };
    if (a == "--set")
      out.overrides.push_back(value("--set"));
    else if (a.rfind("--set=", 0) == 0)
      out.overrides.push_back(a.substr(6));
    else if (a == "--param")
      out.param = value("--param");
    else if (a == "--values")
      out.values = splitList(value("--values"), "--values");
    else if (a == "--costates") {
      out.costates = splitList(value("--costates"), "--costates");
      for (const auto& c : out.costates)
        if (!parseCostateFormulation(c))
          throw UsageError("--costates: '" + c + "' is not " + joinNames(kCostateFormulationNames));
    } else if (a == "--csv")
      out.csv = value("--csv");
    else if (a == "--json")
      out.json = true;
    else if (a == "--limit")
      out.limit = true;
    else if (a == "--threads")
      out.threads = wholeNumber("--threads", value("--threads"), 1, 1024);
    else if (a == "--intervals")
      out.intervals = wholeNumber("--intervals", value("--intervals"), 2, 5000);
    else if (a == "--shard")
      out.shard = parseShard(value("--shard"));
    else if (a == "--no-times")
      out.noTimes = true;
    else if (a == "--no-direct-seed")
      out.directSeed = false;
    else if (a == "-h" || a == "--help") {
      std::printf(
          "Usage: payload-cli sweep PROJECT --param KEY --values V1,V2,... [--costates paper,exact]\n"
          "                         [--set KEY=VALUE]... [--threads N] [--limit] [--intervals N]\n"
          "                         [--csv FILE] [--json] [--shard K/N] [--no-times] [--no-direct-seed]\n"
          "  mp_max (the paper's search) for each VALUE of project key KEY (a --set path, e.g.\n"
          "  weights.W2, weights.R, task.tf), each formulation; points are independent and run on\n"
          "  --threads threads (default: all cores), with results identical to --threads 1\n"
          "  --limit  also the direct limit mp_limit per value (slow; see payload-cli limit)\n"
          "  points: value by value, each value's formulations in --costates order (index 0, 1, ...)\n"
          "  --shard K/N  only the points i with i mod N = K, with what payload-cli merge needs\n"
          "  --no-times   leave the wall times out (time_s empty or null), for byte-wise comparisons\n"
          "  --no-direct-seed  failed attempts are not retried from the direct-seeded start (as in\n"
          "               payload-cli maxpayload --no-direct-seed)\n");
      throw UsageError("");
    } else if (!a.empty() && a[0] == '-')
      throw UsageError("unknown option '" + a + "'");
    else if (out.project.empty())
      out.project = a;
    else
      throw UsageError("one project file only (got '" + out.project + "' and '" + a + "')");
  }
  if (out.project.empty() || out.param.empty() || out.values.empty())
    throw UsageError("usage: payload-cli sweep PROJECT --param KEY --values V1,V2,... (see --help)");
  return out;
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
  for (const auto& v : a.values) {
    for (size_t f = 0; f < formulations.size(); ++f) {
      std::vector<std::string> overrides = a.overrides;
      if (!formulations[f].empty()) overrides.push_back("solver.costates=\"" + formulations[f] + "\"");
      overrides.push_back(a.param + "=" + v);
      const LoadedProject l = loadProjectForCli(a.project, overrides, jobs.empty());
      direct::SweepJob job;
      job.label = a.param + "=" + v;
      job.problem = l.problem;
      job.search = payloadSearchOptionsFrom(l.project.solver);
      job.directSeed = a.directSeed;
      job.limit = a.limit && f == 0;  // the limit does not depend on the formulation
      job.limitOptions.intervals = a.intervals;
      job.limitOptions.timeCap = l.project.solver.searchTimeCap;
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
  try {
    a = parse(args);
  } catch (const UsageError& error) {
    if (error.what()[0] == '\0') return 0;
    std::fprintf(stderr, "payload-cli sweep: %s\n", error.what());
    return 2;
  }
  try {
    return body(a);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "payload-cli sweep: %s\n", error.what());
    return 2;
  }
}

}  // namespace payload::cli
