// OnionRecords: onionBTF texels read as they are, codeBTF texels decoded by chained indexing.
#include "export/onion_records.h"

#include "btfcut/errors.h"
#include "btfcut/log.h"

namespace btf::exporter {

namespace {

// DetectKind's own message lists every btfcut format; btfexport reads two of them.
format::Kind KindOf(const std::string& path) {
  try {
    return format::DetectKind(path);
  } catch (const DataError& e) {
    if (e.Field() != "magic") throw;
    throw DataError(path, "magic", "is not a btfcut file: btfexport reads an onionBTF or a codeBTF");
  }
}

}  // namespace

OnionRecords::OnionRecords(const std::string& path) : kind_(KindOf(path)) {
  switch (kind_) {
    case format::Kind::kOnionBtf:
      onion_.emplace(path);
      material_ = onion_->Header().material;
      grid_ = onion_->Header().discretization;
      break;
    case format::Kind::kCodeBtf:
      code_ = format::ReadCodeBtf(path);
      if (code_->MaterialCount() > 1) {
        log::Warn("{}: holds {} materials; exporting the first, '{}'", path, code_->MaterialCount(),
                  code_->material.name);
        code_ = format::SelectMaterial(*code_, 0);
      }
      decoder_ = std::make_unique<mlvq::TexelDecoder>(*code_, path);
      material_ = code_->material;
      grid_ = code_->discretization;
      break;
    default:
      throw DataError(path, "magic",
                      fmt::format("is a {} file; btfexport reads an onionBTF or a codeBTF", format::KindName(kind_)));
  }
}

void OnionRecords::Read(std::uint64_t texel, std::span<float> out) {
  if (onion_) {
    onion_->ReadLinear(texel, 1, out);
    return;
  }
  decoder_->DecodeTexel(static_cast<std::uint32_t>(texel % material_.width),
                        static_cast<std::uint32_t>(texel / material_.width), out);
}

}  // namespace btf::exporter
