// Per-node OpenCL C fragments, specialised with every size of the file (channel ranges, strides,
// token widths) so that the compiler sees constants; the same steps as the decode reference
// (library/btfcut/mlvq/reference_decoder.cpp).
#include "code_generator.h"

#include "btfcut/errors.h"
#include "btfcut/mlvq/reference_decoder.h"
#include "btfcut/opencl/source_loader.h"
#include "common/color_transforms.h"

#include <fmt/format.h>

#include <cctype>
#include <set>

namespace btf::eval {

using mlvq::NodeType;

namespace {

constexpr const char* kSignature = "(const BtfCoords* c, const BtfGlobals* g, __global const uint* token, float* out)";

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

std::string Lerp(const char* a, const char* b, const std::string& w, std::uint32_t first, std::uint32_t count) {
  return PerChannel(first, count, [&](std::uint32_t k) {
    return fmt::format("  {0}[{3}] = {0}[{3}] + {2} * ({1}[{3}] - {0}[{3}]);\n", a, b, w, k);
  });
}

// mlvq::CornerWeight as an expression: 1 times each dimension's factor from `depth` on, in order.
std::string CornerWeight(std::uint32_t depth, std::uint32_t corner) {
  std::string weight = "1.0f";
  for (std::uint32_t dim = depth; dim < 4; ++dim) {
    const bool upper = (corner >> (dim - depth)) & 1u;
    weight = fmt::format("({} * {})", weight,
                         upper ? fmt::format("c->d[{}].w", dim) : fmt::format("(1.0f - c->d[{}].w)", dim));
  }
  return weight;
}

std::string Scale(const mlvq::NodeLayout& n) {
  if (!n.scaling) return {};
  return "  const float s = as_float(token[1]);\n" + PerChannel(n.channelFirst, n.channelCount, [](std::uint32_t k) {
           return fmt::format("  out[{0}] = out[{0}] * s;\n", k);
         });
}

// The rotating and mirroring modifiers (mlvq::MapTaps): the node and its subtree read the
// stored block at the mapped taps.
std::string MapCoords(const mlvq::NodeLayout& n) {
  if (!n.HasSymmetry()) return {};
  std::string code = "  BtfCoords mapped = *c;\n";
  code += fmt::format("  const uint rotation = {};\n  const uint mirror = {};\n",
                      n.rotate ? fmt::format("token[{}]", n.RotationWord()) : "0u",
                      n.mirror ? fmt::format("token[{}]", n.MirrorWord()) : "0u");
  for (const char* tap : {"i0", "i1"}) {
    if (n.depth == 0) {
      code += fmt::format("  mapped.d[0].{0} = BtfAzimuthSource(c->d[0].{0}, BTF_COUNT_0, rotation, mirror);\n", tap);
    }
    code += fmt::format("  mapped.d[2].{0} = BtfAlphaSource(c->d[2].{0}, BTF_COUNT_2, mirror);\n", tap);
  }
  return code + "  c = &mapped;\n";
}

class Generator {
 public:
  Generator(const Model& m, int interpolation) : m_(m), interpolation_(interpolation) {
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
        "#define BTF_INVERSE_STEP_2 {:.9e}f\n#define BTF_INVERSE_STEP_3 {:.9e}f\n",
        m_.code.material.name, nodes.size(), interpolation_, m_.channels, m_.width, m_.height, m_.counts[0],
        m_.counts[1], m_.counts[2], m_.counts[3], names_[0], m_.inverseSteps[0], m_.inverseSteps[1], m_.inverseSteps[2],
        m_.inverseSteps[3]);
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
    const std::uint32_t first = n.channelFirst, count = n.channelCount, pc = n.planeChannels;
    std::string body = MapCoords(n);
    const auto child = [&](std::size_t k) { return names_[n.children[k]] + suffix; };
    switch (n.type) {
      case NodeType::kMaterials: {
        const auto row = [&](const char* tx, const char* ty) {
          return fmt::format("g->book_{} + (c->{}.i0 * {}u + c->{}.i0) * {}u", index, ty, m_.width, tx, columns);
        };
        if (mode != BTF_INTERP_FULL) {
          body += fmt::format("  {}(c, g, {}, out);\n", child(0), row("x", "y"));
        } else {
          const auto at = [&](const char* ix, const char* iy) {
            return fmt::format("g->book_{} + (c->y.{} * {}u + c->x.{}) * {}u", index, iy, m_.width, ix, columns);
          };
          body += fmt::format("  float b[{0}], cc[{0}], d[{0}];\n", pc);
          body += fmt::format("  {}(c, g, {}, out);\n", child(0), at("i0", "i0"));
          body += fmt::format("  {}(c, g, {}, b);\n", child(0), at("i1", "i0"));
          body += fmt::format("  {}(c, g, {}, cc);\n", child(0), at("i0", "i1"));
          body += fmt::format("  {}(c, g, {}, d);\n", child(0), at("i1", "i1"));
          body += Lerp("out", "b", "c->x.w", first, count);
          body += Lerp("cc", "d", "c->x.w", first, count);
          body += Lerp("out", "cc", "c->y.w", first, count);
        }
        break;
      }
      case NodeType::kFindOrPass:
      case NodeType::kLookup:
        body += fmt::format("  {}(c, g, g->book_{} + token[0] * {}u, out);\n", child(0), index, columns);
        body += Scale(n);
        break;
      case NodeType::kFindOrSplit: {
        const std::size_t width = nodes[n.children[0]].token.size();
        body += fmt::format("  __global const uint* row = g->book_{} + token[0] * {}u;\n", index, columns);
        body += fmt::format("  {}(c, g, row + c->d[{}].i0 * {}u, out);\n", child(0), n.depth, width);
        if (interpolate) {
          body += fmt::format("  float t[{}];\n", pc);
          body += fmt::format("  {}(c, g, row + c->d[{}].i1 * {}u, t);\n", child(0), n.depth, width);
          body += Lerp("out", "t", fmt::format("c->d[{}].w", n.depth), first, count);
        }
        body += Scale(n);
        break;
      }
      case NodeType::kFindOrSave: {
        body += fmt::format("  __global const uint* row = g->book_{} + token[0] * {}u;\n", index, columns);
        body += PerChannel(first, count, [](std::uint32_t k) { return fmt::format("  out[{}] = 0.0f;\n", k); });
        const std::uint32_t dims = 4 - n.depth;
        std::uint64_t strides[4] = {};
        std::uint64_t stride = 1;
        for (int k = 3; k >= static_cast<int>(n.depth); --k) {
          strides[k] = stride;
          stride *= m_.counts[k];
        }
        const std::uint32_t corners = interpolate ? 1u << dims : 1u;
        for (std::uint32_t corner = 0; corner < corners; ++corner) {
          std::string sample = "0u";
          for (std::uint32_t j = 0; j < dims; ++j) {
            const std::uint32_t dim = n.depth + j;
            sample = fmt::format("{} + c->d[{}].{} * {}u", sample, dim, (corner >> j) & 1u ? "i1" : "i0", strides[dim]);
          }
          const std::string weight = interpolate ? CornerWeight(n.depth, corner) : "1.0f";
          body += fmt::format("  {{\n    const uint s = ({}) * {}u;\n    const float w = {};\n", sample, count, weight);
          body += PerChannel(0, count, [&](std::uint32_t k) {
            return fmt::format("    out[{0}] = out[{0}] + w * as_float(row[s + {1}u]);\n", first + k, k);
          });
          body += "  }\n";
        }
        body += Scale(n);
        break;
      }
      case NodeType::kSplitChannels: {
        std::size_t at = 0;
        for (std::size_t k = 0; k < n.children.size(); ++k) {
          body += fmt::format("  {}(c, g, token + {}, out);\n", child(k), at);
          at += nodes[n.children[k]].token.size();
        }
        break;
      }
      case NodeType::kTransform: {
        if (interpolate && mlvq::BlendsAfterInverse(n)) {
          // The LogLuv blend (mlvq::BlendsAfterInverse): the subtree's nearest copy at every corner
          // of the dimensions below, its taps collapsed there, inverted, summed in linear RGB.
          body += PerChannel(first, count, [](std::uint32_t k) { return fmt::format("  out[{}] = 0.0f;\n", k); });
          for (std::uint32_t corner = 0; corner < 1u << (4 - n.depth); ++corner) {
            std::string collapse;
            for (std::uint32_t dim = n.depth; dim < 4; ++dim) {
              collapse += fmt::format("    at.d[{0}].i0 = at.d[{0}].i1 = c->d[{0}].{1};\n    at.d[{0}].w = 0.0f;\n",
                                      dim, (corner >> (dim - n.depth)) & 1u ? "i1" : "i0");
            }
            const std::string weight = CornerWeight(n.depth, corner);
            body += fmt::format(
                "  {{\n    BtfCoords at = *c;\n{}    float t[{}];\n    {}(&at, g, token, t);\n"
                "    const BtfColor3 v = BtfApplyTransform({}u, 1, BtfMakeColor3(t[0], t[1], t[2]));\n"
                "    const float w = {};\n"
                "    out[{}] = out[{}] + w * v.c0;\n    out[{}] = out[{}] + w * v.c1;\n    out[{}] = out[{}] + w * "
                "v.c2;\n"
                "  }}\n",
                collapse, n.outputChannels, names_[n.children[0]] + "_N", n.transform, weight, first, first, first + 1,
                first + 1, first + 2, first + 2);
          }
          break;
        }
        body += fmt::format("  float t[{}];\n  {}(c, g, token, t);\n", n.outputChannels, child(0));
        if (n.transform == BTF_TRANSFORM_IDENTITY) {
          body +=
              PerChannel(0, count, [&](std::uint32_t k) { return fmt::format("  out[{}] = t[{}];\n", first + k, k); });
        } else {
          body += fmt::format(
              "  const BtfColor3 v = BtfApplyTransform({}u, 1, BtfMakeColor3(t[0], t[1], t[2]));\n"
              "  out[{}] = v.c0;\n  out[{}] = v.c1;\n  out[{}] = v.c2;\n",
              n.transform, first, first + 1, first + 2);
        }
        break;
      }
    }
    code.functions = fmt::format("BTF_NODE_FUNCTION void {}{} {{\n{}}}\n\n", name, kSignature, body);
    return code;
  }

  const Model& m_;
  int interpolation_;
  std::vector<std::string> names_;
};

}  // namespace

GeneratedProgram GenerateProgram(const Model& model, int interpolation) {
  return Generator(model, interpolation).Run();
}

}  // namespace btf::eval
