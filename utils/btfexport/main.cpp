// btfexport IN.onionBTF|IN.codeBTF OUT.btf [--components K] [--half] [--memory-budget SIZE]: writes
// a Bonn DFMF file; a thin front end over btfcut::btfexport (export/exporter.h).
#include "export/exporter.h"

#include "btfcut/cli/report.h"
#include "btfcut/cli/tool.h"
#include "btfcut/config/config.h"
#include "btfcut/errors.h"

int main(int argc, char** argv) {
  btf::cli::Tool tool({.name = "btfexport",
                       .summary = "Writes an onionBTF or codeBTF as a Bonn DFMF file (!DFMF08FCR) for tools that "
                                  "read the Bonn BTF database (btflib)",
                       .arguments = "",
                       .configElement = "",
                       .usesOpenCL = false});
  btf::exporter::ExportOptions options;
  CLI::App& app = tool.App();
  app.add_option("input", options.input, "the onionBTF or codeBTF to export")->required();
  app.add_option("output", options.output, "the .btf file to write (appears only when complete)")->required();
  app.add_option("--components", options.components,
                 "factors per channel; 0 = full rank (lossless but for the scalars)")
      ->capture_default_str();
  app.add_flag("--half", options.half, "store the factors as f16, as btflib writes them (default f32)");
  std::string memoryBudget = "4GiB";
  app.add_option("--memory-budget", memoryBudget,
                 "the most memory the resampled samples may take (they are held whole for the SVD)")
      ->capture_default_str();
  return tool.Run(argc, argv, [&](btf::cli::RunContext& context) {
    btf::config::ByteSize budget;
    if (const std::string error = btf::config::ParseValue(memoryBudget, budget); !error.empty())
      throw btf::UsageError("--memory-budget: " + error);
    options.memoryBudget = budget.bytes;
    const btf::exporter::ExportResult r = btf::exporter::Export(options);
    btf::cli::Report& report = context.GetReport();
    report.Set("input.file", options.input);
    report.Set("output.file", options.output);
    report.Set("output.bytes", r.fileBytes);
    report.Set("output.views", r.views);
    report.Set("output.lights", r.lights);
    report.Set("output.components", r.components);
    report.Set("quality.relativeRmse", r.relativeRmse);
    report.Set("sampling.clampedPairs", r.clampedTaps);
  });
}
