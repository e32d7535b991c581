// The figures a tool measured (times per phase, sizes, counts, later ratio and quality), written
// as JSON by --report FILE.json — also when the tool fails, with status "failed" and the error.
#pragma once

#include <nlohmann/json.hpp>

#include <chrono>
#include <string>
#include <string_view>

namespace btf::cli {

class Report {
 public:
  // Sets a value at a '.'-separated path, e.g. Set("output.bytes", 123).
  void Set(std::string_view path, nlohmann::json value);
  // Adds seconds to phases.<name> (phases may run several times).
  void AddPhaseSeconds(std::string_view phase, double seconds);
  const nlohmann::json& Json() const { return json_; }
  nlohmann::json& Json() { return json_; }

  // Times a phase from construction to destruction, logs it at debug level.
  class PhaseTimer {
   public:
    PhaseTimer(Report& report, std::string phase);
    ~PhaseTimer();
    PhaseTimer(const PhaseTimer&) = delete;
    PhaseTimer& operator=(const PhaseTimer&) = delete;
    double Seconds() const;

   private:
    Report& report_;
    std::string phase_;
    std::chrono::steady_clock::time_point start_;
  };
  PhaseTimer Phase(std::string phase) { return PhaseTimer(*this, std::move(phase)); }

 private:
  nlohmann::json json_ = nlohmann::json::object();
};

}  // namespace btf::cli
