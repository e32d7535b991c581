// The one front end of every btfcut executable: `TOOL CONFIG.xml [ARG1 ARG2 ...]` (spec App. C).
// Parses the common options (CLI11), sets up logging, loads the config with the arguments as
// markers, runs the tool's body and maps errors to exit codes (0 ok, 1 failure, 2 usage).
#pragma once

#include "btfcut/cli/report.h"
#include "btfcut/config/config.h"

#include <CLI/CLI.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace btf::cli {

struct ToolSpec {
  std::string name;           // executable name, e.g. "preprocessor"; also the default log name
  std::string summary;        // one line for --help
  std::string arguments;      // meaning of ARG1.. for --help, e.g. "IN_DIR OUT.tempBTF"
  std::string configElement;  // the tool's element under <BTFCut>, e.g. "Preprocessor";
                              // empty: the tool takes no config file (e.g. btfinfo)
  bool usesOpenCL = false;    // adds --platform and --device
  // The values of BTFCUT_ARG1.. when they are not the positional arguments themselves (e.g.
  // `compressor merge`, whose config reads the input its shards name); may throw btf::Error.
  std::function<std::vector<std::string>(const std::vector<std::string>&)> markerArguments = nullptr;
};

struct CommonOptions {
  std::string logLevel = "info";
  bool quiet = false;
  std::string logFile;  // default <temp dir>/logs/<tool>.log
  bool noLogFile = false;
  std::string reportPath;
  bool printConfig = false;
  bool noProgress = false;
  std::optional<std::string> platform;  // OpenCL overrides, when usesOpenCL
  std::optional<std::string> device;
};

class RunContext {
 public:
  // The loaded configuration; only when the tool has a configElement.
  const config::Document& Config() const;
  // <BTFCut><configElement>.
  config::Node ToolConfig() const;
  // Positional arguments after CONFIG.xml (also available as BTFCUT_ARG1.. in the config).
  const std::vector<std::string>& Args() const { return args_; }
  const config::Markers& Markers() const { return markers_; }
  const CommonOptions& Options() const { return options_; }
  Report& GetReport() { return report_; }
  // Call once all of the config was read: rejects elements and attributes nobody read (typos),
  // before any long work starts.
  void FinishConfig();

 private:
  friend class Tool;
  std::optional<config::Document> config_;
  config::Node toolConfig_;
  std::vector<std::string> args_;
  config::Markers markers_;
  CommonOptions options_;
  Report report_;
};

class Tool {
 public:
  explicit Tool(ToolSpec spec);
  // Add tool-specific options and flags here before Run().
  CLI::App& App() { return app_; }
  // Returns the process exit code. `body` throws btf::Error (or anything) on failure.
  int Run(int argc, char** argv, const std::function<void(RunContext&)>& body);

 private:
  ToolSpec spec_;
  CLI::App app_;
  CommonOptions options_;
  std::string configPath_;
  std::vector<std::string> args_;
};

}  // namespace btf::cli
