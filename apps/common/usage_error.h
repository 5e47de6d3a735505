// The apps' one error type for the command line: a bad flag or value, exit code 2.
#pragma once

#include <stdexcept>
#include <string>

namespace celvk {

// A bad flag or value; what() is one line naming the flag. The app exits with code 2.
// Control characters in quoted user values are escaped so the message stays one line.
class UsageError : public std::runtime_error {
 public:
  explicit UsageError(const std::string& message) : std::runtime_error(oneLine(message)) {}

 private:
  static std::string oneLine(const std::string& message) {
    std::string line;
    for (char c : message) {
      if (c == '\n')
        line += "\\n";
      else if (static_cast<unsigned char>(c) < 0x20)
        line += '?';
      else
        line += c;
    }
    return line;
  }
};

}  // namespace celvk
