// Runs one of our executables from build/bin as a real process and captures its exit code,
// stdout and stderr, so tests check the tools exactly as users run them.
#pragma once

#include <sys/wait.h>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

namespace btf::test {

struct ToolResult {
  int exitCode = -1;
  std::string out;
  std::string err;
};

inline std::string BinDir() {
  const char* dir = std::getenv("BTFCUT_BIN_DIR");
  return dir ? dir : "build/bin";
}

inline std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// `arguments` is passed through the shell: quote paths with spaces yourself.
inline ToolResult RunTool(const std::string& tool, const std::string& arguments, const std::string& scratchDir) {
  const std::string outPath = scratchDir + "/" + tool + ".stdout";
  const std::string errPath = scratchDir + "/" + tool + ".stderr";
  // No log file unless the test asks for one: tests must not litter the shared temp dir.
  const std::string logOption = arguments.find("--log-file") == std::string::npos ? " --no-log-file" : "";
  const std::string command =
      BinDir() + "/" + tool + " " + arguments + logOption + " > '" + outPath + "' 2> '" + errPath + "' < /dev/null";
  const int status = std::system(command.c_str());
  ToolResult result;
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = Slurp(outPath);
  result.err = Slurp(errPath);
  return result;
}

}  // namespace btf::test
