// Writing the shared header fields, in the order material_codec.cpp reads them.
#include "btfcut/formats/material_codec.h"

namespace btf::format {

void PutMaterial(io::ByteWriter& out, const MaterialInfo& material) {
  out.PutString(material.name);
  out.PutString(material.source);
  out.Put(material.width);
  out.Put(material.height);
  out.Put(material.Channels());
  for (const std::string& name : material.channelNames) out.PutString(name);
  out.PutString(material.colorSpace);
  out.Put(static_cast<std::uint8_t>(material.dynamicRange));
}

void PutEncoding(io::ByteWriter& out, const SampleEncoding& encoding) {
  out.Put(static_cast<std::uint8_t>(encoding.type));
  out.Put(static_cast<std::uint8_t>(encoding.transfer));
  out.Put(encoding.gamma);
}

void PutDirections(io::ByteWriter& out, const std::vector<SphericalDirection>& directions) {
  out.Put(static_cast<std::uint32_t>(directions.size()));
  for (const SphericalDirection& d : directions) {
    out.Put(d.elevation);
    out.Put(d.azimuth);
  }
}

void PutDoubles(io::ByteWriter& out, const std::vector<double>& values) {
  out.Put(static_cast<std::uint32_t>(values.size()));
  for (double v : values) out.Put(v);
}

}  // namespace btf::format
