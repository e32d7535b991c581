// The one logger of btfcut: leveled messages to the console (stderr) and to a log file.
// Configured once per tool from --log-level / --quiet / --log-file; thread-safe.
#pragma once

#include <fmt/format.h>

#include <string>
#include <string_view>

namespace btf::log {

enum class Level { kTrace = 0, kDebug, kInfo, kWarn, kError, kOff };

// Parses "trace", "debug", "info", "warn", "error", "off"; throws UsageError otherwise.
Level ParseLevel(std::string_view name);
std::string_view LevelName(Level level);

struct Options {
  Level consoleLevel = Level::kInfo;
  Level fileLevel = Level::kDebug;
  std::string filePath;  // empty: no log file
};

// (Re)configures the sinks. Opening the log file can throw IoError.
void Configure(const Options& options);
// Flushes and closes the log file (also done at exit).
void Shutdown();
// The path of the current log file, empty when none.
const std::string& FilePath();
// True when a message of this level would reach any sink (avoid formatting costs otherwise).
bool Enabled(Level level);

void Write(Level level, std::string_view message);

// Messages of one kind that may repeat many times are logged only the first time: returns true
// the first time `key` is seen in this process.
bool FirstTime(std::string_view key);

template <typename... Args>
void Trace(fmt::format_string<Args...> format, Args&&... args) {
  if (Enabled(Level::kTrace)) Write(Level::kTrace, fmt::format(format, std::forward<Args>(args)...));
}
template <typename... Args>
void Debug(fmt::format_string<Args...> format, Args&&... args) {
  if (Enabled(Level::kDebug)) Write(Level::kDebug, fmt::format(format, std::forward<Args>(args)...));
}
template <typename... Args>
void Info(fmt::format_string<Args...> format, Args&&... args) {
  if (Enabled(Level::kInfo)) Write(Level::kInfo, fmt::format(format, std::forward<Args>(args)...));
}
template <typename... Args>
void Warn(fmt::format_string<Args...> format, Args&&... args) {
  if (Enabled(Level::kWarn)) Write(Level::kWarn, fmt::format(format, std::forward<Args>(args)...));
}
template <typename... Args>
void Error(fmt::format_string<Args...> format, Args&&... args) {
  if (Enabled(Level::kError)) Write(Level::kError, fmt::format(format, std::forward<Args>(args)...));
}

}  // namespace btf::log
