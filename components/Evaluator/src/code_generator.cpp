// Per-node OpenCL C fragments, specialised with every size of the file (channel ranges, strides,
// token widths) so that the compiler sees constants; the same steps as the decode reference
// (library/btfcut/mlvq/reference_decoder.cpp).
#include "code_generator.h"

#include "btfcut/errors.h"
#include "btfcut/mlvq/reference_decoder.h"
#include "btfcut/opencl/source_loader.h"
#include "common/color_transforms.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <set>

namespace btf::eval {

using mlvq::NodeType;

namespace {

// Every node function handles the work-item's BTF_QUERIES queries together, structure of arrays:
// the taps c->d[k].i0[q] (BtfCoordsBatch), the token pointers token[q], the values out[channel][q];
// each step is a loop over the queries. On a CPU, where PoCL runs the work-items of a group one
// after another and (on hosts whose cost model says so) does not vectorise across them, that is
// what keeps many codebook misses in flight (the iterations of one step are independent, and the
// core runs ahead into the next queries' loads) and what LLVM's loop vectoriser takes. On a GPU one
// query per work-item is best (BTF_QUERIES 1: the loops vanish at compile time).
constexpr const char* kSignature =
    "(const BtfCoordsBatch* c, const BtfGlobals* g, __global const uint* const* token, float (*out)[BTF_QUERIES])";

std::string Identifier(const std::string& id) {
  std::string name;
  for (char ch : id) {
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9');
    name += ok ? ch : '_';
  }
  return name.empty() ? "node" : name;
}

// One statement per channel, never a loop: PoCL does not unroll at program build, and a private
// array indexed in a loop stays in memory, which keeps its work-item loop from being vectorised.
template <typename F>
std::string PerChannel(std::uint32_t first, std::uint32_t count, F&& statement) {
  std::string code;
  for (std::uint32_t k = first; k < first + count; ++k) code += statement(k);
  return code;
}

// mlvq::CornerWeight of query q as an expression: 1 times each dimension's factor from `depth` on.
std::string CornerWeight(std::uint32_t depth, std::uint32_t corner, const char* q) {
  std::string weight = "1.0f";
  for (std::uint32_t dim = depth; dim < 4; ++dim) {
    const bool upper = (corner >> (dim - depth)) & 1u;
    weight =
        fmt::format("({} * {})", weight,
                    upper ? fmt::format("c->d[{}].w[{}]", dim, q) : fmt::format("(1.0f - c->d[{}].w[{}])", dim, q));
  }
  return weight;
}

class Generator {
 public:
  Generator(const Model& m, int interpolation, std::uint32_t queries)
      : m_(m), interpolation_(interpolation), queries_(queries) {
    const auto& nodes = m.code.pipeline.nodes;
    std::set<std::string> used;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      std::string name = "Evaluate_" + Identifier(nodes[i].id);
      // Ids are unique in a config, but sanitising may make two equal.
      if (!used.insert(name).second) {
        name += fmt::format("_{}", i);
        used.insert(name);
      }
      names_.push_back(name);
    }
  }

