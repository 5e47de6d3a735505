// The house's layout rules, checked on the source tree (engine/README.md, "Includes and
// layers"): every project #include names its file from the project root, the engine's
// folders include only the layers below them, each app includes only its own folder and
// apps/common, only celvk-demo includes the window system, and no source reaches 900 lines.
// Each rule is also run on a scratch tree that breaks it, so the check itself can fail.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace celvk {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxSourceLines = 900;

bool startsWith(const std::string& text, const std::string& prefix) {
  return text.compare(0, prefix.size(), prefix) == 0;
}

bool startsWithAny(const std::string& text, const std::vector<std::string>& prefixes) {
  return std::any_of(prefixes.begin(), prefixes.end(),
                     [&](const std::string& prefix) { return startsWith(text, prefix); });
}

// What a folder's files may include from the project, by include prefix. Folders not named
// here (tests/) may include anything that exists.
struct Layer {
  std::string folder;
  std::vector<std::string> allowed;
};

// core/ and scene/ are the bottom layers: the Vulkan plumbing and the CPU data. render/ and
// io/ both stand on them and not on each other; apps/ stand on the engine, one app never on
// another's files.
const std::vector<Layer>& layers() {
  static const std::vector<Layer> table = {
      {"engine/core/", {"engine/core/", "shaders/shared/"}},
      {"engine/scene/", {"engine/core/", "engine/scene/", "shaders/shared/"}},
      {"engine/render/", {"engine/core/", "engine/scene/", "engine/render/", "shaders/shared/"}},
      {"engine/io/", {"engine/core/", "engine/scene/", "engine/io/", "shaders/shared/"}},
      {"shaders/shared/", {"shaders/shared/"}},
      {"apps/common/", {"engine/", "shaders/shared/", "apps/common/"}},
      {"apps/render/", {"engine/", "shaders/shared/", "apps/common/", "apps/render/"}},
      {"apps/demo/", {"engine/", "shaders/shared/", "apps/common/", "apps/demo/"}},
      {"apps/bench/", {"engine/", "shaders/shared/", "apps/common/", "apps/bench/"}},
      {"apps/load_bench/", {"engine/", "shaders/shared/", "apps/common/", "apps/load_bench/"}},
  };
  return table;
}

// System headers of the window system: only celvk-demo's window and present code owns one.
const std::vector<std::string> kWindowHeaders = {"GLFW/", "X11/", "imgui"};

bool isCppSource(const fs::path& path) {
  const std::string extension = path.extension().string();
  return extension == ".cpp" || extension == ".h";
}

bool isSource(const fs::path& path) {
  static const std::vector<std::string> kExtensions = {".cpp",  ".h",    ".glsl", ".vert",
                                                       ".frag", ".comp", ".sh"};
  return std::find(kExtensions.begin(), kExtensions.end(), path.extension().string()) !=
         kExtensions.end();
}

// An #include line's target and its delimiter ('"' or '<'), or an empty target. A plain
// scan rather than std::regex: the asan suite runs this over every line of the tree.
struct Include {
  std::string target;
  char delimiter = 0;
};

Include parseInclude(const std::string& line) {
  std::size_t at = line.find_first_not_of(" \t");
  if (at == std::string::npos || line[at] != '#') return {};
  at = line.find_first_not_of(" \t", at + 1);
  if (at == std::string::npos || line.compare(at, 7, "include") != 0) return {};
  at = line.find_first_not_of(" \t", at + 7);
  if (at == std::string::npos || (line[at] != '"' && line[at] != '<')) return {};
  const char close = line[at] == '"' ? '"' : '>';
  const std::size_t end = line.find(close, at + 1);
  if (end == std::string::npos) return {};
  return {line.substr(at + 1, end - at - 1), line[at]};
}

