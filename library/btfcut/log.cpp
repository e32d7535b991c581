// Console + file sinks of the logger. The console gets "level: message" (info is bare) on stderr,
// the file gets timestamped lines; one mutex keeps lines whole across threads.
#include "btfcut/log.h"

#include "btfcut/errors.h"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <mutex>
#include <set>

namespace btf::log {
namespace {

struct State {
  std::mutex mutex;
  Options options;
  std::FILE* file = nullptr;
  std::set<std::string, std::less<>> seenKeys;
  ~State() {
    if (file) std::fclose(file);
  }
};

State& GetState() {
  static State state;
  return state;
}

std::string Timestamp() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
  const auto millis = std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm local{};
  localtime_r(&seconds, &local);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%d %H:%M:%S", &local);
  return fmt::format("{}.{:03d}", buffer, static_cast<int>(millis));
}

}  // namespace

Level ParseLevel(std::string_view name) {
  for (int i = 0; i <= static_cast<int>(Level::kOff); ++i) {
    if (LevelName(static_cast<Level>(i)) == name) return static_cast<Level>(i);
  }
  throw UsageError(fmt::format("unknown log level '{}' (expected trace, debug, info, warn, error or off)", name));
}

std::string_view LevelName(Level level) {
  switch (level) {
    case Level::kTrace:
      return "trace";
    case Level::kDebug:
      return "debug";
    case Level::kInfo:
      return "info";
    case Level::kWarn:
      return "warn";
    case Level::kError:
      return "error";
    case Level::kOff:
      return "off";
  }
  return "?";
}

void Configure(const Options& options) {
  State& state = GetState();
  std::lock_guard lock(state.mutex);
  if (state.file) {
    std::fclose(state.file);
    state.file = nullptr;
  }
  state.options = options;
  if (!options.filePath.empty()) {
    const std::filesystem::path path(options.filePath);
    std::error_code ignored;
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ignored);
    state.file = std::fopen(options.filePath.c_str(), "a");
    if (!state.file) ThrowErrno(options.filePath, "cannot open the log file");
  }
}

void Shutdown() {
  State& state = GetState();
  std::lock_guard lock(state.mutex);
  if (state.file) {
    std::fclose(state.file);
    state.file = nullptr;
  }
  state.options.filePath.clear();
}

const std::string& FilePath() { return GetState().options.filePath; }

bool Enabled(Level level) {
  const Options& o = GetState().options;
  return level >= o.consoleLevel || (GetState().file && level >= o.fileLevel);
}

void Write(Level level, std::string_view message) {
  State& state = GetState();
  std::lock_guard lock(state.mutex);
  if (level >= state.options.consoleLevel && level != Level::kOff) {
    if (level == Level::kInfo) {
      std::fprintf(stderr, "%.*s\n", static_cast<int>(message.size()), message.data());
    } else {
      const std::string_view name = LevelName(level);
      std::fprintf(stderr, "%.*s: %.*s\n", static_cast<int>(name.size()), name.data(), static_cast<int>(message.size()),
                   message.data());
    }
  }
  if (state.file && level >= state.options.fileLevel && level != Level::kOff) {
    const std::string line = fmt::format("{} [{}] {}\n", Timestamp(), LevelName(level), message);
    std::fwrite(line.data(), 1, line.size(), state.file);
    if (level >= Level::kWarn) std::fflush(state.file);
  }
}

bool FirstTime(std::string_view key) {
  State& state = GetState();
  std::lock_guard lock(state.mutex);
  return state.seenKeys.emplace(key).second;
}

}  // namespace btf::log
