// Common front end of the executables: option parsing, logging set-up, config loading with
// markers, the report file and the mapping of errors to exit codes.
#include "btfcut/cli/tool.h"

#include "btfcut/cli/progress.h"
#include "btfcut/io/atomic_file.h"
#include "btfcut/log.h"
#include "btfcut/util/memory.h"
#include "btfcut/version.h"

#include <chrono>
#include <clocale>
#include <csignal>
#include <cstdio>
#include <filesystem>

namespace btf::cli {

const config::Document& RunContext::Config() const {
  if (!config_) throw InternalError("RunContext::Config() of a tool without a config file");
  return *config_;
}

config::Node RunContext::ToolConfig() const {
  if (!config_) throw InternalError("RunContext::ToolConfig() of a tool without a config file");
  return toolConfig_;
}

void RunContext::FinishConfig() {
  if (config_) config_->Root().CheckAllUsed();
}

Tool::Tool(ToolSpec spec) : spec_(std::move(spec)), app_(spec_.summary, spec_.name) {
  app_.set_version_flag("--version", VersionLine(spec_.name));
  if (!spec_.configElement.empty()) {
    app_.add_option("config", configPath_, "XML configuration (see data/configs/)")->required();
    app_.add_option("args", args_, "arguments filling BTFCUT_ARG1.. in the config: " + spec_.arguments);
    app_.footer(
        "Values in the config may use BTFCUT_DATA_DIR, BTFCUT_TEMP_DIR, BTFCUT_WORKING_DIR,\n"
        "BTFCUT_CONFIG_DIR and BTFCUT_ARG1..n (the arguments after CONFIG).\n"
        "Exit status: 0 success, 1 failure, 2 usage error.");
  } else {
    app_.footer("Exit status: 0 success, 1 failure, 2 usage error.");
  }
  const std::string logging = "Logging";
  app_.add_option("--log-level", options_.logLevel, "console level: trace, debug, info, warn, error, off")
      ->group(logging)
      ->capture_default_str();
  app_.add_flag("-q,--quiet", options_.quiet, "only warnings and errors on the console, no progress bar")
      ->group(logging);
  app_.add_option("--log-file", options_.logFile, "log file (default: BTFCUT_TEMP_DIR/logs/" + spec_.name + ".log)")
      ->group(logging);
  app_.add_flag("--no-log-file", options_.noLogFile, "do not write a log file")->group(logging);
  const std::string output = "Output";
  app_.add_option("--report", options_.reportPath, "write the measured figures as JSON to this file")->group(output);
  app_.add_flag("--no-progress", options_.noProgress, "no progress bar on stderr")->group(output);
  if (!spec_.configElement.empty()) {
    app_.add_flag("--print-config", options_.printConfig,
                  "print the effective configuration (includes and markers resolved) and exit")
        ->group(output);
  }
  if (spec_.usesOpenCL) {
    app_.add_option("--platform", options_.platform, "OpenCL platform: index or name substring")->group("OpenCL");
    app_.add_option("--device", options_.device, "OpenCL device: index or name substring")->group("OpenCL");
  }
}

int Tool::Run(int argc, char** argv, const std::function<void(RunContext&)>& body) {
  std::setlocale(LC_NUMERIC, "C");
  // A file-size limit (ulimit -f, a batch system's quota) must end in a clear error, not a silent
  // SIGXFSZ death: ignored, the write fails with EFBIG and the writer reports it and cleans up.
  std::signal(SIGXFSZ, SIG_IGN);
  try {
    app_.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app_.exit(e);  // prints help/version to stdout, errors to stderr
    return code == 0 ? 0 : 2;
  }

  const auto start = std::chrono::steady_clock::now();
  RunContext context;
  context.options_ = options_;
  context.args_ = args_;
  context.markers_ = config::Markers::FromEnvironment(args_);
  Report& report = context.report_;
  report.Set("tool", spec_.name);
  report.Set("version", std::string(Version()));
  report.Set("revision", std::string(GitRevision()));
  report.Set("args", args_);
  if (!configPath_.empty()) report.Set("config", configPath_);

  int exitCode = 0;
  std::string failure;
  try {
    log::Options logOptions;
    logOptions.consoleLevel = options_.quiet ? log::Level::kWarn : log::ParseLevel(options_.logLevel);
    if (!options_.noLogFile) {
      logOptions.filePath =
          options_.logFile.empty()
              ? (std::filesystem::path(context.markers_.tempDir) / "logs" / (spec_.name + ".log")).string()
              : options_.logFile;
    }
    log::Configure(logOptions);
    Progress::SetEnabled(!options_.quiet && !options_.noProgress);
    log::Debug("{} started; log file {}", VersionLine(spec_.name),
               logOptions.filePath.empty() ? "(none)" : logOptions.filePath);

    if (!spec_.configElement.empty()) {
      if (spec_.markerArguments) context.markers_ = config::Markers::FromEnvironment(spec_.markerArguments(args_));
      context.config_ = config::Document::Load(configPath_, context.markers_);
      if (options_.printConfig) {
        std::fputs(context.config_->EffectiveXml().c_str(), stdout);
        return 0;
      }
      context.toolConfig_ = context.config_->Tool(spec_.configElement);
    }
    body(context);
  } catch (const UsageError& e) {
    failure = e.what();
    log::Error("{}", failure);
    exitCode = 2;
  } catch (const Error& e) {
    failure = e.what();
    log::Error("{}", failure);
    exitCode = 1;
  } catch (const std::exception& e) {
    failure = std::string("unexpected error: ") + e.what();
    log::Error("{}", failure);
    exitCode = 1;
  }

  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report.Set("status", exitCode == 0 ? "ok" : "failed");
  if (exitCode != 0) report.Set("error", failure);
  report.Set("wall_seconds", seconds);
  report.Set("peak_rss_bytes", util::PeakRssBytes());
  if (!options_.reportPath.empty()) {
    try {
      io::WriteFileAtomically(options_.reportPath, report.Json().dump(2) + "\n");
      log::Debug("report written to {}", options_.reportPath);
    } catch (const Error& e) {
      log::Error("cannot write the report: {}", e.what());
      if (exitCode == 0) exitCode = 1;
    }
  }
  log::Shutdown();
  return exitCode;
}

}  // namespace btf::cli