// One line per broken rule, "FILE:LINE: problem", over engine/, apps/, tests/ and shaders/
// below `root`, in path order.
std::vector<std::string> houseProblems(const fs::path& root) {
  std::vector<fs::path> files;
  for (const char* top : {"engine", "apps", "tests", "shaders"}) {
    if (!fs::is_directory(root / top)) continue;
    for (const auto& entry : fs::recursive_directory_iterator(root / top))
      if (entry.is_regular_file() && isSource(entry.path())) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());

  std::vector<std::string> problems;
  for (const fs::path& file : files) {
    const std::string name = fs::relative(file, root).generic_string();
    std::ifstream in(file);
    std::string line;
    std::size_t number = 0;
    const Layer* layer = nullptr;
    for (const Layer& candidate : layers())
      if (startsWith(name, candidate.folder)) layer = &candidate;
    const bool windowed = startsWith(name, "apps/demo/") || startsWith(name, "tests/demo/");
    const bool cpp = isCppSource(file);  // GLSL includes beside the stage; scripts have none
    while (std::getline(in, line)) {
      ++number;
      if (!cpp) continue;
      const Include include = parseInclude(line);
      const std::string& target = include.target;
      if (target.empty()) continue;
      const std::string where = name + ":" + std::to_string(number) + ": ";
      if (include.delimiter == '"') {
        if (!fs::is_regular_file(root / target)) {
          problems.push_back(where + "#include \"" + target +
                             "\" does not name a file from the project root");
        } else if (layer && !startsWithAny(target, layer->allowed)) {
          problems.push_back(where + layer->folder + " may not include " + target);
        }
      } else {
        if (!windowed && startsWithAny(target, kWindowHeaders))
          problems.push_back(where + "only apps/demo/ includes the window system (<" + target +
                             ">)");
      }
    }
    if (number >= kMaxSourceLines)
      problems.push_back(name + ": " + std::to_string(number) +
                         " lines; split it by concept (at most " +
                         std::to_string(kMaxSourceLines - 1) + ")");
  }
  return problems;
}

std::string oneLinePerProblem(const std::vector<std::string>& lines) {
  std::ostringstream out;
  for (const std::string& line : lines) out << line << "\n";
  return out.str();
}

TEST(HouseRules, TheSourceTreeKeepsItsIncludePrefixesLayersAndFileSizes) {
  const fs::path root = CELVK_SOURCE_DIR;
  ASSERT_TRUE(fs::is_directory(root / "engine")) << root;
  const std::vector<std::string> problems = houseProblems(root);
  EXPECT_TRUE(problems.empty()) << oneLinePerProblem(problems);
}

// A scratch tree with one file per rule broken, and one that keeps them all.
class HouseRulesScratch : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("celvk-house-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
             "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    write("engine/core/check.h", "#pragma once\n");
    write("engine/scene/mesh.h", "#pragma once\n#include \"engine/core/check.h\"\n");
    write("engine/io/model_file.h", "#pragma once\n#include \"engine/scene/mesh.h\"\n");
    write("apps/common/parse.h", "#pragma once\n#include \"engine/io/model_file.h\"\n");
    write("apps/demo/window.cpp", "#include <GLFW/glfw3.h>\n#include \"apps/common/parse.h\"\n");
  }
  void TearDown() override { fs::remove_all(root_); }
  void write(const std::string& name, const std::string& text) {
    fs::create_directories((root_ / name).parent_path());
    std::ofstream(root_ / name) << text;
  }
  fs::path root_;
};

TEST_F(HouseRulesScratch, ATreeThatKeepsTheRulesHasNoProblems) {
  EXPECT_EQ(houseProblems(root_), std::vector<std::string>{});
}

TEST_F(HouseRulesScratch, EachBrokenRuleIsOneLineNamingTheFileAndLine) {
  // The scene layer reaching up into io/, the way toon lookups once read image files.
  write("engine/scene/toon_lookup.cpp",
        "// reads files\n#include \"engine/scene/mesh.h\"\n#include \"engine/io/model_file.h\"\n");
  // A path relative to the including file's folder, which names no file from the root.
  write("engine/io/gltf_loader.cpp", "#include \"model_file.h\"\n");
  // One app borrowing another's file.
  write("apps/render/main.cpp", "#include \"apps/demo/window.cpp\"\n");
  // The window system outside celvk-demo.
  write("engine/render/present.cpp", "#include <GLFW/glfw3.h>\n");
  write("engine/render/big.cpp", std::string(kMaxSourceLines, '\n'));
  EXPECT_EQ(houseProblems(root_),
            (std::vector<std::string>{
                "apps/render/main.cpp:1: apps/render/ may not include apps/demo/window.cpp",
                "engine/io/gltf_loader.cpp:1: #include \"model_file.h\" does not name a file "
                "from the project root",
                "engine/render/big.cpp: 900 lines; split it by concept (at most 899)",
                "engine/render/present.cpp:1: only apps/demo/ includes the window system "
                "(<GLFW/glfw3.h>)",
                "engine/scene/toon_lookup.cpp:3: engine/scene/ may not include "
                "engine/io/model_file.h",
            }));
}

}  // namespace
}  // namespace celvk
