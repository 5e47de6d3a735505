// std::system with redirected output; the shell gives the tests quoting and environment.
#include "tests/support/run_program.h"

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace celvk::test {

std::string slurp(const std::filesystem::path& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

ProcessResult runProgram(const std::string& executable, const std::string& arguments,
                         const std::string& environment,
                         const std::filesystem::path& capturePrefix) {
  const std::filesystem::path out = capturePrefix.string() + ".stdout";
  const std::filesystem::path err = capturePrefix.string() + ".stderr";
  const std::string command = environment + " '" + executable + "' " + arguments + " >'" +
                              out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(command.c_str());
  ProcessResult result;
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = slurp(out);
  result.err = slurp(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return result;
}

}  // namespace celvk::test