  GeneratedProgram Run() {
    const auto& nodes = m_.code.pipeline.nodes;
    GeneratedProgram program;
    program.queriesPerItem = queries_;
    std::string declarations, members, parameters, init, functions;
    // The subtrees below a LogLuv blend also get a nearest copy ("_N"), which the blend calls at
    // each corner: a quarter of the interpolating subtree's work there.
    std::vector<bool> nearestCopy(nodes.size(), false);
    if (interpolation_ != BTF_INTERP_NEAREST) {
      std::vector<std::uint32_t> todo;
      for (std::uint32_t i = 0; i < nodes.size(); ++i) {
        if (mlvq::BlendsAfterInverse(nodes[i]))
          todo.insert(todo.end(), nodes[i].children.begin(), nodes[i].children.end());
      }
      while (!todo.empty()) {
        const std::uint32_t i = todo.back();
        todo.pop_back();
        if (nearestCopy[i]) continue;
        nearestCopy[i] = true;
        todo.insert(todo.end(), nodes[i].children.begin(), nodes[i].children.end());
      }
    }
    // The per-query result arrays are all this wide (the widest plane any node writes).
    std::uint32_t slot = m_.channels;
    for (const auto& n : nodes) slot = std::max({slot, n.planeChannels, n.outputChannels});
    for (std::uint32_t i = 0; i < nodes.size(); ++i) {
      const NodeCode code = Node(i, interpolation_, "");
      declarations += code.declarations;
      members += code.globals;
      parameters += code.parameters;
      init += code.initialization;
      functions += code.functions;
      if (!code.parameters.empty()) program.bufferNodes.push_back(i);
      if (nearestCopy[i]) {
        const NodeCode nearest = Node(i, BTF_INTERP_NEAREST, "_N");
        declarations += nearest.declarations;
        functions += nearest.functions;
      }
    }
    std::string globals;
    for (int k = 0; k < 4; ++k) {
      globals += fmt::format("__constant float kBtfAxis{}[{}] = {{", k, m_.axes[k].size());
      for (std::size_t i = 0; i < m_.axes[k].size(); ++i) {
        globals += fmt::format("{}{:.9e}f", i == 0 ? "" : ", ", m_.axes[k][i]);
      }
      globals += "};\n";
    }
    globals += "struct BtfGlobals {\n" + members + "};\n";

    std::string source = opencl::LoadSource("evaluator/evaluate_btf.cl");
    Replace(source, "//@DECLARATIONS", declarations);
    Replace(source, "//@GLOBALS_INIT", init);
    Replace(source, "//@GLOBALS", globals);
    Replace(source, "//@FUNCTIONS", functions);
    Replace(source, "/*@KERNEL_PARAMS@*/", parameters);
    const std::string prelude = fmt::format(
        "/* Generated by the btfcut Evaluator from {} ({} nodes). */\n"
        "#define BTF_INTERPOLATION {}\n#define BTF_CHANNELS {}\n#define BTF_WIDTH {}u\n"
        "#define BTF_HEIGHT {}u\n#define BTF_COUNT_0 {}u\n#define BTF_COUNT_1 {}u\n"
        "#define BTF_COUNT_2 {}u\n#define BTF_COUNT_3 {}u\n#define BTF_ROOT {}\n"
        "#define BTF_INVERSE_STEP_0 {:.9e}f\n#define BTF_INVERSE_STEP_1 {:.9e}f\n"
        "#define BTF_INVERSE_STEP_2 {:.9e}f\n#define BTF_INVERSE_STEP_3 {:.9e}f\n"
        "#define BTF_QUERIES {}u\n#define BTF_SLOT {}\n",
        m_.code.material.name, nodes.size(), interpolation_, m_.channels, m_.width, m_.height, m_.counts[0],
        m_.counts[1], m_.counts[2], m_.counts[3], names_[0], m_.inverseSteps[0], m_.inverseSteps[1], m_.inverseSteps[2],
        m_.inverseSteps[3], queries_, slot);
    program.source = prelude + source;
    program.functionNames = names_;
    return program;
  }

 private:
  static void Replace(std::string& text, const std::string& marker, const std::string& with) {
    std::size_t at = 0;
    bool found = false;
    while ((at = text.find(marker, at)) != std::string::npos) {
      // Only whole markers: "//@GLOBALS" must not eat the start of "//@GLOBALS_INIT".
      const std::size_t end = at + marker.size();
      if (end < text.size() && (std::isalnum(static_cast<unsigned char>(text[end])) || text[end] == '_')) {
        at = end;
        continue;
      }
      text.replace(at, marker.size(), with);
      at += with.size();
      found = true;
    }
    if (!found) throw InternalError("evaluator template lacks marker " + marker);
  }

  // The statement of every query, in a loop over the queries: its iterations are independent, so
  // a CPU core overlaps their codebook misses (as the C++ path's batch loops do).
  template <typename F>
  std::string Each(F&& statement) const {
    return "  BTF_QUERY_LOOP for (uint q = 0u; q < BTF_QUERIES; ++q) {\n" + statement("q") + "  }\n";
  }

