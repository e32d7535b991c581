// Progress drawing: a redrawn line on a terminal, periodic plain lines elsewhere (CI, log files).
#include "btfcut/cli/progress.h"

#include <fmt/format.h>

#include <unistd.h>
#include <cstdio>

namespace btf::cli {
namespace {

std::atomic<bool> gEnabled{true};

std::string FormatDuration(double seconds) {
  if (!(seconds >= 0) || seconds > 1e7) return "--:--";
  const auto total = static_cast<long>(seconds + 0.5);
  if (total >= 3600) return fmt::format("{}:{:02d}:{:02d}", total / 3600, (total / 60) % 60, total % 60);
  return fmt::format("{:02d}:{:02d}", total / 60, total % 60);
}

}  // namespace

void Progress::SetEnabled(bool enabled) { gEnabled = enabled; }

Progress::Progress(std::string label, std::uint64_t total, std::string unit)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      total_(total),
      start_(std::chrono::steady_clock::now()),
      lastDraw_(start_),
      terminal_(isatty(STDERR_FILENO) != 0) {}

Progress::~Progress() { Finish(); }

double Progress::ElapsedSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::Advance(std::uint64_t count) {
  done_ += count;
  if (!gEnabled) return;
  const auto now = std::chrono::steady_clock::now();
  const auto interval = terminal_ ? std::chrono::milliseconds(200) : std::chrono::milliseconds(5000);
  std::unique_lock lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock() || finished_ || now - lastDraw_ < interval) return;
  lastDraw_ = now;
  Draw(false);
}

void Progress::Finish() {
  std::lock_guard lock(mutex_);
  if (finished_) return;
  finished_ = true;
  if (gEnabled && done_ > 0) Draw(true);
}

void Progress::Draw(bool final) {
  const std::uint64_t done = done_.load();
  const double elapsed = ElapsedSeconds();
  const double rate = elapsed > 0 ? static_cast<double>(done) / elapsed : 0.0;
  const double fraction = total_ ? static_cast<double>(done) / static_cast<double>(total_) : 1.0;
  const double eta = rate > 0 && total_ > done ? static_cast<double>(total_ - done) / rate : 0.0;
  std::string line;
  if (terminal_) {
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    line = fmt::format("\r{} [{}{}] {:5.1f}% {}/{} {} {:.1f} {}/s ETA {}", label_, std::string(filled, '#'),
                       std::string(kWidth - filled, '.'), 100.0 * fraction, done, total_, unit_, rate, unit_,
                       final ? FormatDuration(elapsed) + " total" : FormatDuration(eta));
    if (final) line += "\n";
  } else {
    line = fmt::format("{}: {:5.1f}% {}/{} {}, {:.1f} {}/s, {} {}\n", label_, 100.0 * fraction, done, total_, unit_,
                       rate, unit_, final ? "took" : "ETA", final ? FormatDuration(elapsed) : FormatDuration(eta));
  }
  std::fputs(line.c_str(), stderr);
  std::fflush(stderr);
}

}  // namespace btf::cli
