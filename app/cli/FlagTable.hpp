#pragma once

// One verb's command line as a table. Each entry states a flag once: its name, the name of
// its value, its description, and what the verb does with it. parse() reads a command line
// by CLI11 from these entries; help() writes the verb's help from the same entries, so every
// flag the verb reads is in its help. CLI11 stays inside FlagTable.cpp.

#include "app/cli/Commands.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace payload::cli {

class FlagTable {
 public:
  // `usage`: the help's first lines (synopsis, what the verb does), printed as written;
  // `column`: where the descriptions of the help's flag lines start (two spaces after a longer
  // flag).
  FlagTable(std::string verb, std::string usage, int column);
  ~FlagTable();
  FlagTable(const FlagTable&) = delete;
  FlagTable& operator=(const FlagTable&) = delete;

  const std::string& verb() const;

  // NAME, no value: `target` = `value` when given.
  void flag(const std::string& name, const std::string& description, bool& target, bool value = true);
  // NAME VALUE or NAME=VALUE, each time given: `take` gets VALUE and throws UsageError naming
  // NAME when it is bad. NAME as the last argument: "NAME needs MISSING".
  void value(const std::string& name, const std::string& valueName, const std::string& description,
             std::function<void(const std::string&)> take, const std::string& missing = "a value");
  // NAME VALUE: `target` = VALUE.
  void text(const std::string& name, const std::string& valueName, const std::string& description,
            std::string& target);
  // A line of the help among the flag lines, printed as written after two spaces.
  void note(const std::string& line);

  // The one word that is not a flag (PROJECT, URDF): `target`; a second word is "one NOUN only
  // (got 'A' and 'B')".
  void word(std::string& target, const std::string& noun);
  // Every word that is not a flag, in order (merge's files).
  void words(std::vector<std::string>& target);
  // Appended to "unknown option 'X'".
  void unknownOptionSuffix(std::string suffix);

  // Reads `args` (those after the verb), running each entry's action as its flag is read.
  // False when -h or --help was read (nothing after it is), true otherwise. Throws UsageError
  // for an unknown option (the first one), a flag without its value, a bad value, or a word
  // too many.
  bool parse(const Arguments& args);

  // The verb's help: the usage lines, then one line (or more) per entry in table order.
  std::string help() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace payload::cli
