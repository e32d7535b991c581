// A progress bar on stderr with rate and ETA for long work. On a terminal it redraws one line;
// otherwise (logs, CI) it prints a line every few seconds. Thread-safe Advance().
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace btf::cli {

class Progress {
 public:
  Progress(std::string label, std::uint64_t total, std::string unit = "items");
  ~Progress();  // finishes the bar
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void Advance(std::uint64_t count = 1);
  void Finish();
  std::uint64_t Done() const { return done_.load(); }
  double ElapsedSeconds() const;

  // Off with --quiet / --no-progress; tools set it once.
  static void SetEnabled(bool enabled);

 private:
  void Draw(bool final);
  std::string label_;
  std::string unit_;
  std::uint64_t total_;
  std::atomic<std::uint64_t> done_{0};
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point lastDraw_;
  std::mutex mutex_;
  bool finished_ = false;
  bool terminal_ = false;
};

}  // namespace btf::cli
