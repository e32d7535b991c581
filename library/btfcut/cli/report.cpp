// Report values at dotted paths and phase timers.
#include "btfcut/cli/report.h"

#include "btfcut/log.h"

namespace btf::cli {

void Report::Set(std::string_view path, nlohmann::json value) {
  nlohmann::json* node = &json_;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    const std::string key(path.substr(start, dot == std::string_view::npos ? std::string_view::npos : dot - start));
    if (dot == std::string_view::npos) {
      (*node)[key] = std::move(value);
      return;
    }
    node = &(*node)[key];
    start = dot + 1;
  }
}

void Report::AddPhaseSeconds(std::string_view phase, double seconds) {
  nlohmann::json& slot = json_["phases"][std::string(phase)];
  slot = (slot.is_number() ? slot.get<double>() : 0.0) + seconds;
}

Report::PhaseTimer::PhaseTimer(Report& report, std::string phase)
    : report_(report), phase_(std::move(phase)), start_(std::chrono::steady_clock::now()) {}

double Report::PhaseTimer::Seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

Report::PhaseTimer::~PhaseTimer() {
  const double seconds = Seconds();
  report_.AddPhaseSeconds(phase_, seconds);
  log::Debug("phase {} took {:.3f} s", phase_, seconds);
}

}  // namespace btf::cli
