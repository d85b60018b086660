// The fuzz corpora (tests/fuzz/corpus/<target>/) and the saved fuzz findings
// (tests/fuzz/regressions/<target>/) through the fuzz entries, in the normal build: no
// Finding, no crash; the seeds known to be good are accepted and the known-bad refused.
#include "tests/fuzz/FuzzEntries.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
const fs::path kFuzz = fs::path(PAYLOAD_SOURCE_DIR) / "tests" / "fuzz";

std::string readAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Files of corpus/<target> and regressions/<target>, sorted; with their outcome.
std::vector<std::pair<std::string, bool>> runAll(const std::string& target,
                                                 const std::function<bool(std::string_view)>& entry) {
  std::vector<fs::path> files;
  for (const char* folder : {"corpus", "regressions"}) {
    const fs::path dir = kFuzz / folder / target;
    if (!fs::is_directory(dir)) continue;
    for (const auto& item : fs::directory_iterator(dir))
      if (item.is_regular_file()) files.push_back(item.path());
  }
  std::sort(files.begin(), files.end());
  std::vector<std::pair<std::string, bool>> outcomes;
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    bool accepted = false;
    EXPECT_NO_THROW(accepted = entry(readAll(file)));
    outcomes.emplace_back(file.filename().string(), accepted);
  }
  return outcomes;
}

void expectOutcomes(const std::vector<std::pair<std::string, bool>>& outcomes,
                    const std::set<std::string>& good, const std::set<std::string>& bad) {
  std::size_t seen = 0;
  for (const auto& [name, accepted] : outcomes) {
    if (good.count(name)) {
      EXPECT_TRUE(accepted) << name << " should load";
      ++seen;
    }
    if (bad.count(name)) {
      EXPECT_FALSE(accepted) << name << " should be refused";
      ++seen;
    }
  }
  EXPECT_EQ(seen, good.size() + bad.size()) << "a named seed file is missing from the corpus";
}

TEST(FuzzCorpus, UrdfThroughTheLoader) {
  const auto outcomes = runAll("urdf", payload::fuzz::urdfOne);
  EXPECT_GE(outcomes.size(), 15u);
  expectOutcomes(outcomes, {"twolink.urdf", "threelink.urdf", "puma560.urdf", "visual_arm.urdf"},
                 {"mimic.urdf", "nan_mass.urdf", "not_xml.urdf", "planar.urdf", "zero_axis.urdf"});
}

TEST(FuzzCorpus, ProjectsWithOverridesThroughTheParser) {
  const auto outcomes = runAll("project", payload::fuzz::projectOne);
  EXPECT_GE(outcomes.size(), 5u);
  expectOutcomes(outcomes, {"twolink.json", "twolink_set.json", "threelink_set.json", "full_matrix.json"},
                 {"bad_set.json"});
}

TEST(FuzzCorpus, MeshesThroughTheMeshReader) {
  const auto outcomes = runAll("mesh", payload::fuzz::meshOne);
  EXPECT_GE(outcomes.size(), 5u);
  expectOutcomes(outcomes,
                 {"tetra.stl.txt", "tetra_binary.stl.txt", "link.stl.txt", "base.obj.txt", "tetra.dae.txt"},
                 {"garbage.stl.txt"});
}

}  // namespace
