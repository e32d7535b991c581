// btfinfo FILE [--json] [--verify] [--texel X Y [--material I] --out F.csv]: inspect any btfcut file.
#include "file_summary.h"
#include "texel_dump.h"

#include "btfcut/cli/tool.h"
#include "btfcut/io/atomic_file.h"
#include "btfcut/log.h"

#include <cstdio>

int main(int argc, char** argv) {
  btf::cli::Tool tool({.name = "btfinfo",
                       .summary = "Prints the header of a tempBTF, onionBTF, codeBTF, stateBTF or pcaBTF file, "
                                  "or dumps one texel's angular data as CSV.",
                       .arguments = "",
                       .configElement = "",
                       .usesOpenCL = false});
  std::string path;
  bool json = false;
  bool verify = false;
  std::vector<std::uint32_t> texel;
  std::string out;
  std::uint32_t material = 0;
  CLI::App& app = tool.App();
  app.add_option("file", path, "the file to inspect")->required();
  app.add_flag("--json", json, "print the header as JSON");
  app.add_flag("--verify", verify, "also verify the checksum of every data block");
  auto* texelOption =
      app.add_option("--texel", texel, "X Y: dump this texel's samples as CSV (a codeBTF's decoded)")->expected(2);
  app.add_option("--out", out, "CSV file for --texel (default: stdout)")->needs(texelOption);
  app.add_option("--material", material, "I: the material of a codeBTF set --texel decodes (default 0)")
      ->needs(texelOption);
  return tool.Run(argc, argv, [&](btf::cli::RunContext&) {
    if (!texel.empty()) {
      const std::string csv = btf::info::TexelCsv(path, texel[0], texel[1], material);
      if (out.empty()) {
        std::fputs(csv.c_str(), stdout);
      } else {
        btf::io::WriteFileAtomically(out, csv);
        btf::log::Info("wrote texel ({}, {}) of {} to {}", texel[0], texel[1], path, out);
      }
      return;
    }
    const nlohmann::json summary = btf::info::Summarize(path, verify);
    const std::string text = json ? summary.dump(2) + "\n" : btf::info::SummaryText(summary);
    std::fputs(text.c_str(), stdout);
  });
}
