// io::write_vtu's forms (output.fields_format): binary, VTK XML's appended raw data, holds
// the values bit for bit, read back here by the specification (each DataArray's offset from
// the byte after the '_' of <AppendedData encoding="raw"> to a UInt64 byte count and the
// little-endian values); compressed inflates (zlib, vtkZLibDataCompressor's blocks) to the
// binary form's bytes; ascii is the text it always was. End to end, a dam break's fields hold
// the same values in every form: to ASCII's %.9g in double precision, to Float32's in single.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <zlib.h>

#include "cli_run.hpp"
#include "io/vtk.hpp"

namespace {

namespace fs = std::filesystem;
using hywave::io::VtuFormat;
using hywave::io::VtuPiece;
using hywave::io::VtuReals;
using hywave::io::write_vtu;
using hywave_test::read_text;
using hywave_test::Result;
using hywave_test::run;
using hywave_test::src;

// `name="value"` of an XML tag; "" when absent
std::string attribute(const std::string& tag, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const auto at = tag.find(key);
  if (at == std::string::npos) return "";
  const auto from = at + key.size();
  return tag.substr(from, tag.find('"', from) - from);
}

// One DataArray as the file holds it: its tag, and its text (ascii) or its bytes (appended)
struct Array {
  std::string tag, text, bytes;
  std::size_t offset = 0;  // appended: from the byte after the '_'
};

// A .vtu read by the specification: its XML before <AppendedData> (all of it for ascii),
// its DataArrays in file order, and what follows the last appended array's values.
struct Vtu {
  std::string head, after;
  std::vector<Array> arrays;
};

std::uint64_t little_endian_u64(const std::string& s, std::size_t at) {
  std::uint64_t v = 0;
  for (int b = 7; b >= 0; --b) v = (v << 8) | static_cast<unsigned char>(s.at(at + b));
  return v;
}

Vtu parse_vtu(const std::string& file) {
  Vtu v;
  const std::string marker = "<AppendedData encoding=\"raw\">";
  const auto appended = file.find(marker);
  v.head = file.substr(0, appended);
  const bool compressed = v.head.find("compressor=\"vtkZLibDataCompressor\"") != std::string::npos;
  std::size_t base = std::string::npos, end = 0;  // base: the byte after the '_'
  if (appended != std::string::npos) {
    base = file.find_first_not_of(" \t\r\n", appended + marker.size());
    if (base == std::string::npos || file[base] != '_') throw std::runtime_error("no '_' after <AppendedData>");
    ++base;
  }
  for (auto at = v.head.find("<DataArray"); at != std::string::npos; at = v.head.find("<DataArray", at + 1)) {
    Array a;
    const auto close = v.head.find('>', at);
    a.tag = v.head.substr(at, close + 1 - at);
    if (attribute(a.tag, "format") == "appended") {
      if (base == std::string::npos) throw std::runtime_error("appended DataArray without <AppendedData>");
      a.offset = std::stoull(attribute(a.tag, "offset"));
      if (compressed) {  // [blocks, block size, last block's size, compressed sizes], blocks
        const std::size_t at = base + a.offset;
        const std::uint64_t blocks = little_endian_u64(file, at), size = little_endian_u64(file, at + 8),
                            last = little_endian_u64(file, at + 16);
        std::size_t from = at + 24 + 8 * blocks;
        for (std::uint64_t k = 0; k < blocks; ++k) {
          const std::uint64_t n = little_endian_u64(file, at + 24 + 8 * k);
          std::string block(k + 1 == blocks && last ? last : size, '\0');
          uLongf got = block.size();
          if (uncompress(reinterpret_cast<Bytef*>(block.data()), &got,
                         reinterpret_cast<const Bytef*>(file.data() + from), n) != Z_OK || got != block.size())
            throw std::runtime_error("a compressed block does not inflate to its size");
          a.bytes += block;
          from += n;
        }
        end = std::max<std::size_t>(end, from);
        v.arrays.push_back(a);
        continue;
      }
      const std::uint64_t n = little_endian_u64(file, base + a.offset);
      a.bytes = file.substr(base + a.offset + 8, n);
      if (a.bytes.size() != n) throw std::runtime_error("appended data truncated");
      end = std::max<std::size_t>(end, base + a.offset + 8 + n);
    } else {
      a.text = v.head.substr(close + 1, v.head.find("</DataArray>", close) - close - 1);
    }
    v.arrays.push_back(a);
  }
  if (base != std::string::npos) v.after = file.substr(end);
  return v;
}

template <class T>
std::string bytes_of(const std::vector<T>& v) {
  std::string s(v.size() * sizeof(T), '\0');
  if (!v.empty()) std::memcpy(s.data(), v.data(), s.size());
  return s;
}

// a quad, a line and vertices, and values a text form would not keep: NaN, -0, a subnormal,
// the largest double, 1/3
std::vector<VtuPiece> sample_pieces() {
  VtuPiece a;
  a.x = {0.0, 1.0, 1.0, 0.0, 1.0 / 3.0};
  a.z = {-1.0, -1.0, 1e-300, 0.5, -0.0};
  a.cells = {{0, 1, 2, 3}, {0, 2}, {4}};
  a.point_data = {{"p", {std::numeric_limits<double>::quiet_NaN(), -0.0, 4.9e-324,
                         std::numeric_limits<double>::max(), 1.0 / 3.0}},
                  {"id", {0, 1, 2, 3, 4}}};
  VtuPiece b;
  b.x = {2.5, 3.5};
  b.z = {-0.25, std::numeric_limits<double>::infinity()};
  b.cells = {{0}, {1}};
  b.point_data = {{"p", {1e-17, -2.0}}, {"id", {5, 6}}};
  return {a, b};
}

TEST(Vtk, BinaryHoldsEveryValueBitForBitAtItsOffset) {
  const std::string path = "/tmp/hywave_vtk_roundtrip.vtu";
  const std::vector<VtuPiece> pieces = sample_pieces();
  write_vtu(path, pieces, VtuFormat::binary);
  const std::string file = read_text(path);
  const Vtu v = parse_vtu(file);
  EXPECT_NE(v.head.find("<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
                        "header_type=\"UInt64\">"),
            std::string::npos)
      << v.head;
  EXPECT_NE(v.head.find("<Piece NumberOfPoints=\"5\" NumberOfCells=\"3\">"), std::string::npos);
  EXPECT_NE(v.head.find("<Piece NumberOfPoints=\"2\" NumberOfCells=\"2\">"), std::string::npos);
  // per piece: its point data, the points, connectivity, offsets, types
  ASSERT_EQ(v.arrays.size(), 12u) << v.head;
  std::vector<std::pair<std::string, std::string>> expected;  // (type, bytes)
  for (const VtuPiece& p : pieces) {
    for (const auto& [name, values] : p.point_data) expected.emplace_back("Float64", bytes_of(values));
    std::vector<double> xyz;
    for (std::size_t i = 0; i < p.x.size(); ++i) xyz.insert(xyz.end(), {p.x[i], 0.0, p.z[i]});
    expected.emplace_back("Float64", bytes_of(xyz));
    std::vector<std::int32_t> connectivity, offsets;
    std::vector<std::uint8_t> types;
    for (const auto& c : p.cells) {
      connectivity.insert(connectivity.end(), c.begin(), c.end());
      offsets.push_back(static_cast<std::int32_t>(connectivity.size()));
      types.push_back(c.size() == 4 ? 9 : c.size() == 2 ? 3 : 1);
    }
    expected.emplace_back("Int32", bytes_of(connectivity));
    expected.emplace_back("Int32", bytes_of(offsets));
    expected.emplace_back("UInt8", bytes_of(types));
  }
  std::size_t next = 0;  // the arrays follow one another: count (8 bytes), values
  for (std::size_t k = 0; k < v.arrays.size(); ++k) {
    EXPECT_EQ(attribute(v.arrays[k].tag, "type"), expected[k].first) << v.arrays[k].tag;
    EXPECT_EQ(v.arrays[k].offset, next) << v.arrays[k].tag;
    EXPECT_EQ(v.arrays[k].bytes, expected[k].second) << v.arrays[k].tag;  // bit for bit
    next += 8 + expected[k].second.size();
  }
  EXPECT_EQ(attribute(v.arrays[2].tag, "NumberOfComponents"), "3");
  EXPECT_EQ(attribute(v.arrays[0].tag, "Name"), "p");
  EXPECT_EQ(attribute(v.arrays[5].tag, "Name"), "types");
  EXPECT_EQ(v.after, "\n</AppendedData>\n</VTKFile>\n");
  EXPECT_EQ(file.size(), v.head.size() + std::string("<AppendedData encoding=\"raw\">\n_").size() + next +
                             v.after.size());
}

TEST(Vtk, CompressedInflatesToTheBinaryFormsBytes) {
  // the same pieces, with arrays longer than one block (kVtuBlockBytes) beside the sample's
  std::vector<VtuPiece> pieces = sample_pieces();
  VtuPiece big;
  for (int i = 0; i < 20000; ++i) big.x.push_back(0.001 * i), big.z.push_back(-0.5 + 1e-5 * i), big.cells.push_back({i});
  big.point_data = {{"p", big.x}, {"kind", std::vector<double>(big.x.size(), 3.0)}};
  big.integers = {"kind"};
  pieces.push_back(big);
  for (VtuReals reals : {VtuReals::double_, VtuReals::single}) {
    write_vtu("/tmp/hywave_vtk_raw.vtu", pieces, VtuFormat::binary, reals);
    write_vtu("/tmp/hywave_vtk_zlib.vtu", pieces, VtuFormat::compressed, reals);
    const std::string raw_file = read_text("/tmp/hywave_vtk_raw.vtu"), zlib_file = read_text("/tmp/hywave_vtk_zlib.vtu");
    const Vtu raw = parse_vtu(raw_file), zlib = parse_vtu(zlib_file);
    EXPECT_NE(zlib.head.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
    ASSERT_EQ(raw.arrays.size(), zlib.arrays.size());
    for (std::size_t k = 0; k < raw.arrays.size(); ++k) {
      EXPECT_EQ(attribute(raw.arrays[k].tag, "type"), attribute(zlib.arrays[k].tag, "type"));
      EXPECT_EQ(raw.arrays[k].bytes, zlib.arrays[k].bytes) << zlib.arrays[k].tag;
    }
    EXPECT_LT(zlib_file.size(), raw_file.size() / 3);  // the regular arrays pack well
  }
}

TEST(Vtk, SinglePrecisionHoldsEachRealAsItsFloatAndIntegersWhole) {
  std::vector<VtuPiece> pieces = sample_pieces();
  pieces[0].integers = {"id"};
  write_vtu("/tmp/hywave_vtk_single.vtu", pieces, VtuFormat::binary, VtuReals::single);
  const Vtu v = parse_vtu(read_text("/tmp/hywave_vtk_single.vtu"));
  ASSERT_EQ(v.arrays.size(), 12u);
  EXPECT_EQ(attribute(v.arrays[0].tag, "type"), "Float32");
  EXPECT_EQ(attribute(v.arrays[1].tag, "type"), "Int64");    // piece a's id: an integer array
  EXPECT_EQ(attribute(v.arrays[2].tag, "type"), "Float32");  // the points
  EXPECT_EQ(attribute(v.arrays[7].tag, "type"), "Float32");  // piece b's id: not marked
  const auto& p = pieces[0].point_data[0].second;
  std::vector<float> expected(p.begin(), p.end());
  EXPECT_EQ(v.arrays[0].bytes, bytes_of(expected));
  EXPECT_EQ(v.arrays[1].bytes, bytes_of(std::vector<std::int64_t>{0, 1, 2, 3, 4}));
}

TEST(Vtk, AsciiIsTheTextItWas) {
  std::vector<VtuPiece> pieces = sample_pieces();
  pieces.resize(1);
  pieces[0].point_data[0].second = {1.5, -2e-7, 1.0 / 3.0, 1e20, -0.0};
  const std::string path = "/tmp/hywave_vtk_ascii.vtu";
  write_vtu(path, pieces, VtuFormat::ascii);
  EXPECT_EQ(read_text(path), R"(<?xml version="1.0"?>
<VTKFile type="UnstructuredGrid" version="0.1" byte_order="LittleEndian">
<UnstructuredGrid>
<Piece NumberOfPoints="5" NumberOfCells="3">
<PointData>
<DataArray type="Float64" Name="p" format="ascii">
1.5 -2e-07 0.333333333 1e+20 -0 
</DataArray>
<DataArray type="Float64" Name="id" format="ascii">
0 1 2 3 4 
</DataArray>
</PointData>
<Points>
<DataArray type="Float64" NumberOfComponents="3" format="ascii">
0 0 -1
1 0 -1
1 0 1e-300
0 0 0.5
0.333333333 0 -0
</DataArray>
</Points>
<Cells>
<DataArray type="Int32" Name="connectivity" format="ascii">
0 1 2 3 
0 2 
4 
</DataArray>
<DataArray type="Int32" Name="offsets" format="ascii">
4 6 7 
</DataArray>
<DataArray type="UInt8" Name="types" format="ascii">
9 3 1 
</DataArray>
</Cells>
</Piece>
</UnstructuredGrid>
</VTKFile>
)");
}

TEST(Vtk, APieceWhoseArraysDifferInLengthIsRefused) {
  std::vector<VtuPiece> pieces = sample_pieces();
  pieces[1].point_data[0].second.push_back(1.0);
  for (VtuFormat f : {VtuFormat::binary, VtuFormat::ascii})
    EXPECT_THROW(write_vtu("/tmp/hywave_vtk_refused.vtu", pieces, f), std::invalid_argument);
}

// The values an array holds, as ASCII prints them: %.9g for Float64, integers as they are
std::vector<std::string> printed(const Array& a) {
  std::vector<std::string> out;
  const std::string type = attribute(a.tag, "type");
  if (attribute(a.tag, "format") == "ascii") {
    std::istringstream in(a.text);
    for (std::string t; in >> t;) out.push_back(t);
    return out;
  }
  const auto values = [&](auto zero) {
    using T = decltype(zero);
    std::vector<T> v(a.bytes.size() / sizeof(T));
    if (!v.empty()) std::memcpy(v.data(), a.bytes.data(), a.bytes.size());
    return v;
  };
  if (type == "Float64")
    for (double x : values(0.0)) out.push_back(fmt::format("{:.9g}", x));
  else if (type == "Int64")
    for (std::int64_t i : values(std::int64_t{0})) out.push_back(fmt::format("{}", i));
  else if (type == "Int32")
    for (std::int32_t i : values(std::int32_t{0})) out.push_back(fmt::format("{}", i));
  else if (type == "UInt8")
    for (std::uint8_t i : values(std::uint8_t{0})) out.push_back(fmt::format("{}", i));
  else
    ADD_FAILURE() << "type " << type;
  return out;
}

TEST(Vtk, ADamBreaksFieldsHoldTheSameValuesInBothFormats) {
  // the dam break's 5153 particles (water and ghosts) at t = 0, 0.01, 0.02 s: binary in
  // double precision 459861 bytes a frame (89 a particle: 4 Float64 point data, 3 Int64, 3
  // Float64 coordinates, connectivity, offset and type), ASCII 302467, 420999 and 422929
  // (59 to 82 a particle); compressed in single precision (the default) under a quarter
  const std::string args = " --quiet --threads 1 --set time.end=0.02 --set output.fields_every=0.01";
  const std::string bin = "/tmp/hywave_vtk_binary", asc = "/tmp/hywave_vtk_ascii", zip = "/tmp/hywave_vtk_zlib";
  for (const auto& [dir, format] : {std::pair{bin, "binary --set output.fields_precision=double"},
                                    std::pair{asc, "ascii"}, std::pair{zip, "compressed"}}) {
    fs::remove_all(dir);
    const Result r = run("run " + src("cases/verification/sph_dam_break.yaml") + " --out " + dir + args +
                         " --set output.fields_format=" + format);
    ASSERT_EQ(r.code, 0) << r.output;
  }
  EXPECT_EQ(read_text(bin + "/gauges.csv"), read_text(asc + "/gauges.csv"));  // the same run
  EXPECT_EQ(read_text(zip + "/gauges.csv"), read_text(asc + "/gauges.csv"));
  EXPECT_EQ(read_text(bin + "/fields/sph.pvd"), read_text(asc + "/fields/sph.pvd"));
  for (int k = 0; k < 3; ++k) {
    const std::string name = fmt::format("/fields/sph_{:06d}.vtu", k);
    const Vtu b = parse_vtu(read_text(bin + name)), a = parse_vtu(read_text(asc + name));
    ASSERT_EQ(b.arrays.size(), 11u) << name;  // 7 point data, the points, 3 of the cells
    ASSERT_EQ(a.arrays.size(), b.arrays.size()) << name;
    const auto piece = [](const Vtu& v) {  // the <Piece ...> tag
      const auto at = v.head.find("<Piece");
      return v.head.substr(at, v.head.find('>', at) + 1 - at);
    };
    EXPECT_EQ(piece(b), piece(a)) << name;
    const Vtu z = parse_vtu(read_text(zip + name));
    ASSERT_EQ(z.arrays.size(), a.arrays.size()) << name;
    for (std::size_t i = 0; i < a.arrays.size(); ++i) {
      EXPECT_EQ(attribute(b.arrays[i].tag, "Name"), attribute(a.arrays[i].tag, "Name"));
      const std::string type = attribute(b.arrays[i].tag, "type");  // kind, free_surface, id: Int64
      EXPECT_TRUE(type == attribute(a.arrays[i].tag, "type") || (i >= 4 && i <= 6 && type == "Int64")) << type;
      EXPECT_EQ(printed(b.arrays[i]), printed(a.arrays[i])) << name << " " << a.arrays[i].tag;
      // single precision: each real the nearest float to the double
      const std::string zt = attribute(z.arrays[i].tag, "type");
      if (zt != "Float32") {
        EXPECT_EQ(z.arrays[i].bytes, b.arrays[i].bytes) << name << " " << z.arrays[i].tag;
        continue;
      }
      std::vector<double> d(b.arrays[i].bytes.size() / 8);
      std::memcpy(d.data(), b.arrays[i].bytes.data(), b.arrays[i].bytes.size());
      EXPECT_EQ(z.arrays[i].bytes, bytes_of(std::vector<float>(d.begin(), d.end()))) << name << " " << z.arrays[i].tag;
    }
    EXPECT_LT(fs::file_size(zip + name), fs::file_size(asc + name) / 4) << name;
    const std::size_t points = std::stoul(attribute(b.head.substr(b.head.find("<Piece")), "NumberOfPoints"));
    EXPECT_EQ(points, 5153u);
    const std::size_t bytes = fs::file_size(bin + name);
    EXPECT_EQ(bytes - b.head.size(), std::string("<AppendedData encoding=\"raw\">\n_").size() + 11 * 8 +
                                         89 * points + b.after.size());
  }
}

TEST(Vtk, ARunGoesOnInTheOtherFormatOnResume) {
  // output.fields_format is not in the case's hash: a binary run resumed in ASCII
  const std::string dir = "/tmp/hywave_vtk_resume";
  fs::remove_all(dir);
  const std::string run_args = "run " + src("cases/verification/sph_dam_break.yaml") + " --out " + dir +
                               " --quiet --threads 1 --set output.fields_every=0.01";
  Result r = run(run_args + " --set time.end=0.01");
  ASSERT_EQ(r.code, 0) << r.output;
  r = run(run_args + " --set time.end=0.02 --set output.fields_format=ascii --resume");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(read_text(dir + "/fields/sph_000001.vtu").find("format=\"appended\""), std::string::npos);
  EXPECT_NE(read_text(dir + "/fields/sph_000002.vtu").find("format=\"ascii\""), std::string::npos);
  EXPECT_NE(read_text(dir + "/fields/sph.pvd").find("sph_000002.vtu"), std::string::npos);
}

}  // namespace
