// The apps' command lines as tables: one entry per flag with its value name, help, default
// and what it does to the options. Parsing and --help come from the same table, so they
// cannot disagree, and an app can take another app's entries (celvk-demo takes most of
// celvk-render's) without repeating them.
#pragma once

#include <functional>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "apps/common/usage_error.h"

namespace celvk {

template <typename Options>
struct FlagSpec {
  std::string name;       // "--levels"
  std::string valueName;  // "M"; empty for a switch
  std::string help;
  std::function<std::string(const Options&)> defaultValue;  // empty string: none shown
  std::function<void(Options&, const std::string& flag, const std::string& value)> apply;
};

// Applies `arguments` (without the program name) to `options`, in order. "--flag=value"
// and "--flag value" are both accepted; "-h" is "--help". Returns the flags present.
// Throws UsageError naming the flag; `unexpectedHint` ends the error for a stray argument.
template <typename Options>
std::set<std::string> applyFlags(const std::vector<FlagSpec<Options>>& table,
                                 const std::vector<std::string>& arguments, Options& options,
                                 const std::string& unexpectedHint = "see --help") {
  std::set<std::string> given;
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    std::string name = arguments[i];
    std::optional<std::string> inlineValue;
    if (const std::size_t equals = name.find('=');
        name.rfind("--", 0) == 0 && equals != std::string::npos) {
      inlineValue = name.substr(equals + 1);
      name = name.substr(0, equals);
    }
    if (name == "-h") name = "--help";
    const FlagSpec<Options>* flag = nullptr;
    for (const FlagSpec<Options>& candidate : table)
      if (name == candidate.name) flag = &candidate;
    if (!flag) {
      if (name.rfind("-", 0) == 0) throw UsageError(name + ": unknown flag (see --help)");
      throw UsageError("'" + name + "': unexpected argument (" + unexpectedHint + ")");
    }
    std::string value;
    if (!flag->valueName.empty()) {
      if (inlineValue) {
        value = *inlineValue;
      } else {
        if (i + 1 >= arguments.size())
          throw UsageError(name + ": missing value " + flag->valueName);
        value = arguments[++i];
      }
    } else if (inlineValue) {
      throw UsageError(name + ": takes no value");
    }
    flag->apply(options, name, value);
    given.insert(name);
  }
  return given;
}

// One line per flag: "  --name VALUE    help (default X)".
template <typename Options>
std::string flagHelp(const std::vector<FlagSpec<Options>>& table, const Options& defaults) {
  std::ostringstream text;
  for (const FlagSpec<Options>& flag : table) {
    const std::string left = flag.name + (flag.valueName.empty() ? "" : " " + flag.valueName);
    text << "  " << left << std::string(left.size() < 28 ? 28 - left.size() : 1, ' ') << flag.help;
    const std::string value = flag.defaultValue ? flag.defaultValue(defaults) : std::string();
    if (!value.empty()) text << " (default " << value << ")";
    text << "\n";
  }
  return text.str();
}

}  // namespace celvk
