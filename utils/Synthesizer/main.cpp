// synthesizer MATERIAL.xml OUT_DIR: writes a synthetic raw BTF data set (UBO2003, UTIA or ATRIUM
// layout) or, with --bonn, one Bonn .btf file (DFMF, FMF, PVF or BDI) whose ground truth btf::synth can
// evaluate; a thin front end over btfcut::synth.
#include "btfcut/cli/tool.h"
#include "btfcut/errors.h"
#include "synth/bonn_writer.h"
#include "synth/dataset_writer.h"
#include "synth/material_xml.h"

#include <map>

int main(int argc, char** argv) {
  btf::cli::Tool tool({.name = "synthesizer",
                       .summary = "Writes a synthetic BTF data set with a known ground truth",
                       .arguments = "OUT_DIR (OUT.btf with --bonn)",
                       .configElement = "Material",
                       .usesOpenCL = false});
  btf::synth::DatasetOptions options;
  tool.App()
      .add_option("--threads", options.threads, "threads rendering and encoding images")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  tool.App().add_flag("--replace", options.replace,
                      "remove the tv###_pv### folders already in OUT_DIR instead of refusing to write");
  namespace bonn = btf::format::bonn;
  std::string bonnVariant;
  btf::synth::BonnOptions bonnOptions;
  int colorModel = 0;
  int scalarBytes = 2;
  auto* group = tool.App().add_option_group("Bonn .btf output");
  group->add_option("--bonn", bonnVariant, "write one Bonn database file instead of images: dfmf, fmf, pvf or bdi")
      ->check(CLI::IsMember({"dfmf", "fmf", "pvf", "bdi"}));
  group
      ->add_option("--components", bonnOptions.components,
                   "(D)FMF, PVF components (per channel for DFMF, per view for PVF); 0 = full rank")
      ->capture_default_str();
  group->add_option("--color-model", colorModel, "DFMF colour model: 0, 1, 3, 4, 9, 10, 11 or 12 (btflib's numbers)")
      ->check(CLI::IsMember({0, 1, 3, 4, 9, 10, 11, 12}))
      ->capture_default_str();
  group->add_option("--scalar-bytes", scalarBytes, "(D)FMF, PVF factor scalars: 2 (half), 4 (float) or 8 (double)")
      ->check(CLI::IsMember({2, 4, 8}))
      ->capture_default_str();
  group->add_flag("--cosine", bonnOptions.cosineFlag, "store radiance times the light's cos(theta), cosine flag set");
  group->add_flag("--legacy-header", bonnOptions.legacyHeader, "PVF: the legacy header (magic 301074, no meta data)");
  return tool.Run(argc, argv, [&](btf::cli::RunContext& context) {
    if (context.Args().size() != 1)
      throw btf::UsageError("expected exactly one argument after MATERIAL.xml: OUT_DIR (or OUT.btf with --bonn)");
    const btf::synth::Material material = btf::synth::ParseMaterial(context.Config());
    context.FinishConfig();
    btf::cli::Report& report = context.GetReport();
    report.Set("material", material.name);
    if (!bonnVariant.empty()) {
      const std::map<std::string, btf::synth::BonnVariant> variants{{"dfmf", btf::synth::BonnVariant::kDfmf},
                                                                    {"fmf", btf::synth::BonnVariant::kFmf},
                                                                    {"pvf", btf::synth::BonnVariant::kPvf},
                                                                    {"bdi", btf::synth::BonnVariant::kBdi}};
      bonnOptions.variant = variants.at(bonnVariant);
      bonnOptions.colorModel = static_cast<bonn::ColorModel>(colorModel);
      bonnOptions.scalarBytes = static_cast<std::uint8_t>(scalarBytes);
      btf::synth::WriteBonnFile(material, bonnOptions, context.Args()[0], options.threads);
      report.Set("output.file", context.Args()[0]);
      return;
    }
    const btf::synth::DatasetSummary summary = btf::synth::WriteDataset(material, context.Args()[0], options);
    report.Set("output.dir", context.Args()[0]);
    report.Set("output.images", summary.images);
    report.Set("output.missing", summary.missing);
    report.Set("output.duplicates", summary.duplicates);
    report.AddPhaseSeconds("write", summary.seconds);
  });
}
