// synthesizer MATERIAL.xml OUT_DIR: writes a synthetic raw BTF data set (UBO2003, UTIA or ATRIUM
// layout) whose ground truth btf::synth can evaluate; a thin front end over btfcut::synth.
#include "btfcut/cli/tool.h"
#include "btfcut/errors.h"
#include "synth/dataset_writer.h"
#include "synth/material_xml.h"

int main(int argc, char** argv) {
  btf::cli::Tool tool({.name = "synthesizer",
                       .summary = "Writes a synthetic BTF data set with a known ground truth",
                       .arguments = "OUT_DIR",
                       .configElement = "Material",
                       .usesOpenCL = false});
  btf::synth::DatasetOptions options;
  tool.App()
      .add_option("--threads", options.threads, "threads rendering and encoding images")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  tool.App().add_flag("--replace", options.replace,
                      "remove the tv###_pv### folders already in OUT_DIR instead of refusing to write");
  return tool.Run(argc, argv, [&](btf::cli::RunContext& context) {
    if (context.Args().size() != 1)
      throw btf::UsageError("expected exactly one argument after MATERIAL.xml: OUT_DIR");
    const btf::synth::Material material = btf::synth::ParseMaterial(context.Config());
    context.FinishConfig();
    const btf::synth::DatasetSummary summary =
        btf::synth::WriteDataset(material, context.Args()[0], options);
    btf::cli::Report& report = context.GetReport();
    report.Set("material", material.name);
    report.Set("output.dir", context.Args()[0]);
    report.Set("output.images", summary.images);
    report.Set("output.missing", summary.missing);
    report.Set("output.duplicates", summary.duplicates);
    report.AddPhaseSeconds("write", summary.seconds);
  });
}