  // a[q] += w(q) * (b[q] - a[q]) over the channels, for every query.
  template <typename W>
  std::string Lerp(const char* a, const char* b, W&& weight, std::uint32_t first, std::uint32_t count) const {
    return Each([&](const char* q) {
      return PerChannel(first, count, [&](std::uint32_t k) {
        return fmt::format("  {0}[{4}][{3}] = {0}[{4}][{3}] + {2} * ({1}[{4}][{3}] - {0}[{4}][{3}]);\n", a, b,
                           weight(q), q, k);
      });
    });
  }

  // Pointer arrays handed to a child: name[q] = expression(q).
  template <typename F>
  std::string Pointers(const std::string& name, F&& expression) const {
    return fmt::format("  __global const uint* {}[BTF_QUERIES];\n", name) +
           Each([&](const char* q) { return fmt::format("  {}[{}] = {};\n", name, q, expression(q)); });
  }

  std::string Scale(const mlvq::NodeLayout& n) const {
    if (!n.scaling) return {};
    return Each([&](const char* q) {
      return fmt::format("  {{\n    const float s = as_float(token[{}][1]);\n", q) +
             PerChannel(
                 n.channelFirst, n.channelCount,
                 [&](std::uint32_t k) { return fmt::format("    out[{1}][{0}] = out[{1}][{0}] * s;\n", q, k); }) +
             "  }\n";
    });
  }

  // The rotating and mirroring modifiers (mlvq::MapTaps): the node and its subtree read the
  // stored block at the mapped taps.
  std::string MapCoords(const mlvq::NodeLayout& n) const {
    if (!n.HasSymmetry()) return {};
    std::string code = "  BtfCoordsBatch mapped = *c;\n";
    code += Each([&](const char* q) {
      std::string step = fmt::format(
          "  {{\n    const uint rotation = {1};\n"
          "    const uint mirror = {2};\n",
          q, n.rotate ? fmt::format("token[{}][{}]", q, n.RotationWord()) : "0u",
          n.mirror ? fmt::format("token[{}][{}]", q, n.MirrorWord()) : "0u");
      for (const char* tap : {"i0", "i1"}) {
        if (n.depth == 0) {
          step += fmt::format(
              "    mapped.d[0].{1}[{0}] = BtfAzimuthSource(c->d[0].{1}[{0}], BTF_COUNT_0, rotation, "
              "mirror);\n",
              q, tap);
        }
        step +=
            fmt::format("    mapped.d[2].{1}[{0}] = BtfAlphaSource(c->d[2].{1}[{0}], BTF_COUNT_2, mirror);\n", q, tap);
      }
      return step + "  }\n";
    });
    return code + "  c = &mapped;\n";
  }

