#include "app/cli/MergeCommand.hpp"

#include "app/cli/CliProject.hpp"
#include "app/cli/FlagTable.hpp"
#include "app/cli/Shard.hpp"
#include "app/cli/VerbRunner.hpp"
#include "core/io/AtomicFile.hpp"
#include "core/base/InputLimits.hpp"
#include "core/ocp/PayloadMap.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace payload::cli {

namespace {

using nlohmann::json;

constexpr std::uintmax_t kMaxPartBytes = 1024ull * 1024ull * 1024ull;  // bytes (1 GiB), one part file
constexpr size_t kListedCells = 10;  // missing cells named in the message, the rest counted

// A refused merge: the message, exit 2.
class MergeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Item {
  long long index = 0;
  std::string row;    // CSV: the row as written
  json value;         // JSON: the cell or point object (a sweep point without its "index")
  std::string where;  // "FILE line L" / "FILE"
};

struct Part {
  std::string path;
  Shard shard;
  json study;
  std::string verb;     // "map" or "sweep"
  std::string header;   // CSV
  long long total = 0;  // cells or points of the study
  std::vector<Item> items;
};

std::string readWhole(const std::string& path) {
  if (const std::string why = fileSizeProblem(path, kMaxPartBytes, "part file"); !why.empty())
    throw MergeError(why);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MergeError(path + ": cannot be read");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const char* unit(const std::string& verb) { return verb == "map" ? "cell" : "point"; }

// The study's verb and size, checked: "map" with "cells", "sweep" with "points".
void readStudy(Part& p) {
  const json& s = p.study;
  if (!s.is_object() || !s.contains("verb") || !s["verb"].is_string())
    throw MergeError(p.path + ": its study has no verb");
  p.verb = s["verb"].get<std::string>();
  const char* count = p.verb == "map" ? "cells" : p.verb == "sweep" ? "points" : nullptr;
  if (!count) throw MergeError(p.path + ": study of verb '" + p.verb + "', not map or sweep");
  if (!s.contains(count) || !s[count].is_number_unsigned())
    throw MergeError(p.path + ": its study has no count of " + count);
  p.total = s[count].get<long long>();
}

void checkOwned(const Part& p, const Item& item) {
  if (item.index < 0 || item.index >= p.total)
    throw MergeError(item.where + ": " + unit(p.verb) + " " + std::to_string(item.index) +
                     " is not one of the " + std::to_string(p.total) + " of the study");
  if (!p.shard.owns(item.index))
    throw MergeError(item.where + ": " + unit(p.verb) + " " + std::to_string(item.index) + " is not shard " +
                     p.shard.text() + "'s (its " + unit(p.verb) + "s have index mod " +
                     std::to_string(p.shard.count) + " = " + std::to_string(p.shard.index) + ")");
}

Shard shardOf(const std::string& where, const json& s) {
  if (!s.is_object() || !s.contains("index") || !s.contains("count") || !s["index"].is_number_integer() ||
      !s["count"].is_number_integer())
    throw MergeError(where + ": \"shard\" needs integer index and count");
  try {
    return parseShard(std::to_string(s["index"].get<long long>()) + "/" +
                      std::to_string(s["count"].get<long long>()));
  } catch (const UsageError&) {
    throw MergeError(where + ": shard " + s.dump() + " is not K/N with 0 <= K < N");
  }
}

Part readJsonPart(const std::string& path) {
  Part p;
  p.path = path;
  json j;
  try {
    j = json::parse(readWhole(path));
  } catch (const json::parse_error&) {
    throw MergeError(path + ": not JSON (merge --json takes the --json outputs of map or sweep --shard K/N)");
  }
  if (!j.is_object() || !j.contains("shard") || !j.contains("study"))
    throw MergeError(path + ": no \"shard\" and \"study\" (not the output of map or sweep --shard K/N)");
  p.shard = shardOf(path, j["shard"]);
  p.study = j["study"];
  readStudy(p);
  const char* list = p.verb == "map" ? "cells" : "points";
  const char* key = p.verb == "map" ? "cell" : "index";
  if (!j.contains(list) || !j[list].is_array()) throw MergeError(path + ": no \"" + list + "\" array");
  size_t k = 0;
  for (json& v : j[list]) {
    Item item;
    item.where = path + " (" + list + "[" + std::to_string(k++) + "])";
    if (!v.is_object() || !v.contains(key) || !v[key].is_number_integer())
      throw MergeError(item.where + ": no integer \"" + key + "\"");
    item.index = v[key].get<long long>();
    if (p.verb == "sweep") v.erase("index");  // not in the unsharded output
    item.value = std::move(v);
    checkOwned(p, item);
    p.items.push_back(std::move(item));
  }
  return p;
}

Part readCsvPart(const std::string& path) {
  Part p;
  p.path = path;
  const std::string text = readWhole(path);
  if (!text.empty() && text[0] == '{')
    throw MergeError(path + ": a JSON output; merge JSON parts with payload-cli merge --json PART...");
  std::vector<Item> rows;
  bool haveShard = false, haveStudy = false;
  size_t begin = 0;
  int line = 0;
  while (begin < text.size()) {  // one pass over the lines
    size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    std::string s = text.substr(begin, end - begin);
    begin = end + 1;
    ++line;
    if (!s.empty() && s.back() == '\r') s.pop_back();
    const std::string where = path + " line " + std::to_string(line);
    if (line == 1) {
      p.header = s;
      continue;
    }
    if (s.empty()) continue;
    if (s.rfind("# shard ", 0) == 0) {
      try {
        p.shard = parseShard(s.substr(8));
      } catch (const UsageError&) {
        throw MergeError(where + ": '" + s + "' is not '# shard K/N' with 0 <= K < N");
      }
      haveShard = true;
    } else if (s.rfind("# study ", 0) == 0) {
      try {
        p.study = json::parse(s.substr(8));
      } catch (const json::parse_error&) {
        throw MergeError(where + ": the study is not JSON");
      }
      haveStudy = true;
    } else if (s[0] != '#') {
      Item item;
      item.row = s;
      item.where = where;
      rows.push_back(std::move(item));
    }
  }
  if (!haveShard || !haveStudy)
    throw MergeError(path +
                     ": no '# shard K/N' and '# study' lines (not the CSV of map or sweep --shard K/N)");
  readStudy(p);
  if (p.verb == "map") {
    const std::string expected = joinCsv(mapCsvColumns(p.study.value("limit", false)));
    if (p.header != expected)
      throw MergeError(path + " line 1: the header is not the map's (" + expected + ")");
    for (Item& item : rows) {
      const std::string first = item.row.substr(0, item.row.find(','));
      if (first.empty() || first.size() > 12 || first.find_first_not_of("0123456789") != std::string::npos)
        throw MergeError(item.where + ": '" + first + "' is not a cell index");
      item.index = std::stoll(first);
      checkOwned(p, item);
    }
  } else {
    // A sweep's rows carry no index: they are shard K's points K, K + N, ... in order, each
    // row starting with its point's "value",costates (value = values[i / F], F formulations).
    if (p.header.rfind("value,costates,", 0) != 0)
      throw MergeError(path + " line 1: the header is not the sweep's (value,costates,...)");
    const json& values = p.study["values"];
    const json& costates = p.study["costates"];
    if (!values.is_array() || !costates.is_array() || costates.empty() ||
        static_cast<long long>(values.size() * costates.size()) != p.total)
      throw MergeError(path + ": its study's values and costates do not make its points");
    long long mine = 0;
    for (long long i = p.shard.index; i < p.total; i += p.shard.count) ++mine;
    if (static_cast<long long>(rows.size()) != mine)
      throw MergeError(path + ": " + std::to_string(rows.size()) + " rows, but shard " + p.shard.text() +
                       " of this " + std::to_string(p.total) + "-point sweep has " + std::to_string(mine) +
                       " points (a row missing or repeated)");
    long long i = p.shard.index;
    for (Item& item : rows) {
      const size_t f = costates.size();
      const json& value = values[static_cast<size_t>(i) / f];
      const json& formulation = costates[static_cast<size_t>(i) % f];
      if (!value.is_string() || !formulation.is_string())
        throw MergeError(path + ": its study's values and costates are not texts");
      std::string start(1, '"');
      start += value.get<std::string>();
      start += "\",";
      start += formulation.get<std::string>();
      start += ',';
      if (item.row.rfind(start, 0) != 0)
        throw MergeError(item.where + ": point " + std::to_string(i) + " of the sweep starts " + start +
                         " (a row out of place or repeated)");
      item.index = i;
      i += p.shard.count;
    }
  }
  p.items = std::move(rows);
  return p;
}

// The first top-level key on which two studies differ (for the message).
std::string firstDifference(const json& a, const json& b) {
  if (a.value("verb", "") != b.value("verb", "")) return "verb";
  for (auto it = a.begin(); it != a.end(); ++it)
    if (!b.contains(it.key()) || b[it.key()] != it.value()) return it.key();
  for (auto it = b.begin(); it != b.end(); ++it)
    if (!a.contains(it.key())) return it.key();
  return "?";
}

std::string listIndices(const std::vector<long long>& cells) {
  std::string s;
  for (size_t k = 0; k < cells.size() && k < kListedCells; ++k)
    s += (k ? ", " : "") + std::to_string(cells[k]);
  if (cells.size() > kListedCells) s += ", ... (" + std::to_string(cells.size()) + " in all)";
  return s;
}

int body(const std::string& out, bool asJson, const std::vector<std::string>& paths) {
  std::vector<Part> parts;
  for (const auto& path : paths) parts.push_back(asJson ? readJsonPart(path) : readCsvPart(path));
  const Part& first = parts.front();
  for (const Part& p : parts) {
    if (p.study != first.study)
      throw MergeError(p.path + " is a part of another study than " + first.path + " (its \"" +
                       firstDifference(first.study, p.study) + "\" differs)");
    if (p.shard.count != first.shard.count)
      throw MergeError(p.path + " is shard " + p.shard.text() + ", " + first.path + " shard " +
                       first.shard.text() + ": the parts are not cut into the same number of shards");
    if (p.header != first.header)
      throw MergeError(p.path + " line 1: another header than " + first.path + "'s");
  }
  // Each cell once.
  std::map<long long, const Item*> byIndex;
  std::vector<char> shardGiven(static_cast<size_t>(first.shard.count), 0);
  std::vector<const Part*> partOfShard(static_cast<size_t>(first.shard.count), nullptr);
  for (const Part& p : parts) {
    const Part*& earlier = partOfShard[static_cast<size_t>(p.shard.index)];
    if (earlier)
      throw MergeError(earlier->path + " and " + p.path + " are both shard " + p.shard.text() +
                       " (one part per shard)");
    earlier = &p;
  }
  for (const Part& p : parts) {
    shardGiven[static_cast<size_t>(p.shard.index)] = 1;
    for (const Item& item : p.items) {
      const auto [it, added] = byIndex.emplace(item.index, &item);
      if (!added)
        throw MergeError(std::string(unit(first.verb)) + " " + std::to_string(item.index) +
                         " is given twice: " + it->second->where + " and " + item.where);
    }
  }
  // None missing: whole shards without a part, and cells a given part lacks (a stopped run).
  std::map<int, std::vector<long long>> missing;  // by shard
  for (long long i = 0; i < first.total; ++i)
    if (!byIndex.count(i)) missing[static_cast<int>(i % first.shard.count)].push_back(i);
  if (!missing.empty()) {
    std::string absent, incomplete;
    for (const auto& [k, cells] : missing) {
      const std::string shard = std::to_string(k) + "/" + std::to_string(first.shard.count);
      if (!shardGiven[static_cast<size_t>(k)])
        absent += (absent.empty() ? "" : ", ") + shard;
      else
        incomplete += std::string(incomplete.empty() ? "" : "; ") + "shard " + shard + " lacks " +
                      unit(first.verb) + (cells.size() > 1 ? "s " : " ") + listIndices(cells);
    }
    std::string why = "the parts do not cover the " + std::string(first.verb) + " (" +
                      std::to_string(first.total) + " " + unit(first.verb) + "s):";
    if (!absent.empty()) why += " no part of shard " + absent + (incomplete.empty() ? "" : ";");
    if (!incomplete.empty()) why += " " + incomplete + " (resume that shard with --resume)";
    throw MergeError(why);
  }

  if (asJson) {
    json list = json::array();
    for (const auto& [i, item] : byIndex) list.push_back(item->value);
    // The unsharded output's keys, less the run's own (threads, time_s: as with --no-times).
    json j = first.verb == "map" ? json{{"grid", first.study["grid"]}, {"complete", true}, {"cells", list}}
                                 : json{{"param", first.study["param"]}, {"points", list}};
    std::printf("%s\n", j.dump().c_str());
  } else {
    std::string csv = first.header + "\n";
    for (const auto& [i, item] : byIndex) csv += item->row + "\n";
    writeFileAtomically(out, csv);
  }
  std::fprintf(stderr, "merged %zu parts of a %lld-%s %s (%d shards)%s\n", parts.size(), first.total,
               unit(first.verb), first.verb.c_str(), first.shard.count,
               asJson ? "" : (" into " + out).c_str());
  return 0;
}

constexpr const char* kUsage =
    "Usage: payload-cli merge OUT.csv PART.csv...\n"
    "       payload-cli merge --json PART.json...\n"
    "  Joins the outputs of map or sweep --shard K/N (K = 0..N-1) into the unsharded run's\n"
    "  output: OUT.csv (written atomically) from their --csv files, or the JSON (stdout) from\n"
    "  their --json outputs. Refuses (exit 2) parts of different studies, a cell given twice\n"
    "  and missing shards or cells, naming them.\n";

// OUT.csv and the parts' files, checked before any part is read.
int mergeFiles(bool asJson, std::vector<std::string> positional) {
  std::string out;
  if (!asJson) {
    if (positional.empty()) throw UsageError("usage: payload-cli merge OUT.csv PART.csv... (see --help)");
    out = positional.front();
    positional.erase(positional.begin());
    std::ifstream existing(out, std::ios::binary);
    std::string line;
    while (existing && std::getline(existing, line))
      if (line.rfind("# shard ", 0) == 0)
        throw UsageError(out +
                         " is a shard's output, not overwritten: give the merged file first "
                         "(payload-cli merge OUT.csv PART.csv...)");
  }
  if (positional.empty())
    throw UsageError(asJson ? "usage: payload-cli merge --json PART.json... (see --help)"
                            : "no parts to merge after " + out + " (payload-cli merge OUT.csv PART.csv...)");
  return body(out, asJson, positional);
}

}  // namespace

int runMergeCommand(const Arguments& args) {
  bool asJson = false;
  std::vector<std::string> files;
  FlagTable table("merge", kUsage, 15);
  table.words(files);
  table.flag("--json", "the parts are --json outputs; the merged JSON goes to stdout", asJson);
  return runVerb(table, args, [&] { return mergeFiles(asJson, files); });
}

}  // namespace payload::cli
