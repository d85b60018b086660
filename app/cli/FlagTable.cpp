#include "app/cli/FlagTable.hpp"

#include "app/cli/CliProject.hpp"

#include <CLI/CLI.hpp>

#include <map>
#include <sstream>
#include <stdexcept>

namespace payload::cli {

namespace {

// Thrown by the -h/--help flag as CLI11 reads it, so nothing after it is read.
struct HelpRequested {};

// Every flag has a description: one the help would leave out is a mistake in the table.
void requireDescription(const std::string& name, const std::string& description) {
  if (description.empty()) throw std::logic_error(name + " has no description in the flag table");
}

// One line (or more) of the help: a flag's label and description, or a note.
struct HelpEntry {
  std::string label;        // "--csv FILE"; empty for a note
  std::string description;  // lines separated by '\n'
};

}  // namespace

struct FlagTable::Impl {
  std::string verb;
  std::string usage;
  int column = 0;
  CLI::App app;
  std::vector<HelpEntry> help;
  std::map<std::string, std::string> missing;  // a flag with a value -> what it needs
  std::function<void(const std::string&)> word;
  std::string unknownSuffix;

  Impl(std::string v, std::string u, int c)
      : verb(std::move(v)), usage(std::move(u)), column(c), app("", verb) {
    app.set_help_flag();  // -h/--help below, read where it stands
    app.allow_extras();   // words and unknown options: remaining(), in order
    app.add_flag_callback("-h,--help",
                          [this] {
                            takeRemaining();  // what stands before --help counts first
                            throw HelpRequested{};
                          })
        ->trigger_on_parse();
  }

  // The words read so far that are not flags, and the unknown options, in the order given.
  void takeRemaining() {
    for (const std::string& w : app.remaining()) {
      if (!w.empty() && w[0] == '-') throw UsageError("unknown option '" + w + "'" + unknownSuffix);
      if (!word) throw UsageError("unexpected argument '" + w + "'");
      word(w);
    }
  }
};

FlagTable::FlagTable(std::string verb, std::string usage, int column)
    : impl_(std::make_unique<Impl>(std::move(verb), std::move(usage), column)) {}

FlagTable::~FlagTable() = default;

const std::string& FlagTable::verb() const { return impl_->verb; }

void FlagTable::flag(const std::string& name, const std::string& description, bool& target, bool value) {
  requireDescription(name, description);
  // CLI11 hands a flag "true", or X for NAME=X: a flag takes no value.
  impl_->app.add_flag(name, description)
      ->each([this, name, &target, value](const std::string& given) {
        if (given != "true")
          throw UsageError("unknown option '" + name + "=" + given + "'" + impl_->unknownSuffix);
        target = value;
      })
      ->trigger_on_parse();
  impl_->help.push_back({name, description});
}

void FlagTable::value(const std::string& name, const std::string& valueName, const std::string& description,
                      std::function<void(const std::string&)> take, const std::string& missing) {
  requireDescription(name, description);
  impl_->app
      .add_option(
          name,
          [take = std::move(take)](const CLI::results_t& results) {
            take(results.empty() ? std::string() : results.back());
            return true;
          },
          description)
      ->type_name(valueName)
      ->trigger_on_parse();
  impl_->help.push_back({name + " " + valueName, description});
  impl_->missing[name] = missing;
}

void FlagTable::text(const std::string& name, const std::string& valueName, const std::string& description,
                     std::string& target) {
  value(name, valueName, description, [&target](const std::string& v) { target = v; });
}

void FlagTable::note(const std::string& line) { impl_->help.push_back({"", line}); }

void FlagTable::word(std::string& target, const std::string& noun) {
  impl_->word = [&target, noun](const std::string& w) {
    if (!target.empty()) throw UsageError("one " + noun + " only (got '" + target + "' and '" + w + "')");
    target = w;
  };
}

void FlagTable::words(std::vector<std::string>& target) {
  impl_->word = [&target](const std::string& w) { target.push_back(w); };
}

void FlagTable::unknownOptionSuffix(std::string suffix) { impl_->unknownSuffix = std::move(suffix); }

bool FlagTable::parse(const Arguments& args) {
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 reads from the back
  try {
    impl_->app.parse(reversed);
  } catch (const HelpRequested&) {
    return false;
  } catch (const CLI::ArgumentMismatch& error) {
    // Values are taken whatever they look like, so only the last argument can lack its value.
    const std::string last = args.empty() ? "" : args.back().substr(0, args.back().find('='));
    const auto it = impl_->missing.find(last);
    if (it == impl_->missing.end()) throw UsageError(error.what());
    throw UsageError(last + " needs " + it->second);
  } catch (const CLI::ParseError& error) {
    throw UsageError(error.what());
  }
  impl_->takeRemaining();
  return true;
}

std::string FlagTable::help() const {
  std::string out = impl_->usage;
  const size_t column = static_cast<size_t>(impl_->column);
  for (const HelpEntry& entry : impl_->help) {
    if (entry.label.empty()) {
      out += "  " + entry.description + "\n";
      continue;
    }
    std::string line = "  " + entry.label;
    // At least two spaces, so a description's first word never reads as the flag's value.
    line += line.size() + 2 <= column ? std::string(column - line.size(), ' ') : std::string(2, ' ');
    std::istringstream lines(entry.description);
    std::string text;
    bool first = true;
    while (std::getline(lines, text)) {
      out += (first ? line : std::string(column, ' ')) + text + "\n";
      first = false;
    }
  }
  return out;
}

}  // namespace payload::cli