  // mode: the interpolation this node's function is generated for; suffix: appended to its name and
  // its children's ("_N": the nearest copy a LogLuv blend calls at each corner).
  NodeCode Node(std::uint32_t index, int mode, const std::string& suffix) {
    const auto& nodes = m_.code.pipeline.nodes;
    const mlvq::NodeLayout& n = nodes[index];
    NodeCode code;
    const std::string name = names_[index] + suffix;
    code.declarations = fmt::format("/* node {} '{}': {} */\nBTF_NODE_FUNCTION void {}{};\n", index, n.id,
                                    mlvq::ToString(n.type), name, kSignature);
    const bool hasBook = mlvq::HasCodebook(n.type);
    const std::uint32_t columns = m_.books[index].columns;
    if (hasBook) {
      code.globals = fmt::format("  __global const uint* book_{};\n", index);
      code.parameters = fmt::format("__global const uint* book_{}, ", index);
      code.initialization = fmt::format("  g.book_{0} = book_{0};\n", index);
    }
    const bool interpolate = mode != BTF_INTERP_NEAREST;
    const std::uint32_t first = n.channelFirst, count = n.channelCount;
    const auto temporary = [](const char* var) { return fmt::format("  float {}[BTF_SLOT][BTF_QUERIES];\n", var); };
    const auto zero = [&](std::uint32_t from, std::uint32_t channels) {
      return Each([&](const char* q) {
        return PerChannel(from, channels,
                          [&](std::uint32_t k) { return fmt::format("  out[{}][{}] = 0.0f;\n", k, q); });
      });
    };
    std::string body = MapCoords(n);
    const auto child = [&](std::size_t k) { return names_[n.children[k]] + suffix; };
    switch (n.type) {
      case NodeType::kMaterials: {
        const auto texel = [&](const char* ix, const char* iy) {
          return [&, ix, iy](const char* q) {
            return fmt::format("g->book_{0} + (c->y.{2}[{1}] * {3}u + c->x.{5}[{4}]) * {6}u", index, q, iy, m_.width, q,
                               ix, columns);
          };
        };
        if (mode != BTF_INTERP_FULL) {
          body += Pointers("at", texel("i0", "i0"));
          body += fmt::format("  {}(c, g, at, out);\n", child(0));
        } else {
          body += Pointers("a", texel("i0", "i0")) + Pointers("b", texel("i1", "i0")) +
                  Pointers("cc", texel("i0", "i1")) + Pointers("d", texel("i1", "i1"));
          body += temporary("tb") + temporary("tc") + temporary("td");
          body += fmt::format("  {0}(c, g, a, out);\n  {0}(c, g, b, tb);\n  {0}(c, g, cc, tc);\n  {0}(c, g, d, td);\n",
                              child(0));
          const auto x = [](const char* q) { return fmt::format("c->x.w[{}]", q); };
          const auto y = [](const char* q) { return fmt::format("c->y.w[{}]", q); };
          body += Lerp("out", "tb", x, first, count);
          body += Lerp("tc", "td", x, first, count);
          body += Lerp("out", "tc", y, first, count);
        }
        break;
      }
      case NodeType::kFindOrPass:
      case NodeType::kLookup:
        body += Pointers(
            "at", [&](const char* q) { return fmt::format("g->book_{} + token[{}][0] * {}u", index, q, columns); });
        body += fmt::format("  {}(c, g, at, out);\n", child(0));
        body += Scale(n);
        break;
      case NodeType::kFindOrSplit: {
        const std::size_t width = nodes[n.children[0]].token.size();
        body += Pointers(
            "row", [&](const char* q) { return fmt::format("g->book_{} + token[{}][0] * {}u", index, q, columns); });
        const auto tap = [&](const char* which) {
          return [&, which](const char* q) {
            return fmt::format("row[{0}] + c->d[{2}].{3}[{1}] * {4}u", q, q, n.depth, which, width);
          };
        };
        body += Pointers("lower", tap("i0"));
        body += fmt::format("  {}(c, g, lower, out);\n", child(0));
        if (interpolate) {
          body += Pointers("upper", tap("i1"));
          body += temporary("t");
          body += fmt::format("  {}(c, g, upper, t);\n", child(0));
          body += Lerp(
              "out", "t", [&](const char* q) { return fmt::format("c->d[{}].w[{}]", n.depth, q); }, first, count);
        }
        body += Scale(n);
        break;
      }
      case NodeType::kFindOrSave: {
        body += Pointers(
            "row", [&](const char* q) { return fmt::format("g->book_{} + token[{}][0] * {}u", index, q, columns); });
        body += zero(first, count);
        const std::uint32_t dims = 4 - n.depth;
        std::uint64_t strides[4] = {};
        std::uint64_t stride = 1;
        for (int k = 3; k >= static_cast<int>(n.depth); --k) {
          strides[k] = stride;
          stride *= m_.counts[k];
        }
        const std::uint32_t corners = interpolate ? 1u << dims : 1u;
        for (std::uint32_t corner = 0; corner < corners; ++corner) {
          body += Each([&](const char* q) {
            std::string sample = "0u";
            for (std::uint32_t j = 0; j < dims; ++j) {
              const std::uint32_t dim = n.depth + j;
              sample = fmt::format("{0} + c->d[{2}].{3}[{1}] * {4}u", sample, q, dim, (corner >> j) & 1u ? "i1" : "i0",
                                   strides[dim]);
            }
            const std::string weight = interpolate ? CornerWeight(n.depth, corner, q) : "1.0f";
            std::string step =
                fmt::format("  {{\n    const uint s = ({}) * {}u;\n    const float w = {};\n", sample, count, weight);
            step += PerChannel(0, count, [&](std::uint32_t k) {
              return fmt::format("    out[{1}][{0}] = out[{1}][{0}] + w * as_float(row[{0}][s + {2}u]);\n", q,
                                 first + k, k);
            });
            return step + "  }\n";
          });
        }
        body += Scale(n);
        break;
      }
      case NodeType::kSplitChannels: {
        std::size_t at = 0;
        for (std::size_t k = 0; k < n.children.size(); ++k) {
          const std::string part = fmt::format("part{}", k);
          body += Pointers(part, [&](const char* q) { return fmt::format("token[{}] + {}", q, at); });
          body += fmt::format("  {}(c, g, {}, out);\n", child(k), part);
          at += nodes[n.children[k]].token.size();
        }
        break;
      }
      case NodeType::kTransform: {
        const auto inverse = [&](const char* q, const std::string& store) {
          return fmt::format(
              "    const BtfColor3 v = BtfApplyTransform({}u, 1, BtfMakeColor3(t[0][{}], t[1][{}], "
              "t[2][{}]));\n{}",
              n.transform, q, q, q, store);
        };
        if (interpolate && mlvq::BlendsAfterInverse(n)) {
          // The LogLuv blend (mlvq::BlendsAfterInverse): the subtree's nearest copy at every corner
          // of the dimensions below, its taps collapsed there, inverted, summed in linear RGB.
          body += zero(first, count);
          for (std::uint32_t corner = 0; corner < 1u << (4 - n.depth); ++corner) {
            body += "  {\n    BtfCoordsBatch at = *c;\n";
            body += Each([&](const char* q) {
              std::string collapse;
              for (std::uint32_t dim = n.depth; dim < 4; ++dim) {
                collapse += fmt::format(
                    "    at.d[{1}].i0[{0}] = at.d[{1}].i1[{0}] = c->d[{1}].{2}[{0}];\n"
                    "    at.d[{1}].w[{0}] = 0.0f;\n",
                    q, dim, (corner >> (dim - n.depth)) & 1u ? "i1" : "i0");
              }
              return collapse;
            });
            body += "  " + temporary("t");
            body += fmt::format("    {}(&at, g, token, t);\n", names_[n.children[0]] + "_N");
            body += Each([&](const char* q) {
              return "    {\n" +
                     inverse(q, fmt::format("    const float w = {0};\n"
                                            "    out[{2}][{1}] = out[{2}][{1}] + w * v.c0;\n"
                                            "    out[{3}][{1}] = out[{3}][{1}] + w * v.c1;\n"
                                            "    out[{4}][{1}] = out[{4}][{1}] + w * v.c2;\n",
                                            CornerWeight(n.depth, corner, q), q, first, first + 1, first + 2)) +
                     "    }\n";
            });
            body += "  }\n";
          }
          break;
        }
        body += temporary("t") + fmt::format("  {}(c, g, token, t);\n", child(0));
        if (n.transform == BTF_TRANSFORM_IDENTITY) {
          body += Each([&](const char* q) {
            return PerChannel(0, count, [&](std::uint32_t k) {
              return fmt::format("  out[{1}][{0}] = t[{2}][{0}];\n", q, first + k, k);
            });
          });
        } else {
          body += Each([&](const char* q) {
            return "  {\n" +
                   inverse(q, fmt::format("    out[{1}][{0}] = v.c0;\n    out[{2}][{0}] = v.c1;\n"
                                          "    out[{3}][{0}] = v.c2;\n",
                                          q, first, first + 1, first + 2)) +
                   "  }\n";
          });
        }
        break;
      }
    }
    code.functions = fmt::format("BTF_NODE_FUNCTION void {}{} {{\n{}}}\n\n", name, kSignature, body);
    return code;
  }

  const Model& m_;
  int interpolation_;
  std::uint32_t queries_;
  std::vector<std::string> names_;
};

}  // namespace

GeneratedProgram GenerateProgram(const Model& model, int interpolation, std::uint32_t queriesPerItem) {
  if (queriesPerItem < 1 || queriesPerItem > kMaxQueriesPerItem) {
    throw InternalError(
        fmt::format("queries per OpenCL work-item: {} (expected 1 to {})", queriesPerItem, kMaxQueriesPerItem));
  }
  return Generator(model, interpolation, queriesPerItem).Run();
}

}  // namespace btf::eval
