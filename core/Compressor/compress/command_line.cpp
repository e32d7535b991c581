// The `compressor` command line: `compressor CONFIG IN OUT` with --state/--resume and the shard
// options, and `compressor merge CONFIG SHARD.. OUT`; both thin fronts of Compress and Merge.
#include "compress/compressor.h"

#include "btfcut/cli/tool.h"
#include "btfcut/config/config.h"
#include "btfcut/errors.h"
#include "btfcut/formats/state_btf.h"
#include "btfcut/io/atomic_file.h"
#include "btfcut/log.h"
#include "btfcut/opencl/context.h"
#include "btfcut/util/thread_pool.h"
#include "compress/shards.h"

#include <memory>
#include <string_view>
#include <tuple>

namespace btf::compress {

namespace {

// A read-only or missing output folder is found before the work, not after the whole search.
void CheckOutputsCreatable(const CompressorConfig& config) {
  io::CheckOutputCreatable(config.output);
  if (!config.state.target.empty()) io::CheckOutputCreatable(config.state.target);
}

// The backend a config asks for; OpenCL failing at start falls back to the C++ reference.
struct BackendChoice {
  std::unique_ptr<opencl::Context> context;
  std::unique_ptr<Backend> backend;
};

BackendChoice MakeBackend(const CompressorConfig& config) {
  BackendChoice b;
  if (config.compute.useOpenCL) {
    try {
      b.context = std::make_unique<opencl::Context>(config.device);
      b.backend = MakeOpenCLBackend(*b.context, config.compute.minWork);
    } catch (const Error& e) {
      // OpenCL failure is not fatal: the C++ references do the same work.
      log::Warn("OpenCL is not available ({}); running the C++ reference backend", e.what());
      b.backend.reset();
    }
  }
  if (!b.backend) b.backend = std::make_unique<CpuBackend>();
  return b;
}

// compressor merge CONFIG SHARD_0 .. SHARD_N-1 OUT.codeBTF: the config sees the input the shards
// name as BTFCUT_ARG1 and OUT.codeBTF as BTFCUT_ARG2, as the shards' own runs did.
int MergeMain(int argc, char** argv) {
  std::string input;
  bool deduplicate = false;
  const auto markerArguments = [&input](const std::vector<std::string>& args) {
    if (args.size() < 2) throw UsageError("compressor merge CONFIG SHARD_0.stateBTF .. SHARD_N-1.stateBTF OUT.codeBTF");
    if (input.empty()) input = format::ReadStateBtf(args[0]).shard.input;
    if (input.empty()) throw DataError(args[0], "shard input", "empty: not a shard's state (give --input IN.onionBTF)");
    return std::vector<std::string>{input, args.back()};
  };
  cli::Tool tool({.name = "compressor-merge",
                  .summary = "joins the shards of `compressor --shard i/N` into one codeBTF (docs/scale-out.md)",
                  .arguments = "SHARD_0.stateBTF .. SHARD_N-1.stateBTF OUT.codeBTF (the config sees the shards' input "
                               "as BTFCUT_ARG1, OUT.codeBTF as BTFCUT_ARG2)",
                  .configElement = "Compressor",
                  .usesOpenCL = true,
                  .markerArguments = markerArguments});
  tool.App()
      .add_option("--input", input, "the onionBTF the shards compressed (default: the path their states record)")
      ->group("Merge");
  tool.App()
      .add_flag("--deduplicate", deduplicate,
                "join rows that several shards created equal (smaller file, same decoded values)")
      ->group("Merge");
  return tool.Run(argc, argv, [&](cli::RunContext& ctx) {
    const std::vector<std::string> shards(ctx.Args().begin(), ctx.Args().end() - 1);
    CompressorConfig config = ReadCompressorConfig(ctx.ToolConfig(), {input, ctx.Args().back()});
    config.device = opencl::ApplyDeviceOverrides(config.device, ctx.Options().platform, ctx.Options().device);
    CheckConfig(config);
    ctx.FinishConfig();
    CheckOutputsCreatable(config);
    BackendChoice b = MakeBackend(config);
    Merge(config, shards, deduplicate, *b.backend, &ctx.GetReport());
  });
}

}  // namespace

int Main(int argc, char** argv) {
  if (argc >= 2 && std::string_view(argv[1]) == "merge") return MergeMain(argc - 1, argv + 1);
  cli::Tool tool(
      {.name = "compressor",
       .summary = "MLVQ compression of an onionBTF into a codeBTF (thesis 6.3); `compressor merge --help` joins shards",
       .arguments = "IN.onionBTF OUT.codeBTF (OUT.stateBTF with --seed-only or --shard)",
       .configElement = "Compressor",
       .usesOpenCL = true});
  std::string statePath, resumePath, shardText, seedPath;
  bool seedOnly = false;
  unsigned threads = 0;
  std::string memoryBudget;
  tool.App().add_option("--memory-budget", memoryBudget,
                        "e.g. 8GiB: the row caches shrink to stay below it, and the "
                        "run stops with an error rather than exceed it (overrides <Memory budget>; 0: none; default "
                        "three quarters of the machine's memory)");
  tool.App()
      .add_option("--threads", threads,
                  "threads of the search, the refinement and the quality pass (default 0: one "
                  "per core); the codeBTF is the same for every count")
      ->check(CLI::Range(0u, 1024u));
  tool.App()
      .add_option("--state", statePath, "write stateBTF snapshots here (overrides <StateBTF target>)")
      ->group("State");
  tool.App()
      .add_option("--resume", resumePath,
                  "continue the run this stateBTF snapshot belongs to (snapshots go on "
                  "into the same file unless --state names another)")
      ->group("State");
  const std::string shards = "Shards (docs/scale-out.md)";
  tool.App()
      .add_flag("--seed-only", seedOnly,
                "compress every stage but the last and write their stateBTF to OUT "
                "(the seed every shard starts from)")
      ->group(shards);
  tool.App()
      .add_option("--shard", shardText,
                  "i/N: compress share i of N of the last stage and write the shard's "
                  "stateBTF to OUT (compressor merge joins the N)")
      ->group(shards);
  tool.App()
      .add_option("--seed", seedPath,
                  "with --shard: the --seed-only stateBTF to start from (default: run the "
                  "seed stages here)")
      ->group(shards);
  return tool.Run(argc, argv, [&](cli::RunContext& ctx) {
    CompressorConfig config = ReadCompressorConfig(ctx.ToolConfig(), ctx.Args());
    if (!statePath.empty()) config.state.target = statePath;
    if (!resumePath.empty()) {
      config.state.resume = resumePath;
      if (config.state.target.empty()) config.state.target = resumePath;
    }
    if (seedOnly && !shardText.empty()) throw UsageError("--seed-only and --shard exclude each other");
    if (!seedPath.empty() && shardText.empty()) throw UsageError("--seed needs --shard i/N");
    if (seedOnly || !shardText.empty()) {
      if (!statePath.empty() || !resumePath.empty())
        throw UsageError("--state and --resume do not combine with --seed-only or --shard");
      // Their output is a state already; snapshots in between would only cost time.
      config.state.target.clear();
      config.shard.mode = seedOnly ? ShardConfig::Mode::kSeedOnly : ShardConfig::Mode::kShard;
      if (!shardText.empty()) std::tie(config.shard.index, config.shard.count) = ParseShard(shardText, "--shard");
      config.shard.seed = seedPath;
    }
    config.device = opencl::ApplyDeviceOverrides(config.device, ctx.Options().platform, ctx.Options().device);
    CheckConfig(config);
    ctx.FinishConfig();
    CheckOutputsCreatable(config);
    if (!memoryBudget.empty()) {
      config::ByteSize budget;
      if (const std::string error = config::ParseValue(memoryBudget, budget); !error.empty())
        throw UsageError("--memory-budget: " + error);
      config.memoryBudget = budget.bytes;
    }
    util::SetThreads(threads);
    log::Info("{} thread{} (--threads)", util::Pool().Threads(), util::Pool().Threads() == 1 ? "" : "s");
    ctx.GetReport().Set("threads", util::Pool().Threads());
    BackendChoice b = MakeBackend(config);
    Compress(config, *b.backend, &ctx.GetReport());
  });
}

}  // namespace btf::compress
